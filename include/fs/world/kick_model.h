#pragma once
/// @file
/// rcssserver's kick model (src/player.cpp Player::kick), noise-free, shared by the world model (the ball's
/// velocity after our own kick) and the kick skills: accel = power * kick_power_rate * (1 - 0.25 |ball angle
/// from body| / 180 - 0.25 (ball distance - player_size - ball_size) / kickable_margin), in direction body + dir,
/// clipped to ball_accel_max; the new velocity (old + accel) is clipped to ball_speed_max (object.cpp _inc).

#include <algorithm>
#include <cmath>

#include "fs/common/vector2d.h"
#include "fs/rcss/server_param.h"
#include "fs/world/percepts.h"

namespace fs::world {

/// Effective kick power rate (acceleration per unit of power) for a ball at `ball_rel` from the kicker (any
/// frame) with the kicker's body at `body` deg in the same frame. Never negative.
inline double kick_rate(const rcss::ServerParam& sp, const PlayerTypeParams& t, Vector2D ball_rel, double body) {
  const double ang = std::abs(normalize_deg(ball_rel.dir_deg() - body));
  const double gap = ball_rel.length() - t.player_size - sp.ball_size;
  const double eff = 1.0 - 0.25 * ang / 180.0 - 0.25 * gap / t.kickable_margin;
  return t.kick_power_rate * std::max(eff, 0.0);
}

/// Ball velocity right after a kick (power, dir relative to the body) of a ball moving at `ball_vel`, before
/// the step's decay: the velocity the ball moves with during the next step.
inline Vector2D ball_velocity_after_kick(const rcss::ServerParam& sp, const PlayerTypeParams& t, Vector2D ball_rel,
                                         Vector2D ball_vel, double body, double power, double dir) {
  const double p = std::clamp(power, sp.minpower, sp.maxpower);
  const double d = std::clamp(dir, sp.minmoment, sp.maxmoment);
  Vector2D accel = Vector2D::polar(p * kick_rate(sp, t, ball_rel, body), body + d);
  if (accel.length() > sp.ball_accel_max) accel = accel.with_length(sp.ball_accel_max);
  Vector2D v = ball_vel + accel;
  if (v.length() > sp.ball_speed_max) v = v.with_length(sp.ball_speed_max);
  return v;
}

}  // namespace fs::world
