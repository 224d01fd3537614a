#include "fs/agent/intercept_table.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

namespace {

// rcssserver player.cpp dash(): direction rate of the v19 dash (side_dash_rate at 90 deg, back_dash_rate at
// 180, linear in between).
double dash_dir_rate(const rcss::ServerParam& sp, double dir) {
  const double a = std::abs(dir);
  const double r = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                            : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(r, 0.0, 1.0);
}

// The moving state of our body during a simulated plan (object.cpp _inc with accel capped at
// player_accel_max and speed at player_speed_max, then decay).
struct Body {
  Vector2D pos, vel;
  double body = 0.0;
  double stamina = 8000.0;
};

void step_body(Body& b, Vector2D accel, const rcss::ServerParam& sp, const world::PlayerTypeParams& t) {
  if (accel.length() > sp.player_accel_max) accel = accel.with_length(sp.player_accel_max);
  b.vel += accel;
  if (b.vel.length() > t.player_speed_max) b.vel = b.vel.with_length(t.player_speed_max);
  b.pos += b.vel;
  b.vel *= t.player_decay;
}

// Dash power that keeps stamina above the recovery-decrement threshold (recovery lost there is lost for the
// half); a player who has nothing left still dashes with what one cycle recovers.
double safe_power(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, double stamina, double reserve) {
  const double keep = sp.recover_dec_thr * sp.stamina_max + reserve;
  return std::clamp(stamina + t.stamina_inc_max - keep, t.stamina_inc_max, sp.max_dash_power);
}

bool inside_their_penalty_area(Vector2D p) { return p.x > 52.5 - 16.5 && std::abs(p.y) < 20.16; }

}  // namespace

void BallPath::build(Vector2D p, Vector2D v, double decay, int max_steps) {
  max_steps = std::clamp(max_steps, 1, kMaxSteps);
  size = 0;
  for (int i = 0; i < max_steps; ++i) {
    pos[static_cast<std::size_t>(i)] = p;
    vel[static_cast<std::size_t>(i)] = v;
    ++size;
    if (std::abs(p.x) > 52.5 + 5.0 || std::abs(p.y) > 34.0 + 5.0) break;
    p += v;
    v *= decay;
  }
}

void DashDistanceTable::build(const world::PlayerTypeParams& t, double effort) {
  double v = 0.0, d = 0.0;
  dist[0] = 0.0;
  for (int n = 1; n < kMax; ++n) {
    v = std::min(v + std::min(1.0, 100.0 * t.dash_power_rate * effort), t.player_speed_max);
    d += v;
    v *= t.player_decay;
    dist[static_cast<std::size_t>(n)] = d;
  }
}

int DashDistanceTable::cycles_for(double distance) const {
  if (distance <= 0.0) return 0;
  const auto it = std::lower_bound(dist.begin(), dist.end(), distance);
  if (it == dist.end()) {
    // Beyond the table: top speed from there on.
    const double top = dist[kMax - 1] - dist[kMax - 2];
    return kMax - 1 + static_cast<int>(std::ceil((distance - dist[kMax - 1]) / std::max(top, 1e-3)));
  }
  return static_cast<int>(it - dist.begin());
}

