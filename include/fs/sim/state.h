#pragma once
/// @file
/// Ground-truth state of the simulated objects (global rcssserver frame: metres, +x to the right goal, +y to the
/// bottom touch line, angles in degrees positive from +x toward +y) and the fixed field geometry the engine uses.

#include <cstdint>
#include <optional>

#include "fs/common/vector2d.h"
#include "fs/rcss/play_mode.h"
#include "fs/sim/command.h"

namespace fs::sim {

using rcss::PlayMode;
using rcss::Side;

/// Field geometry that is not a server parameter (rcssserver src/serverparam.h constants), metres.
namespace geom {
inline constexpr double kPitchLength = 105.0;
inline constexpr double kPitchWidth = 68.0;
inline constexpr double kPitchMargin = 5.0;
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaWidth = 40.32;
inline constexpr double kGoalAreaLength = 5.5;
inline constexpr double kGoalAreaWidth = 18.32;
inline constexpr double kGoalDepth = 2.44;
inline constexpr double kGoalPostRadius = 0.06;
inline constexpr double kKickOffClearDistance = 9.15;  ///< centre circle radius, set-play clearance
}  // namespace geom

/// rcssserver's EPS: the margin of collisions, set-play placement and distance quantisation.
inline constexpr double kEps = 1.0e-10;

inline constexpr int kMaxPlayers = 11;  ///< per team
inline constexpr int kBallIndex = 2 * kMaxPlayers;  ///< the ball's slot after the 22 players (engine move order)

/// rcssserver's player state bits (src/types.h), written as the hex state of .rcg show lines.
namespace state_bit {
inline constexpr std::uint32_t kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8, kCatch = 0x10,
                               kCatchFault = 0x20, kBallCollide = 0x400, kPlayerCollide = 0x800,
                               kTackle = 0x1000, kTackleFault = 0x2000, kBackPass = 0x4000,
                               kFreeKickFault = 0x8000, kPostCollide = 0x10000, kFoulCharged = 0x20000,
                               kYellowCard = 0x40000, kRedCard = 0x80000;
}  // namespace state_bit

struct BallState {
  Vector2D pos;    ///< m
  Vector2D vel;    ///< m/cycle, after the last step's decay
  Vector2D accel;  ///< pending push for the next step (kicks, tackles), m/cycle^2
};

/// Cumulative counters of executed commands (as sense_body / fullstate / .rcg report them).
struct CommandCounters {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0, say = 0, tackle = 0,
      pointto = 0, attentionto = 0, change_focus = 0;
};

/// The arm (pointto): busy for point_to_ban cycles after pointing, the point expires after point_to_duration.
struct ArmState {
  int movable_cycles = 0;   ///< cycles until the arm may point again
  int expires_cycles = 0;   ///< cycles until the current point expires (0 = not pointing)
  Vector2D target;          ///< pointed-at global point, m
  bool pointing() const { return expires_cycles > 0; }
};

/// One player. Fields are public data; the engine keeps them consistent.
struct PlayerState {
  bool enabled = false;        ///< on the field (connected)
  Side side = Side::Left;
  int unum = 0;                ///< 1..11
  bool goalie = false;
  int type = 0;                ///< index into the engine's player types

  Vector2D pos;                ///< global, m
  Vector2D vel;                ///< m/cycle, after decay
  Vector2D accel;              ///< pending dash push for the next step
  double body = 0.0;           ///< global body direction, deg in (-180,180]
  double neck = 0.0;           ///< neck angle relative to the body, deg in [minneckang,maxneckang]

  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;  ///< remaining stamina capacity

  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  bool synch_see = true;       ///< v18+ synch_see timing (narrow 60/normal 120/wide 180 deg)
  double focus_dist = 0.0;     ///< change_focus distance, m
  double focus_dir = 0.0;      ///< change_focus direction relative to the head, deg

  CommandCounters count;
  ArmState arm;
  std::optional<std::pair<Side, int>> attention;  ///< attentionto target (absolute side, unum)

  int tackle_cycles = 0;       ///< frozen while > 0 (tackle_cycles after a tackle)
  int foul_cycles = 0;
  int kick_cycles = 0;
  int dash_cycles = 0;         ///< > 0 right after a dash (rcssserver Player::dashed(), used by the foul rule)
  int fouls = 0;               ///< fouls charged to this player
  int catch_ban = 0;           ///< cycles until the goalie may catch again
  int goalie_moves_since_catch = 0;
  int hear_capacity_mate = 1;  ///< rcssserver hear capacity from teammates
  int hear_capacity_opp = 1;   ///< ... and from opponents
  int card = 0;                ///< 0 none, 1 yellow, 2 red

  std::uint32_t state = 0;     ///< state bits accumulating in the open cycle (kick, tackle, collisions ...)
  std::uint32_t last_state = 0;  ///< state bits as rcssserver logs them for the last step (.rcg), incl. stand/goalie
  bool collided_ball = false, collided_player = false, collided_post = false;  ///< last step's collisions
  bool command_done = false;   ///< body slot used this cycle
  bool turn_neck_done = false; ///< turn_neck slot used this cycle
  bool kicked_this_cycle = false;  ///< for see's `k` flag

  /// Visible angle of the current view width, deg (synch_see: 60/120/180; else 45/90/180).
  double visible_angle(double visible_angle_param) const;
  /// Sign of the side: +1 left, -1 right.
  int sign() const { return side == Side::Left ? 1 : -1; }
};

}  // namespace fs::sim
