#include "fs/agent/body_skills.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

namespace {

// v19 leg model direction rate (rcssserver player.cpp dash()): 1 - (1 - side_dash_rate) |d| / 90 up to 90 deg,
// then toward back_dash_rate at 180.
double dir_rate(const rcss::ServerParam& sp, double dir) {
  const double a = std::abs(dir);
  if (a <= 90.0) return 1.0 - (1.0 - sp.side_dash_rate) * a / 90.0;
  return sp.side_dash_rate + (sp.back_dash_rate - sp.side_dash_rate) * (a - 90.0) / 90.0;
}

}  // namespace

double dash_power_for(const world::WorldModel& wm, double dist_along, double max_power) {
  const auto& t = wm.self_type();
  const double rate = t.dash_power_rate * std::max(wm.self().effort, 0.1);
  return std::clamp(dist_along / rate, 0.0, max_power);
}

BodyCommand turn_to_point(const world::WorldModel& wm, Vector2D target) {
  const auto& self = wm.self();
  if (!self.pos) return BodyCommand::turn(60.0);
  const double diff = normalize_deg((target - *self.pos).dir_deg() - self.body);
  const double moment = diff * (1.0 + wm.self_type().inertia_moment * self.vel.length());
  return BodyCommand::turn(std::clamp(moment, -180.0, 180.0));
}

BodyCommand go_to_point(const world::WorldModel& wm, Vector2D target, const GoToOptions& opt) {
  const auto& self = wm.self();
  if (!self.pos) return BodyCommand::turn(60.0);  // lost: look around until a see localises us
  // Aim at where we will be after drifting with the current velocity.
  const Vector2D next = *self.pos + self.vel;
  const Vector2D to = target - next;
  const double dist = (target - *self.pos).length();
  if (dist < opt.dist_thr) return BodyCommand::none();
  const double diff = normalize_deg(to.dir_deg() - self.body);
  const auto& sp = wm.server_param();
  if (dist < opt.side_dash_dist) {
    // Omni-directional dash: no turn needed for small corrections (v19 dash direction, dash_angle_step).
    const double dir = std::round(diff / sp.dash_angle_step) * sp.dash_angle_step;
    const double rate = dir_rate(sp, dir);
    const double power = std::min(opt.max_power, to.length() / (wm.self_type().dash_power_rate *
                                                                std::max(self.effort, 0.1) * rate));
    return BodyCommand::dash(std::max(power, 0.0), dir);
  }
  const double thr = std::max(opt.angle_thr, std::atan2(opt.dist_thr, dist) * kRadToDeg);
  if (std::abs(diff) > thr) return turn_to_point(wm, next + to);
  return BodyCommand::dash(dash_power_for(wm, to.length(), opt.max_power), 0.0);
}

std::optional<double> neck_to_point(const world::WorldModel& wm, Vector2D point, double body_after_turn) {
  const auto& self = wm.self();
  if (!self.pos) return std::nullopt;
  const auto& sp = wm.server_param();
  const double rel = normalize_deg((point - *self.pos).dir_deg() - body_after_turn);
  const double want = std::clamp(rel, sp.minneckang, sp.maxneckang);
  const double moment = want - self.neck;
  if (std::abs(moment) < 1.0) return std::nullopt;
  return moment;
}

}  // namespace fs::agent