SelfReach InterceptTable::simulate_self(const world::WorldModel& wm, const BallPath& path,
                                        const InterceptOptionsV2& opt) {
  SelfReach best;
  if (!wm.self().pos || path.size == 0) return best;
  const auto& sp = wm.server_param();
  const auto& t = wm.self_type();
  const auto& me = wm.self();
  const double kickable = t.player_size + t.kickable_margin + sp.ball_size;
  const double control = std::max(0.3, kickable - opt.control_buffer);
  const double effort = std::max(me.effort, 0.1);
  const double rate = t.dash_power_rate * effort;
  const Vector2D p0 = *me.pos;
  if (p0.dist(path.pos[0]) <= kickable) {
    best.step = 0;
    best.point = path.pos[0];
    return best;
  }
  const int last = std::min(path.size - 1, opt.max_steps);
  Vector2D drift = p0;  // where we are after n steps without any command
  Vector2D dvel = me.vel;
  for (int n = 1; n <= last; ++n) {
    drift += dvel;
    dvel *= t.player_decay;
    const Vector2D target = path.pos[static_cast<std::size_t>(n)];
    best.point = target;
    // (a) The ball comes to us: no dash at all (a turn toward it is free).
    if (drift.dist(target) <= control) {
      best.step = n;
      best.turns = best.dashes = 0;
      best.omni = false;
      const double diff = normalize_deg((target - p0).dir_deg() - me.body);
      best.first = std::abs(diff) > 10.0
                       ? BodyCommand::turn(std::clamp(diff * (1.0 + t.inertia_moment * me.vel.length()), -180.0, 180.0))
                       : BodyCommand::none();
      return best;
    }
    // (b) Omni dash: short distances, dash toward the target without turning (direction rate loss).
    if (p0.dist(target) < opt.omni_max_dist) {
      Body b{p0, me.vel, me.body, me.stamina};
      BodyCommand first;
      for (int k = 1; k <= n; ++k) {
        const Vector2D rel = target - (b.pos + b.vel);
        double dir = normalize_deg(rel.dir_deg() - b.body);
        if (sp.dash_angle_step > 1e-9) dir = sp.dash_angle_step * std::round(dir / sp.dash_angle_step);
        const double r = rate * dash_dir_rate(sp, dir);
        const double power = std::min(safe_power(sp, t, b.stamina, opt.stamina_reserve), rel.length() / std::max(r, 1e-9));
        if (k == 1) first = BodyCommand::dash(power, dir);
        step_body(b, Vector2D::polar(power * r, b.body + dir), sp, t);
        b.stamina += t.stamina_inc_max - power;
        if (b.pos.dist(target) <= control) {
          best.step = n;
          best.turns = 0;
          best.dashes = k;
          best.omni = true;
          best.first = first;
          return best;
        }
      }
    }
    // (c) Turn until the body points at the target (speed-dependent turn), then dash straight.
    {
      Body b{p0, me.vel, me.body, me.stamina};
      int turns = 0;
      BodyCommand first;
      bool ok = true;
      for (;;) {
        const Vector2D rel = target - (b.pos + b.vel);
        const double d = rel.length();
        const double tol = std::max(opt.turn_tolerance, d > control ? std::asin(control / d) * kRadToDeg : 90.0);
        const double diff = normalize_deg(rel.dir_deg() - b.body);
        if (std::abs(diff) <= tol) break;
        if (turns >= n) { ok = false; break; }
        const double max_turn = sp.maxmoment / (1.0 + t.inertia_moment * b.vel.length());
        const double turned = std::clamp(diff, -max_turn, max_turn);
        if (turns == 0)
          first = BodyCommand::turn(std::clamp(diff * (1.0 + t.inertia_moment * b.vel.length()), -180.0, 180.0));
        b.body = normalize_deg(b.body + turned);
        step_body(b, {}, sp, t);
        b.stamina += t.stamina_inc_max;
        ++turns;
      }
      if (ok) {
        if (b.pos.dist(target) <= control) {
          best.step = n;
          best.turns = turns;
          best.dashes = 0;
          best.omni = false;
          best.first = first;
          return best;
        }
        for (int k = 1; turns + k <= n; ++k) {
          // Dash along the body, re-aimed by a small dash angle (v19 dash direction) so that a turn which came
          // out a little short (player_rand) does not cost another turn.
          const Vector2D rel = target - (b.pos + b.vel);
          double dir = normalize_deg(rel.dir_deg() - b.body);
          dir = std::abs(dir) <= opt.turn_tolerance + 5.0 ? dir : 0.0;
          if (sp.dash_angle_step > 1e-9) dir = sp.dash_angle_step * std::round(dir / sp.dash_angle_step);
          const double r = rate * dash_dir_rate(sp, dir);
          const Vector2D u = Vector2D::polar(1.0, b.body + dir);
          const double along = rel.dot(u);
          const double power = std::clamp(along / std::max(r, 1e-9), 0.0, safe_power(sp, t, b.stamina, opt.stamina_reserve));
          if (turns == 0 && k == 1) first = BodyCommand::dash(power, dir);
          step_body(b, u * (power * r), sp, t);
          b.stamina += t.stamina_inc_max - power;
          if (b.pos.dist(target) <= control) {
            best.step = n;
            best.turns = turns;
            best.dashes = k;
            best.omni = false;
            best.first = first;
            return best;
          }
        }
      }
    }
  }
  best.step = 1000;
  best.point = path.pos[static_cast<std::size_t>(last)];
  // Not reachable within the path: run toward where the ball ends.
  const double diff = normalize_deg((best.point - p0).dir_deg() - me.body);
  best.first = std::abs(diff) > opt.turn_tolerance
                   ? BodyCommand::turn(std::clamp(diff * (1.0 + t.inertia_moment * me.vel.length()), -180.0, 180.0))
                   : BodyCommand::dash(safe_power(sp, t, me.stamina, opt.stamina_reserve), 0.0);
  return best;
}

