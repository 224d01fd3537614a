#include "fs/scenario/scripted_attack.h"

#include <algorithm>
#include <cmath>

#include "fs/sim/player_type.h"

namespace fs::scenario {

ScriptedAttack::ScriptedAttack(sim::Side side, std::vector<int> unums, ScriptedAttackOptions options,
                               std::uint64_t seed)
    : side_(side), unums_(std::move(unums)), options_(std::move(options)), rng_(seed) {}

void ScriptedAttack::run_to(sim::Engine& e, const sim::PlayerState& p, Vector2D to, double power) {
  const Vector2D d = to - p.pos;
  if (d.length() < 0.5) return;
  const double diff = normalize_deg(d.dir_deg() - p.body);
  if (std::abs(diff) > 12.0) {
    // Turn moment needed for `diff` at the current speed (rcssserver: actual = moment / (1 + inertia * speed)).
    const double inertia = e.server_param().inertia_moment;
    e.queue(side_, p.unum, sim::cmd::Turn{std::clamp(diff * (1.0 + inertia * p.vel.length()), -180.0, 180.0)});
  } else {
    e.queue(side_, p.unum, sim::cmd::Dash{power, 0.0});
  }
}

void ScriptedAttack::kick_to_velocity(sim::Engine& e, const sim::PlayerState& p, Vector2D vel) {
  const auto& sp = e.server_param();
  const auto& ball = e.ball();
  // rcssserver: accel = power * kick_power_rate * (1 - 0.25 dir/180 - 0.25 gap/kickable_margin), along body + dir.
  const Vector2D accel = vel - ball.vel;
  const double dir = normalize_deg(accel.dir_deg() - p.body);
  const Vector2D rel = ball.pos - p.pos;
  const double ball_dir = std::abs(normalize_deg(rel.dir_deg() - p.body));
  const double gap = std::max(0.0, rel.length() - sp.player_size - sp.ball_size);
  const double rate = sp.kick_power_rate * (1.0 - 0.25 * ball_dir / 180.0 - 0.25 * gap / sp.kickable_margin);
  const double power = std::clamp(accel.length() / std::max(rate, 1e-6), 0.0, sp.maxpower);
  e.queue(side_, p.unum, sim::cmd::Kick{power, dir});
}

void ScriptedAttack::act(sim::Engine& e) {
  if (e.play_mode() != rcss::PlayMode::PlayOn) return;
  const auto& sp = e.server_param();
  const auto& ball = e.ball();
  const double goal_x = side_ == sim::Side::Right ? -52.5 : 52.5;
  const Vector2D goal{goal_x, 0.0};
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // The attacker nearest to the ball (by where the ball will be in 3 cycles) chases a loose ball.
  const Vector2D ball_soon = ball.pos + ball.vel * (1.0 + sp.ball_decay + sp.ball_decay * sp.ball_decay);
  int chaser = -1;
  double best = 1e9;
  for (std::size_t i = 0; i < unums_.size(); ++i) {
    const sim::PlayerState* p = e.find_player(side_, unums_[i]);
    if (!p || !p->enabled) continue;
    const double d = p->pos.dist(ball_soon);
    if (d < best) best = d, chaser = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < unums_.size(); ++i) {
    const sim::PlayerState* p = e.find_player(side_, unums_[i]);
    if (!p || !p->enabled) continue;
    const double kickable = sim::kickable_area(e.player_types()[static_cast<std::size_t>(p->type)], sp);
    if (p->pos.dist(ball.pos) <= kickable - 0.05) {
      if (p->pos.dist(goal) < options_.shoot_distance) {
        const double y = (unit(rng_) < 0.5 ? -1.0 : 1.0) * (2.0 + 4.0 * unit(rng_));
        kick_to_velocity(e, *p, (Vector2D{goal_x, y} - ball.pos).with_length(sp.ball_speed_max));
        ++shots_;
        continue;
      }
      double pressure = 1e9;  // distance of the nearest opponent
      for (const auto& o : e.players())
        if (o.enabled && o.side != side_) pressure = std::min(pressure, o.pos.dist(p->pos));
      if (pressure < options_.pressed_distance || unit(rng_) < options_.pass_probability) {
        // Pass to an attacker nearer the goal whose lane no opponent of ours is close to.
        int to = -1;
        for (std::size_t j = 0; j < unums_.size(); ++j) {
          const sim::PlayerState* q = e.find_player(side_, unums_[j]);
          if (j == i || !q || !q->enabled) continue;
          const double len = q->pos.dist(ball.pos);
          if (q->pos.dist(goal) > p->pos.dist(goal) - 3.0 || len < 5.0 || len > 30.0) continue;
          bool open = true;
          for (const auto& o : e.players()) {
            if (!o.enabled || o.side == side_) continue;
            const Vector2D a = q->pos - ball.pos, b = o.pos - ball.pos;
            const double t = std::clamp((a.x * b.x + a.y * b.y) / (len * len), 0.0, 1.0);
            if ((ball.pos + a * t).dist(o.pos) < 2.0 + 0.15 * t * len) open = false;
          }
          if (open) to = static_cast<int>(j);
        }
        if (to >= 0) {
          const sim::PlayerState* q = e.find_player(side_, unums_[static_cast<std::size_t>(to)]);
          const double dist = q->pos.dist(ball.pos);
          const double v0 = std::min(sp.ball_speed_max, dist * (1.0 - sp.ball_decay) + 0.6);
          kick_to_velocity(e, *p, (q->pos - ball.pos).with_length(v0));
          ++passes_;
          continue;
        }
      }
      // Dribble: toward the goal, bent toward this attacker's spot.
      const Vector2D aim = (goal - p->pos).with_length(1.0) + (options_.spots[i] - p->pos).with_length(1.0);
      kick_to_velocity(e, *p, aim.with_length(options_.dribble_speed));
      continue;
    }
    if (static_cast<int>(i) == chaser) {
      run_to(e, *p, ball_soon, sp.max_dash_power);
    } else {
      run_to(e, *p, options_.spots[i], options_.dash_power);
    }
  }
}

}  // namespace fs::scenario
