#include "fs/agent/ball_handler.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

double nearest_opponent_dist(const world::WorldModel& wm, Vector2D p, int max_age) {
  double best = 1e9;
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (o.known(max_age)) best = std::min(best, o.pos->dist(p));
  }
  for (const auto& o : wm.unknown_players())
    if (o.teammate != std::optional<bool>(true) && o.pos) best = std::min(best, o.pos->dist(p));
  return best;
}

Vector2D shoot_target(const world::WorldModel& wm) {
  const double y = wm.server_param().goal_width / 2.0 - 0.8;
  const Vector2D goal{52.5, 0.0};
  std::optional<Vector2D> keeper;
  double best = 1e9;
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (!o.known(20)) continue;
    if (o.goalie) { keeper = o.pos; break; }
    if (o.pos->dist(goal) < best) { best = o.pos->dist(goal); keeper = o.pos; }
  }
  const double ky = keeper ? keeper->y : 0.0;
  const double self_y = wm.self().pos ? wm.self().pos->y : 0.0;
  // Far post from the keeper; with the keeper centred, the post on our side of the goal gives the wider angle.
  const double side = std::abs(ky) > 0.5 ? (ky > 0 ? -1.0 : 1.0) : (self_y >= 0 ? 1.0 : -1.0);
  return {52.5, side * y};
}

namespace {

// An opponent can cut the pass if it reaches the line before the ball passes it: lateral distance smaller than
// a cone widening with the distance along the line (the ball is ~2-3x faster than a player).
bool lane_open(const world::WorldModel& wm, Vector2D from, Vector2D to) {
  const Vector2D d = to - from;
  const double len = d.length();
  if (len < 1e-6) return true;
  const Vector2D u = d / len;
  auto blocks = [&](const Vector2D& o) {
    const Vector2D r = o - from;
    const double along = r.dot(u);
    if (along < 0.0 || along > len + 2.0) return false;
    const double lateral = std::abs(r.cross(u));
    return lateral < 1.0 + 0.35 * along;
  };
  for (int u2 = 1; u2 <= 11; ++u2) {
    const auto& o = wm.opponents()[u2];
    if (o.known(10) && blocks(*o.pos)) return false;
  }
  for (const auto& o : wm.unknown_players())
    if (o.teammate != std::optional<bool>(true) && o.pos && blocks(*o.pos)) return false;
  return true;
}

}  // namespace

std::optional<PassCandidate> best_pass(const world::WorldModel& wm, const BallHandlerOptions& opt,
                                       bool allow_backward) {
  if (!wm.self().pos || !wm.ball().pos) return std::nullopt;
  const Vector2D from = *wm.ball().pos;
  std::optional<PassCandidate> best;
  for (int u = 1; u <= 11; ++u) {
    if (u == wm.unum()) continue;
    const auto& m = wm.teammates()[u];
    // Never pass to the goalie: a catch after a teammate's kick is a back pass (referee.cpp).
    if (!m.known(opt.teammate_max_age) || m.goalie) continue;
    // Lead the receiver slightly toward the opponent goal.
    const Vector2D target = *m.pos + Vector2D{1.5, 0.0};
    const double dist = target.dist(from);
    if (dist < opt.pass_min_dist || dist > opt.pass_max_dist) continue;
    if (!allow_backward && target.x < from.x - 8.0) continue;
    if (target.x > 0.0 && target.x > wm.offsideLineX()) continue;
    if (!lane_open(wm, from, target)) continue;
    const double open = std::min(nearest_opponent_dist(wm, target), 12.0);
    const double score = (target.x - from.x) * 0.6 + open * 1.5 - dist * 0.1;
    if (!best || score > best->score) best = PassCandidate{u, target, score};
  }
  return best;
}

BodyCommand handle_ball(const world::WorldModel& wm, bool set_play, const BallHandlerOptions& opt) {
  const Vector2D self = wm.self().pos.value_or(Vector2D{});
  const Vector2D goal{52.5, 0.0};
  const double pressure = nearest_opponent_dist(wm, self);
  // Set plays: exactly one kick, since any second touch by the kicker is a free_kick_fault.
  const double min_fraction = set_play ? 0.0 : 0.85;

  if (!set_play && self.dist(goal) < opt.shoot_dist)
    return kick_to_point(wm, shoot_target(wm), wm.server_param().ball_speed_max).command;

  if (auto pass = best_pass(wm, opt, set_play || pressure < opt.pressure_dist)) {
    // Pass when under pressure, on set plays, or when it gains ground.
    if (set_play || pressure < opt.pressure_dist || pass->target.x > self.x + 6.0)
      return kick_to_point(wm, pass->target, opt.pass_end_speed, min_fraction).command;
  }
  if (set_play || pressure < 1.5 || self.x < -36.0) {
    // Clear: long ball upfield toward the wing away from the centre of our goal.
    const Vector2D clear{std::min(self.x + 35.0, 45.0), self.y >= 0 ? 20.0 : -20.0};
    return kick_to_point(wm, clear, 1.2, min_fraction).command;
  }
  // Dribble toward the goal; bend away from the nearest opponent in front.
  Vector2D dir = (goal - self).with_length(1.0);
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (!o.known(5)) continue;
    const Vector2D r = *o.pos - self;
    if (r.length() < 6.0 && r.dot(dir) > 0.0) {
      const double side = r.cross(dir) > 0.0 ? 1.0 : -1.0;  // opponent on the left of the line -> go right
      dir = dir.rotated(side * 35.0);
      break;
    }
  }
  const Vector2D ball = wm.ball().pos.value_or(self);
  auto plan = plan_kick(wm.server_param(), wm.self_type(), ball - self, wm.ball().vel, wm.self().vel,
                        wm.self().body, dir * opt.dribble_speed);
  return plan.command;
}

}  // namespace fs::agent