int InterceptTable::player_cycles_to(const world::PlayerObject& p, Vector2D target, double control,
                                     const DashDistanceTable& dashes, const InterceptOptionsV2& opt) {
  if (!p.pos) return 1000;
  const Vector2D start = *p.pos + p.vel;  // one cycle of drift (player_decay makes the rest small)
  const Vector2D rel = target - start;
  const double d = rel.length();
  const double dist = d - control;
  if (dist <= 0.0) return 0;
  int turns = 0;
  double run = dist;
  if (p.body) {
    const double diff = std::abs(normalize_deg(rel.dir_deg() - *p.body));
    const double tol = std::max(15.0, std::asin(std::min(1.0, control / std::max(d, 1e-6))) * kRadToDeg);
    if (diff > tol) {
      if (d < 10.0 && diff > 90.0) run = dist / 0.7;  // back dash: back_dash_rate
      else turns = diff > 120.0 ? 2 : 1;
    }
  } else {
    turns = 1;
  }
  const int bonus = std::min(p.pos_count, opt.age_bonus_max);
  return std::max(0, turns + dashes.cycles_for(run) - bonus);
}

void InterceptTable::update(const world::WorldModel& wm) {
  self_ = SelfReach{};
  mate_ = PlayerReach{};
  opp_ = PlayerReach{};
  path_.size = 0;
  if (!wm.ball().pos) return;
  const auto& sp = wm.server_param();
  if (!dashes_built_) {
    // Others are assumed to be of the default type (their types are not announced).
    dashes_.build(world::PlayerTypeParams{});
    dashes_built_ = true;
  }
  const Vector2D ball = *wm.ball().pos;
  const double kickable0 = 0.3 + 0.7 + sp.ball_size;
  bool opp_holds = false;
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (o.known(2) && o.pos->dist(ball) < kickable0) opp_holds = true;
  }
  path_.build(ball, opp_holds ? Vector2D{} : wm.ball().vel, sp.ball_decay, options_.max_steps + 1);
  self_ = simulate_self(wm, path_, options_);

  auto scan = [&](const std::array<world::PlayerObject, 12>& team, bool mates, PlayerReach& out) {
    for (int u = 1; u <= 11; ++u) {
      if (mates && u == wm.unum()) continue;
      const auto& p = team[u];
      if (!p.known(mates ? options_.mate_max_age : options_.opp_max_age)) continue;
      for (int n = 0; n < path_.size && n < out.step; ++n) {
        const Vector2D b = path_.pos[static_cast<std::size_t>(n)];
        double control = kickable0 - (mates ? options_.mate_control_buffer : 0.0);
        if (!mates && p.goalie && inside_their_penalty_area(b)) control = std::hypot(sp.catchable_area_l, 0.5);
        if (player_cycles_to(p, b, control, dashes_, options_) <= n) {
          out.step = n;
          out.unum = u;
          out.point = b;
          break;
        }
      }
    }
  };
  scan(wm.teammates(), true, mate_);
  scan(wm.opponents(), false, opp_);
  // Opponents seen without a number count too (they are often the ones near the ball, seen from far).
  for (const auto& p : wm.unknown_players()) {
    if (p.teammate == std::optional<bool>(true) || !p.pos) continue;
    for (int n = 0; n < path_.size && n < opp_.step; ++n) {
      const Vector2D b = path_.pos[static_cast<std::size_t>(n)];
      if (player_cycles_to(p, b, kickable0, dashes_, options_) <= n) {
        opp_.step = n;
        opp_.unum = 0;
        opp_.point = b;
        break;
      }
    }
  }
}

bool should_chase(const InterceptTable& t, bool opponent_clause) {
  const int s = t.self_step();
  if (s >= 1000) return false;
  return s <= 3 || (s <= t.mate_step() && (!opponent_clause || s < t.opp_step() + 3));
}

}  // namespace fs::agent
