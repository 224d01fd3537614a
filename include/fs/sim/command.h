#pragma once
/// @file
/// Typed player commands accepted by fs::sim::Engine::queue(). Units and frames are those of the rcssserver
/// protocol: powers in [-100,100] style units, angles in degrees relative to the body (dash, turn, kick, tackle,
/// catch) or neck (turn_neck moment), `Move` in the *player's own* frame (a right-side player's (x,y) is stored
/// as (-x,-y), like rcssserver's Player::move).

#include <string>
#include <variant>

#include "fs/rcss/types.h"

namespace fs::sim {

using ViewWidth = rcss::ViewWidth;      ///< narrow / normal / wide
using ViewQuality = rcss::ViewQuality;  ///< low / high
/// Team reference of attentionto/ear: relative (our/opp) or absolute side.
enum class TeamRef { Our, Opp, Left, Right };

namespace cmd {
struct Dash { double power = 0.0; double dir = 0.0; };           ///< power clamped to [min,max]_dash_power; dir deg
struct Turn { double moment = 0.0; };                             ///< deg, clamped to [minmoment,maxmoment]
struct TurnNeck { double moment = 0.0; };                         ///< deg, relative change of the neck angle
struct Kick { double power = 0.0; double dir = 0.0; };            ///< power [minpower,maxpower], dir deg from body
struct Tackle { double dir = 0.0; bool foul = false; };           ///< dir deg from body (v12+ model)
struct Catch { double dir = 0.0; };                               ///< deg from body, goalie only
struct Move { double x = 0.0; double y = 0.0; };                  ///< metres, player's own frame
struct ChangeView { ViewWidth width = ViewWidth::Normal; ViewQuality quality = ViewQuality::High; };
struct Say { std::string message; };                              ///< <= say_msg_size characters
struct PointTo { bool on = true; double dist = 0.0; double dir = 0.0; };  ///< dist m, dir deg from head
struct AttentionTo { bool on = true; TeamRef team = TeamRef::Our; int unum = 0; };
struct ChangeFocus { double moment_dist = 0.0; double moment_dir = 0.0; };  ///< v18+, m and deg
}  // namespace cmd

using Command = std::variant<cmd::Dash, cmd::Turn, cmd::TurnNeck, cmd::Kick, cmd::Tackle, cmd::Catch, cmd::Move,
                             cmd::ChangeView, cmd::Say, cmd::PointTo, cmd::AttentionTo, cmd::ChangeFocus>;

/// What queue() did with a command. Refused commands are not errors on the protocol level (rcssserver ignores
/// them silently); the enum lets tests and the UDP layer tell why.
enum class CommandResult {
  Executed,        ///< applied (the counter of the command was incremented)
  SlotTaken,       ///< a body command (or turn_neck) was already executed this cycle: ignored, as rcssserver does
  NotAllowed,      ///< not allowed now (move outside before_kick_off/after goal, catch by a non-goalie, ...)
  Failed,          ///< attempted but failed (kick with ball out of reach, failed catch/tackle); counted where
                   ///< rcssserver counts it (catch, tackle)
  NoSuchPlayer,    ///< side/unum not on the field
};

}  // namespace fs::sim
