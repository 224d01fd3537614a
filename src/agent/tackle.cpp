#include "fs/agent/tackle.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

double tackle_probability(Vector2D ball_rel, const rcss::ServerParam& sp, bool foul) {
  // Player::tackle: x > 0 uses tackle_dist, otherwise tackle_back_dist (0 in v19: always a fault).
  const double dist = ball_rel.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::abs(dist) <= 1e-5) return 0.0;
  const double e = foul ? sp.foul_exponent : sp.tackle_exponent;
  const double fail = std::pow(std::abs(ball_rel.x) / dist, e) + std::pow(std::abs(ball_rel.y) / sp.tackle_width, e);
  return std::clamp(1.0 - fail, 0.0, 1.0);
}

Vector2D tackle_ball_velocity(Vector2D ball_rel, Vector2D ball_vel, double body, double dir,
                              const rcss::ServerParam& sp) {
  const double a = std::abs(normalize_deg(dir));
  double power = (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - a / 180.0)) *
                 sp.tackle_power_rate;
  power *= 1.0 - 0.5 * std::abs(ball_rel.dir_deg()) / 180.0;
  Vector2D accel = Vector2D::polar(std::min(power, sp.ball_accel_max), body + dir);
  Vector2D v = ball_vel + accel;
  if (v.length() > sp.ball_speed_max) v = v.with_length(sp.ball_speed_max);
  return v;
}

bool ball_heading_into_our_goal(Vector2D pos, Vector2D vel, const rcss::ServerParam& sp, double margin,
                                Vector2D* crossing) {
  if (vel.x >= -1e-3) return false;
  const double goal_x = -52.5;
  // Total travel of a decaying ball: vel / (1 - decay).
  const double reach_x = pos.x + vel.x / (1.0 - sp.ball_decay);
  if (reach_x > goal_x) return false;
  const double t = (goal_x - pos.x) / vel.x;  // along the velocity line (in units of vel)
  const double y = pos.y + vel.y * t;
  if (crossing) *crossing = {goal_x, y};
  return std::abs(y) <= sp.goal_width * 0.5 + margin;
}

double tackle_direction_score(const world::WorldModel& wm, Vector2D ball_pos, Vector2D ball_vel) {
  const auto& sp = wm.server_param();
  if (ball_heading_into_our_goal(ball_pos, ball_vel, sp, 1.0)) return -1e6;
  const double speed = ball_vel.length();
  const Vector2D end = ball_pos + ball_vel / (1.0 - sp.ball_decay);
  // Away from our goal: the angle of the ball direction from "straight at our goal" matters most.
  const Vector2D our_goal{-52.5, 0.0};
  const double away = std::abs(normalize_deg(ball_vel.dir_deg() - (our_goal - ball_pos).dir_deg()));  // 0..180
  double score = away + 0.5 * (end.x - ball_pos.x);
  // Out over our goal line gives a corner: bad; over a touch line a kick-in: acceptable but not good.
  if (end.x < -52.5) score -= 60.0;
  if (std::abs(end.y) > 34.0) score -= 15.0;
  // Opponents near the ball's path take it: penalise by how close the path passes them.
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (!o.known(5)) continue;
    Vector2D b = ball_pos, v = ball_vel;
    for (int k = 1; k <= 15 && v.length() > 0.2; ++k) {
      b += v;
      v *= sp.ball_decay;
      // A player covers ~0.9 m per cycle: the ball is taken if he is closer than that times k.
      if (o.pos->dist(b) < 1.0 + 0.8 * k) {
        score -= 40.0 * (1.0 - k / 16.0);
        break;
      }
    }
  }
  return score + 5.0 * speed;
}

std::optional<TackleChoice> choose_tackle(const world::WorldModel& wm, const TackleOptions& opt) {
  const auto& self = wm.self();
  const auto& ball = wm.ball();
  if (!self.pos || !ball.pos || ball.pos_count > 1 || self.tackle_expires > 0) return std::nullopt;
  if (wm.gameMode().type != world::GameType::PlayOn) return std::nullopt;
  const auto& sp = wm.server_param();
  const Vector2D rel = (*ball.pos - *self.pos).rotated(-self.body);
  const double prob = tackle_probability(rel, sp);
  const bool danger = ball.pos->dist(Vector2D{-52.5, 0.0}) < opt.danger_dist;
  if (prob < (danger ? std::min(opt.danger_probability, opt.min_probability) : opt.min_probability))
    return std::nullopt;
  if (wm.kickable()) return std::nullopt;  // a kick is better than a tackle
  const bool in_our_area = ball.pos->x < -36.0 && std::abs(ball.pos->y) < 20.16;
  if (wm.is_goalie() && in_our_area) return std::nullopt;  // the goalie catches there

  // Does an opponent control the ball? Is one standing in the tackle's way (a foul from behind)?
  const double kickable = wm.self_type().player_size + sp.ball_size + wm.self_type().kickable_margin;
  bool opp_controls = false;
  const double ball_dist = self.pos->dist(*ball.pos);
  const double ball_angle = (*ball.pos - *self.pos).dir_deg();
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (!o.known(2)) continue;
    if (o.pos->dist(*ball.pos) > kickable + opt.opponent_control_margin) continue;
    opp_controls = true;
    // Referee::checkFoul: opponent nearer than the ball, inside the corridor toward it, facing away from us.
    const Vector2D r = (*o.pos - *self.pos).rotated(-ball_angle);
    const bool in_corridor = r.x >= 0.0 && r.length() <= ball_dist && std::abs(r.y) <= 2.0 * sp.player_size + 0.1;
    const bool facing_away = !o.body || std::abs(normalize_deg(*o.body - ball_angle)) <= 90.0;
    if (in_corridor && facing_away) return std::nullopt;
  }
  const bool into_goal = ball_heading_into_our_goal(*ball.pos, ball.vel, sp, 1.0);
  if (!opp_controls && !(into_goal || !opt.loose_ball_into_goal_only)) return std::nullopt;

  std::optional<TackleChoice> best;
  double best_score = -1e18;
  for (double d = -180.0; d < 180.0 - 1e-9; d += opt.dir_step) {
    const Vector2D v = tackle_ball_velocity(rel, ball.vel, self.body, d, sp);
    const double s = tackle_direction_score(wm, *ball.pos, v);
    if (s > best_score) {
      best_score = s;
      best = TackleChoice{d, prob, v};
    }
  }
  if (best && best_score <= -1e5) return std::nullopt;  // every direction puts it into our goal
  return best;
}

}  // namespace fs::agent
