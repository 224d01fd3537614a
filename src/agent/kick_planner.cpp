#include "fs/agent/kick_planner.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

double first_speed_for(const rcss::ServerParam& sp, double dist, double end_speed) {
  return std::min(sp.ball_speed_max, dist * (1.0 - sp.ball_decay) + end_speed);
}

KickPlan plan_kick(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                   Vector2D ball_vel, Vector2D self_vel, double body, Vector2D target_vel, double min_fraction) {
  const double rate = kick_rate(sp, t, ball_rel, body);
  const double max_accel = std::min(sp.maxpower * rate, sp.ball_accel_max);
  KickPlan plan;
  Vector2D accel = target_vel - ball_vel;
  if (accel.length() <= max_accel) {
    plan.ball_vel_after = target_vel;
  } else {
    // Fastest velocity along the wanted direction u: |lambda u - ball_vel| = max_accel.
    const Vector2D u = target_vel.with_length(1.0);
    const double along = ball_vel.dot(u);
    const double perp2 = ball_vel.length_sq() - along * along;
    const double disc = max_accel * max_accel - perp2;
    const double lambda = disc >= 0.0 ? along + std::sqrt(disc) : 0.0;
    if (lambda >= min_fraction * target_vel.length()) {
      plan.ball_vel_after = u * std::min(lambda, sp.ball_speed_max);
      accel = plan.ball_vel_after - ball_vel;
    } else {
      // Two-step: bring the ball to rest just in front of the body (best kick rate next cycle).
      plan.one_step = false;
      const Vector2D want_rel = Vector2D::polar(t.player_size + sp.ball_size + 0.2 * t.kickable_margin, body);
      Vector2D v = (self_vel + want_rel) - ball_rel;  // ball moves by its new velocity during the step
      if ((v - ball_vel).length() > max_accel) v = ball_vel + (v - ball_vel).with_length(max_accel);
      plan.ball_vel_after = v;
      accel = v - ball_vel;
    }
  }
  if (plan.ball_vel_after.length() > sp.ball_speed_max)
    plan.ball_vel_after = plan.ball_vel_after.with_length(sp.ball_speed_max);
  const double power = rate > 0.0 ? std::min(sp.maxpower, accel.length() / rate) : sp.maxpower;
  plan.command = BodyCommand::kick(power, normalize_deg(accel.dir_deg() - body));
  return plan;
}

KickPlan kick_to_point(const world::WorldModel& wm, Vector2D target, double end_speed, double min_fraction) {
  const auto& self = wm.self();
  const Vector2D self_pos = self.pos.value_or(Vector2D{});
  const Vector2D ball_pos = wm.ball().pos.value_or(self_pos);
  const Vector2D to = target - ball_pos;
  const double speed = first_speed_for(wm.server_param(), to.length(), end_speed);
  return plan_kick(wm.server_param(), wm.self_type(), ball_pos - self_pos, wm.ball().vel, self.vel, self.body,
                   to.with_length(speed), min_fraction);
}

}  // namespace fs::agent
