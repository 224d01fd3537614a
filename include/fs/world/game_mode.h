#pragma once
/// @file
/// `GameMode`: a play mode split into its type and the side it refers to (librcsc's GameMode vocabulary),
/// so behaviours ask "is it our kick-in" instead of comparing 50 enum values.

#include <optional>

#include "fs/rcss/play_mode.h"
#include "fs/world/percepts.h"

namespace fs::world {

/// Play mode families; side-specific modes map to one type plus `GameMode::side`.
enum class GameType {
  BeforeKickOff, TimeOver, PlayOn, KickOff, KickIn, FreeKick, CornerKick, GoalKick, AfterGoal, DropBall,
  Offside, PenaltyKick, FirstHalfOver, Pause, Human, FoulCharge, FoulPush, FoulMultipleAttacker, FoulBallOut,
  BackPass, FreeKickFault, CatchFault, IndirectFreeKick, PenaltySetup, PenaltyReady, PenaltyTaken, PenaltyMiss,
  PenaltyScore, IllegalDefense, Other
};

struct GameMode {
  GameType type = GameType::BeforeKickOff;
  std::optional<SideId> side;  ///< the side the mode names (kicker, or offender for fouls); nullopt if neutral
  rcss::PlayMode play_mode = rcss::PlayMode::BeforeKickOff;

  static GameMode from(rcss::PlayMode pm);

  /// The side that restarts play in this mode (kicker side; for offender modes the other side), nullopt when
  /// nobody restarts (play on, before kick-off, drop ball, time over, ...).
  std::optional<SideId> restart_side() const;
  /// True while the ball is dead and some team must restart play with a kick.
  bool is_set_play() const { return restart_side().has_value(); }
  /// True for modes where players may `(move)` (before kick-off, after a goal).
  bool allows_move() const { return type == GameType::BeforeKickOff || type == GameType::AfterGoal; }
};

}  // namespace fs::world
