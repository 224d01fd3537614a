#pragma once
/// @file
/// Tackling on rcssserver 19's model (src/player.cpp Player::tackle, src/referee.cpp Referee::checkFoul):
/// with the ball at (x, y) in the tackler's body frame, the failure probability is
/// (|x| / tackle_dist)^e + (|y| / tackle_width)^e, e = tackle_exponent (6; foul_exponent 10 for an
/// intentional foul); x <= 0 uses tackle_back_dist = 0, i.e. a tackle behind the body always fails.
/// A success pushes the ball with (max_back_tackle_power + (max_tackle_power - max_back_tackle_power)
/// (1 - |dir| / 180)) x tackle_power_rate x (1 - 0.5 |angle to ball| / 180) toward body + dir.
/// Fouls: even an unintended tackle is charged (foul_detect_probability 0.5) when an opponent who can kick the
/// ball and dashed this cycle stands between the tackler and the ball facing away from it (a tackle from
/// behind). The tackler is frozen tackle_cycles (10) whatever the outcome, so a tackle is worth it only when it
/// is likely and the ball is otherwise lost.

#include <optional>

#include "fs/agent/body_command.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Success probability of a tackle now (0 when the ball is behind the body or out of reach).
/// `ball_rel`: ball position in the tackler's body frame (m).
double tackle_probability(Vector2D ball_rel, const rcss::ServerParam& sp, bool foul = false);

/// Ball velocity right after a successful tackle toward `dir` (deg, relative to the body) from a ball with
/// velocity `ball_vel` (own frame), body direction `body` (deg, own frame); clamped to ball_speed_max.
Vector2D tackle_ball_velocity(Vector2D ball_rel, Vector2D ball_vel, double body, double dir,
                              const rcss::ServerParam& sp);

struct TackleOptions {
  double min_probability = 0.8;    ///< tackle only at least this likely (helios: 0.8)
  /// ... or this likely when the ball is within `danger_dist` of our goal centre (a shot is near: a likely
  /// failure still beats letting the shooter shoot).
  double danger_probability = 0.6;
  double danger_dist = 25.0;       ///< m
  double dir_step = 10.0;          ///< candidate directions every this many degrees (deg)
  /// Tackle a loose ball (nobody controls it) only if it is heading into our goal (a last-ditch block).
  bool loose_ball_into_goal_only = true;
  double opponent_control_margin = 0.1;  ///< an opponent "controls" the ball within kickable + this (m)
};

/// What the tackle check decided.
struct TackleChoice {
  double dir = 0.0;          ///< tackle direction relative to the body (deg)
  double probability = 0.0;  ///< success probability
  Vector2D ball_vel;         ///< predicted ball velocity after a success (own frame)
};

/// Should this player tackle now? Yes when the success probability is >= min_probability, the tackle is not a
/// foul risk (no kickable opponent between us and the ball, see file comment), not in our own penalty area for
/// the goalie (it catches instead), and either an opponent controls the ball (and we cannot kick it
/// ourselves) or the ball is heading into our goal. The direction is the candidate whose ball velocity best goes
/// away from our goal and from the opponents (toward teammates and the touch lines ahead).
std::optional<TackleChoice> choose_tackle(const world::WorldModel& wm, const TackleOptions& options = {});

/// Score of a ball velocity after a tackle (higher is better): forward progress, away from our goal, not
/// toward known opponents; hugely negative for a ball going into our goal. Exposed for tests.
double tackle_direction_score(const world::WorldModel& wm, Vector2D ball_pos, Vector2D ball_vel);

/// True when the ball (pos, vel) in the own frame crosses our goal line between the posts (+ `margin` m)
/// before it stops.
bool ball_heading_into_our_goal(Vector2D ball_pos, Vector2D ball_vel, const rcss::ServerParam& sp,
                                double margin = 0.0, Vector2D* crossing = nullptr);

}  // namespace fs::agent
