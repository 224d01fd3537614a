#include "fs/agent/defence.h"

#include <cmath>

#include "fs/agent/intercept.h"

namespace fs::agent {

DashNeed positioning_need(const world::WorldModel& wm, Vector2D target, const DefenceOptions& o) {
  const auto& self = wm.self();
  if (!self.pos) return DashNeed::Cruise;
  const double to_target = self.pos->dist(target);
  if (self.pos->x > wm.offsideLineX() + 0.5 && self.pos->x > 0.0) return DashNeed::Hurry;  // offside: get back
  if (!wm.ball().pos) return DashNeed::Cruise;
  const Vector2D ball = *wm.ball().pos;
  const bool ball_our_half = ball.x < 0.0;
  // On the wrong side of the ball near our goal: the defence line must be restored at once.
  if (ball_our_half && ball.x < self.pos->x - 1.0 && self.pos->dist(ball) < o.hurry_ball_dist && to_target > 2.0)
    return DashNeed::Hurry;
  if (ball_our_half && to_target > o.far_from_target) return DashNeed::Hurry;
  if (to_target < 3.0 && self.pos->dist(ball) > 30.0) return DashNeed::Recover;
  return DashNeed::Cruise;
}

std::optional<int> ball_holder_opponent(const world::WorldModel& wm) {
  if (!wm.ball().pos) return std::nullopt;
  const auto& sp = wm.server_param();
  const double r = wm.self_type().player_size + sp.ball_size + wm.self_type().kickable_margin + 0.3;
  std::optional<int> best;
  double best_d = r;
  for (int u = 1; u <= 11; ++u) {
    const auto& p = wm.opponents()[u];
    if (!p.known(3)) continue;
    const double d = p.pos->dist(*wm.ball().pos);
    if (d <= best_d) {
      best_d = d;
      best = u;
    }
  }
  return best;
}

std::optional<Vector2D> block_point(const world::WorldModel& wm, Vector2D dribbler, Vector2D runner_pos,
                                    Vector2D runner_vel, std::optional<double> runner_body, const DefenceOptions& o) {
  const Vector2D goal{-52.5, 0.0};
  const Vector2D dir = (goal - dribbler).with_length(1.0);
  RunnerState r;
  r.pos = runner_pos;
  r.vel = runner_vel;
  r.body = runner_body;
  for (int k = 1; k <= o.block_horizon; ++k) {
    const Vector2D p = dribbler + dir * (o.dribble_speed * k);
    if (p.x < -52.0) break;
    // Stand 1 m goal-side of the predicted ball.
    const Vector2D stand = p + dir * 1.0;
    if (cycles_to_reach(r, stand, 0.5, wm.self_type()) <= k) return stand;
  }
  return std::nullopt;
}

std::optional<Vector2D> my_block_target(const world::WorldModel& wm, int chaser, const DefenceOptions& o) {
  if (!o.block || wm.is_goalie() || !wm.self().pos || !wm.ball().pos) return std::nullopt;
  const Vector2D ball = *wm.ball().pos;
  if (ball.x > o.block_max_x || !ball_holder_opponent(wm)) return std::nullopt;
  int best = 0;
  double best_cost = o.block_max_dist;
  std::optional<Vector2D> mine;
  for (int u = 1; u <= 11; ++u) {
    if (u == chaser) continue;
    const auto& m = wm.teammates()[u];
    const bool self = u == wm.unum();
    if (!self && (!m.known(10) || m.goalie)) continue;
    const Vector2D pos = self ? *wm.self().pos : *m.pos;
    const Vector2D vel = self ? wm.self().vel : m.vel;
    const std::optional<double> body = self ? std::optional<double>(wm.self().body) : m.body;
    if (pos.x > ball.x + 5.0) continue;  // far on the wrong side of the ball: not a blocker
    const auto p = block_point(wm, ball, pos, vel, body, o);
    if (!p) continue;
    const double cost = pos.dist(*p);
    if (cost < best_cost || (cost == best_cost && u < best)) {
      best_cost = cost;
      best = u;
      if (self) mine = p;
    }
  }
  if (best != wm.unum()) return std::nullopt;
  return mine;
}

}  // namespace fs::agent
