#include "fs/agent/smart_kick.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "fs/world/kick_model.h"

namespace fs::agent {

namespace {

constexpr int kSpots = 12 + 15 + 20;

// Ball spots of the kickable area relative to the kicker: three rings (30 / 50 / 70 % of the kickable margin
// outside the body), 12 / 15 / 20 directions, clamped to the body and kickable buffers.
int make_spots(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, const SmartKickOptions& o,
               std::array<Vector2D, kSpots>& out) {
  const double inner = t.player_size + sp.ball_size + o.body_buffer;
  const double outer = t.player_size + sp.ball_size + t.kickable_margin - o.kickable_buffer;
  const std::array<double, 3> frac{0.3, 0.5, 0.7};
  const std::array<int, 3> divs{12, 15, 20};
  int n = 0;
  for (int r = 0; r < 3; ++r) {
    const double rad = std::clamp(t.player_size + sp.ball_size + t.kickable_margin * frac[r], inner, outer);
    for (int k = 0; k < divs[r]; ++k) out[static_cast<std::size_t>(n++)] = Vector2D::polar(rad, 360.0 * k / divs[r]);
  }
  return n;
}

double max_accel(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D rel, double body) {
  return std::min(sp.maxpower * world::kick_rate(sp, t, rel, body), sp.ball_accel_max);
}

// Largest lambda with |lambda u - v| <= a (the far intersection), 0 when the ray misses.
double far_speed(Vector2D v, Vector2D u, double a) {
  const double along = v.dot(u);
  const double perp2 = std::max(0.0, v.length_sq() - along * along);
  const double disc = a * a - perp2;
  if (disc < 0.0) return 0.0;
  return std::max(0.0, along + std::sqrt(disc));
}

bool near_opponent(Vector2D p, std::span<const Vector2D> opps, double radius) {
  for (const auto& o : opps)
    if (o.dist(p) < radius) return true;
  return false;
}

struct Candidate {
  bool valid = false;
  bool reach = false;
  bool safe = false;
  int kicks = 9;
  double speed = 0.0;
  Vector2D release;
  Vector2D first_vel;  // ball velocity wanted right after the first kick
};

bool better(const Candidate& a, const Candidate& b) {
  if (!b.valid) return a.valid;
  if (!a.valid) return false;
  if (a.reach != b.reach) return a.reach;
  if (a.reach) {
    if (a.safe != b.safe) return a.safe;
    if (a.kicks != b.kicks) return a.kicks < b.kicks;
    return a.speed > b.speed + 1e-9;
  }
  if (a.safe != b.safe) return a.safe;
  if (std::abs(a.speed - b.speed) > 1e-6) return a.speed > b.speed;
  return a.kicks < b.kicks;
}

}  // namespace

double max_kick_speed(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                      Vector2D ball_vel, double body, double dir) {
  const double a = max_accel(sp, t, ball_rel, body);
  return std::min(sp.ball_speed_max, far_speed(ball_vel, Vector2D::polar(1.0, dir), a));
}

BodyCommand kick_for_velocity(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                              Vector2D ball_vel, double body, Vector2D want) {
  const double rate = world::kick_rate(sp, t, ball_rel, body);
  Vector2D accel = want - ball_vel;
  const double a = max_accel(sp, t, ball_rel, body);
  if (accel.length() > a) accel = accel.with_length(a);
  const double power = rate > 1e-9 ? std::min(sp.maxpower, accel.length() / rate) : sp.maxpower;
  return BodyCommand::kick(power, normalize_deg(accel.dir_deg() - body));
}

KickSequence plan_smart_kick(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, const KickState& s,
                             double dir, double speed, double min_speed, std::span<const Vector2D> opps,
                             const SmartKickOptions& o) {
  KickSequence out;
  const double kickable = t.player_size + sp.ball_size + t.kickable_margin;
  const Vector2D rel0 = s.ball_pos - s.self_pos;
  if (rel0.length() > kickable) return out;
  speed = std::min(speed, sp.ball_speed_max);
  min_speed = std::min(min_speed, speed);
  const Vector2D u = Vector2D::polar(1.0, dir);
  const double d = sp.ball_decay;
  const double pd = t.player_decay;
  // Our drift without dashes: positions at the second and third kick, and when the ball lands after them.
  const Vector2D p1 = s.self_pos + s.self_vel;
  const Vector2D p2 = p1 + s.self_vel * pd;
  const Vector2D p3 = p2 + s.self_vel * pd * pd;
  const Vector2D p4 = p3 + s.self_vel * pd * pd * pd;
  const double body_clear = t.player_size + sp.ball_size + 0.05;

  // A release from `ball` (velocity `vel`) at our position `p` at `tau` cycles from now: speed reached and
  // whether the ball's next position is clear of our body (at `p_next`) and of the opponents.
  auto release = [&](Vector2D ball, Vector2D vel, Vector2D p, Vector2D p_next, int tau, Candidate& c) {
    const double lam = std::min(far_speed(vel, u, max_accel(sp, t, ball - p, s.body)), sp.ball_speed_max);
    c.speed = std::min(lam, speed);
    c.release = u * c.speed;
    c.reach = c.speed >= min_speed - 1e-9;
    const Vector2D land = ball + c.release;
    if (land.dist(p_next) < body_clear) return false;
    if (near_opponent(land, opps, o.opp_reach + 0.8 * tau)) c.safe = false;
    return true;
  };

  Candidate best;
  // One kick.
  {
    Candidate c;
    c.valid = true;
    c.kicks = 1;
    c.safe = !near_opponent(s.ball_pos, opps, o.opp_tackle_reach * 0.5);
    if (release(s.ball_pos, s.ball_vel, s.self_pos, p1, 0, c)) {
      c.first_vel = c.release;
      best = c;
    }
  }
  std::array<Vector2D, kSpots> spots{};
  const int ns = make_spots(sp, t, o, spots);
  const double a0 = max_accel(sp, t, rel0, s.body);
  if (o.max_kicks >= 2 && !(best.reach && best.safe)) {
    for (int i = 0; i < ns; ++i) {
      const Vector2D s1 = p1 + spots[static_cast<std::size_t>(i)];
      const Vector2D v1 = s1 - s.ball_pos;
      if (v1.length() > sp.ball_speed_max || (v1 - s.ball_vel).length() > a0) continue;
      const bool safe1 = !near_opponent(s1, opps, o.opp_reach);
      Candidate c;
      c.valid = true;
      c.kicks = 2;
      c.safe = safe1;
      c.first_vel = v1;
      if (release(s1, v1 * d, p1, p2, 1, c) && better(c, best)) best = c;
      if (o.max_kicks < 3 || (best.reach && best.safe && best.kicks <= 2)) continue;
      const double a1 = max_accel(sp, t, s1 - p1, s.body);
      for (int j = 0; j < ns; ++j) {
        const Vector2D s2 = p2 + spots[static_cast<std::size_t>(j)];
        const Vector2D v2 = s2 - s1;
        if (v2.length() > sp.ball_speed_max || (v2 - v1 * d).length() > a1) continue;
        Candidate c3;
        c3.valid = true;
        c3.kicks = 3;
        c3.safe = safe1 && !near_opponent(s2, opps, o.opp_reach + 0.8);
        c3.first_vel = v1;
        if (release(s2, v2 * d, p2, p3, 2, c3) && better(c3, best)) best = c3;
      }
    }
  }
  (void)p4;
  if (!best.valid) return out;
  out.found = true;
  out.kicks = best.kicks;
  out.speed = best.speed;
  out.release_vel = best.release;
  out.safe = best.safe;
  out.first = kick_for_velocity(sp, t, rel0, s.ball_vel, s.body, best.first_vel);
  out.next_ball_vel = world::ball_velocity_after_kick(sp, t, rel0, s.ball_vel, s.body, out.first.a, out.first.b);
  return out;
}

int collect_opponents(const world::WorldModel& wm, std::span<Vector2D> out, int max_age) {
  int n = 0;
  for (int u = 1; u <= 11 && n < static_cast<int>(out.size()); ++u) {
    const auto& p = wm.opponents()[u];
    if (p.known(max_age)) out[static_cast<std::size_t>(n++)] = *p.pos + p.vel;
  }
  for (const auto& p : wm.unknown_players()) {
    if (n >= static_cast<int>(out.size())) break;
    if (p.teammate != std::optional<bool>(true) && p.pos) out[static_cast<std::size_t>(n++)] = *p.pos;
  }
  return n;
}

namespace {

KickState kick_state(const world::WorldModel& wm) {
  KickState s;
  s.self_pos = wm.self().pos.value_or(Vector2D{});
  s.self_vel = wm.self().vel;
  s.body = wm.self().body;
  s.ball_pos = wm.ball().pos.value_or(s.self_pos);
  s.ball_vel = wm.ball().vel;
  return s;
}

}  // namespace

KickSequence smart_kick(const world::WorldModel& wm, Vector2D target, double speed, double min_speed,
                        const SmartKickOptions& options) {
  std::array<Vector2D, 24> opp{};
  const int n = collect_opponents(wm, opp);
  const KickState s = kick_state(wm);
  return plan_smart_kick(wm.server_param(), wm.self_type(), s, (target - s.ball_pos).dir_deg(), speed, min_speed,
                         std::span<const Vector2D>(opp.data(), static_cast<std::size_t>(n)), options);
}

BodyCommand hold_ball(const world::WorldModel& wm) {
  const auto& sp = wm.server_param();
  const auto& t = wm.self_type();
  const KickState s = kick_state(wm);
  const Vector2D rel0 = s.ball_pos - s.self_pos;
  const double kickable = t.player_size + sp.ball_size + t.kickable_margin;
  if (!wm.ball().pos || rel0.length() > kickable) return BodyCommand::none();
  std::array<Vector2D, 24> opp{};
  const int no = collect_opponents(wm, opp);
  const SmartKickOptions o;
  std::array<Vector2D, kSpots> spots{};
  const int ns = make_spots(sp, t, o, spots);
  const Vector2D p1 = s.self_pos + s.self_vel;
  const double a0 = max_accel(sp, t, rel0, s.body);
  double best_score = -1e9;
  Vector2D best_vel = -s.ball_vel;  // fallback: stop the ball
  for (int i = 0; i < ns; ++i) {
    const Vector2D rel = spots[static_cast<std::size_t>(i)];
    const Vector2D s1 = p1 + rel;
    const Vector2D v1 = s1 - s.ball_pos;
    if ((v1 - s.ball_vel).length() > a0) continue;
    // It must be possible to stop the ball there next cycle.
    if ((v1 * sp.ball_decay).length() > max_accel(sp, t, rel, s.body)) continue;
    double opp_dist = 10.0;
    for (int k = 0; k < no; ++k) opp_dist = std::min(opp_dist, opp[static_cast<std::size_t>(k)].dist(s1));
    // Far from the opponents first; then a good kick rate (in front, close) and a small touch.
    const double score = opp_dist + 2.0 * world::kick_rate(sp, t, rel, s.body) / t.kick_power_rate -
                         0.2 * v1.length();
    if (score > best_score) {
      best_score = score;
      best_vel = v1;
    }
  }
  if (best_score < -1e8) best_vel = Vector2D{};
  return kick_for_velocity(sp, t, rel0, s.ball_vel, s.body, best_vel);
}

BodyCommand turn_with_ball(const world::WorldModel& wm, double dir) {
  const auto& sp = wm.server_param();
  const auto& t = wm.self_type();
  const KickState s = kick_state(wm);
  const double kickable = t.player_size + sp.ball_size + t.kickable_margin;
  const Vector2D ball_next = s.ball_pos + s.ball_vel;
  const Vector2D self_next = s.self_pos + s.self_vel;
  if (ball_next.dist(self_next) < kickable - 0.2 &&
      ball_next.dist(self_next) > t.player_size + sp.ball_size + 0.05) {
    const double diff = normalize_deg(dir - s.body);
    return BodyCommand::turn(std::clamp(diff * (1.0 + t.inertia_moment * s.self_vel.length()), -180.0, 180.0));
  }
  return hold_ball(wm);
}

}  // namespace fs::agent
