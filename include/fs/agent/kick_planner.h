#pragma once
/// @file
/// Kicks (librcsc Body_SmartKick / KickTable in spirit, one- and two-step only). The kick model is rcssserver's
/// (player.cpp kick()): accel = power * kick_power_rate * (1 - 0.25 |ball angle from body| / 180
/// - 0.25 (ball distance - player_size - ball_size) / kickable_margin), applied in direction body + dir, added
/// to the ball's current velocity, capped at ball_accel_max and ball_speed_max.

#include "fs/agent/body_command.h"
#include "fs/world/kick_model.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Effective kick power rate: the world model's kick model (one formula for the skills and the ball estimate).
using world::kick_rate;

/// Initial ball speed that lets the ball cover `dist` and still move at `end_speed` when it gets there
/// (geometric decay: dist = (v0 - v_end) / (1 - decay)); capped at ball_speed_max.
double first_speed_for(const rcss::ServerParam& sp, double dist, double end_speed);

struct KickPlan {
  BodyCommand command;     ///< the kick to send this cycle
  Vector2D ball_vel_after; ///< predicted ball velocity after the kick (own frame)
  bool one_step = true;    ///< false: this kick only prepares (repositions/stops) the ball for the next one
};

/// One kick accelerating the ball from `ball_vel` toward velocity `target_vel`: exact when reachable, otherwise
/// the fastest velocity along the same direction; `one_step` false when less than `min_fraction` of the wanted
/// speed is reachable, in which case the plan instead stops the ball in front of the body for a second kick.
KickPlan plan_kick(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                   Vector2D ball_vel, Vector2D self_vel, double body, Vector2D target_vel,
                   double min_fraction = 0.85);

/// Kick the ball so that it reaches `target` (own frame) moving at `end_speed` (m/cycle). `min_fraction` as in
/// plan_kick; 0 forces a single kick (set plays: a preparing touch would be the restart kick itself).
KickPlan kick_to_point(const world::WorldModel& wm, Vector2D target, double end_speed, double min_fraction = 0.85);

}  // namespace fs::agent
