#include "fs/agent/intercept.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

Vector2D predict_ball(Vector2D pos, Vector2D vel, double decay, int cycles) {
  if (cycles <= 0) return pos;
  const double sum = (1.0 - std::pow(decay, cycles)) / (1.0 - decay);
  return pos + vel * sum;
}

int cycles_to_reach(const RunnerState& r, Vector2D target, double tolerance, const world::PlayerTypeParams& t,
                    double max_dash_power) {
  const Vector2D to = target - r.pos;
  const double dist = to.length();
  if (dist <= tolerance) return 0;
  int turns = 0;
  const double speed = r.vel.length();
  if (!r.body) {
    turns = 1;
  } else {
    // Close targets can be reached by a side/back dash without turning (v19 omni dash).
    const double diff = std::abs(normalize_deg(to.dir_deg() - *r.body));
    const double allowed = dist < 3.0 ? 100.0 : std::max(12.0, std::atan2(tolerance, dist) * kRadToDeg);
    if (diff > allowed) {
      // turn.cpp: actual = moment / (1 + inertia * speed); the speed decays with each turn cycle.
      double left = diff, v = speed;
      while (left > 1e-6 && turns < 4) {
        left -= 180.0 / (1.0 + t.inertia_moment * v);
        v *= t.player_decay;
        ++turns;
      }
    }
  }
  // Full-power straight run; starting speed counts only if it points the right way.
  const double accel = std::min(1.0, max_dash_power * t.dash_power_rate * r.effort);
  double v = turns == 0 ? std::max(0.0, r.vel.dot(to) / dist) : 0.0;
  double covered = 0.0;
  int dashes = 0;
  while (covered + tolerance < dist && dashes < 200) {
    v = std::min(v + accel, t.player_speed_max);
    covered += v;
    v *= t.player_decay;
    ++dashes;
  }
  return turns + dashes;
}

InterceptResult intercept(const RunnerState& runner, Vector2D ball_pos, Vector2D ball_vel,
                          const rcss::ServerParam& sp, const world::PlayerTypeParams& t,
                          const InterceptOptions& opt) {
  const double kickable = t.player_size + sp.ball_size + t.kickable_margin - opt.control_margin;
  Vector2D bpos = ball_pos, bvel = ball_vel;
  for (int k = 0; k <= opt.horizon; ++k) {
    const int need = cycles_to_reach(runner, bpos, kickable, t);
    if (need <= k) return {k, bpos, true};
    bpos += bvel;
    bvel *= sp.ball_decay;
  }
  InterceptResult res;
  res.cycle = opt.horizon + cycles_to_reach(runner, bpos, kickable, t);
  res.point = bpos;
  res.reachable = false;
  return res;
}

RunnerState self_runner(const world::WorldModel& wm) {
  RunnerState r;
  r.pos = wm.self().pos.value_or(Vector2D{});
  r.vel = wm.self().vel;
  r.body = wm.self().body;
  r.effort = wm.self().effort;
  return r;
}

}  // namespace fs::agent
