#include "fs/agent/action_planner.h"

#include <algorithm>
#include <cmath>

#include "fs/agent/smart_kick.h"

namespace fs::agent {

namespace {

constexpr double kOppControl = 0.3 + 0.7 + 0.085 + 0.3;  // default kickable area plus a little tackle reach
constexpr double kGoalieControl = 1.3 + 0.2;             // reliable catch radius (section 0) plus a dive

bool in_their_area(Vector2D p) { return p.x > 36.0 && std::abs(p.y) < 20.16; }
bool in_pitch(Vector2D p) { return std::abs(p.x) < 51.5 && std::abs(p.y) < 33.0; }
bool in_our_area(Vector2D p) { return p.x < -36.0 && std::abs(p.y) < 20.16; }

}  // namespace

const char* to_string(ActionKind k) {
  switch (k) {
    case ActionKind::None: return "none";
    case ActionKind::Shoot: return "shoot";
    case ActionKind::Pass: return "pass";
    case ActionKind::Dribble: return "dribble";
    case ActionKind::Hold: return "hold";
    case ActionKind::Clear: return "clear";
  }
  return "?";
}

double field_value(Vector2D p) {
  const Vector2D goal{52.5, 0.0};
  // Ball x and closeness to their goal; the ball near our own goal costs as much again.
  const Vector2D own{-52.5, 0.0};
  return p.x + std::max(0.0, 40.0 - p.dist(goal)) - std::max(0.0, 20.0 - p.dist(own));
}

int ball_cycles_for(double dist, double speed, double decay) {
  // dist = speed (1 - decay^n) / (1 - decay)  ->  n = log(1 - dist (1 - decay) / speed) / log(decay)
  if (dist <= 0.0) return 0;
  const double x = 1.0 - dist * (1.0 - decay) / std::max(speed, 1e-9);
  if (x <= 0.0) return 1000;
  return static_cast<int>(std::ceil(std::log(x) / std::log(decay)));
}

double first_speed_for_dist(const rcss::ServerParam& sp, double dist, double end_speed) {
  return std::min(sp.ball_speed_max, dist * (1.0 - sp.ball_decay) + end_speed);
}

int ActionPlanner::opponent_margin(const world::WorldModel& wm, Vector2D from, Vector2D u, double speed, int steps,
                                   int kick_delay) const {
  const double d = wm.server_param().ball_decay;
  InterceptOptionsV2 io;
  int margin = 1000;
  auto check = [&](const world::PlayerObject& o) {
    if (!o.known(options_.opp_max_age)) return;
    Vector2D b = from;
    double v = speed;
    for (int k = 1; k <= steps; ++k) {
      b += u * v;
      v *= d;
      const double control = o.goalie && in_their_area(b) ? kGoalieControl : kOppControl;
      // Cheap lower bound first: nobody covers more than ~1 m per cycle.
      const double gap = o.pos->dist(b) - control;
      const int t_ball = k + kick_delay;
      if (gap - 1.05 * (t_ball + margin + 3) > 0.0) continue;
      const int c = InterceptTable::player_cycles_to(o, b, control, dashes_, io) + options_.opp_react_delay;
      margin = std::min(margin, c - t_ball);
    }
  };
  for (int n = 1; n <= 11; ++n) check(wm.opponents()[static_cast<std::size_t>(n)]);
  for (const auto& o : wm.unknown_players())
    if (o.teammate != std::optional<bool>(true)) check(o);
  return margin;
}

PlannedAction ActionPlanner::plan(const world::WorldModel& wm) {
  evaluated_ = 0;
  PlannedAction best;
  if (!wm.self().pos || !wm.ball().pos || !wm.kickable()) return best;
  const auto& sp = wm.server_param();
  const auto& t = wm.self_type();
  const Vector2D self = *wm.self().pos;
  const Vector2D ball = *wm.ball().pos;
  const Vector2D rel = ball - self;
  const Vector2D goal{52.5, 0.0};
  const double d = sp.ball_decay;
  const double offside = wm.offsideLineX();

  // Kicks needed before the ball leaves at `speed` toward `dir`: 0 extra when one kick is enough.
  auto kick_delay = [&](Vector2D dir_unit, double speed) {
    const double one = max_kick_speed(sp, t, rel, wm.ball().vel, wm.self().body, dir_unit.dir_deg());
    return one >= speed * 0.95 ? 0 : 1;
  };
  auto consider = [&](PlannedAction a) {
    if (a.value > best.value) best = a;
  };
  // The least risky forward-going candidate (largest opponent margin, then value), for when nothing is safe
  // and an opponent is on us: a pass or dribble he may still not reach beats holding the ball into a tackle.
  PlannedAction risky;
  risky.opp_margin = -1000;
  auto consider_risky = [&](const PlannedAction& a) {
    if (a.target.x < ball.x - 10.0) return;
    if (a.opp_margin > risky.opp_margin || (a.opp_margin == risky.opp_margin && a.value > risky.value)) risky = a;
  };

  // ---- shots ----
  PlannedAction close_shot;
  close_shot.opp_margin = -1000;
  if (ball.dist(goal) < options_.shoot_max_dist) {
    const double half = sp.goal_width / 2.0 - 0.7;
    for (int i = 0; i <= 8 && evaluated_ < options_.max_candidates; ++i, ++evaluated_) {
      const Vector2D target{52.5, -half + 2.0 * half * i / 8.0};
      const Vector2D to = target - ball;
      const int steps = ball_cycles_for(to.length(), sp.ball_speed_max, d);
      if (steps >= 1000) continue;
      const Vector2D u = to.with_length(1.0);
      const int delay = kick_delay(u, sp.ball_speed_max);
      const int m = opponent_margin(wm, ball, u, sp.ball_speed_max, steps, delay);
      PlannedAction a{ActionKind::Shoot, target, sp.ball_speed_max, sp.ball_speed_max * 0.9, 0, steps, m,
                      1000.0 + std::min(m, 5) - 0.1 * steps};
      if (m >= options_.safety_margin) consider(a);
      else if (m > close_shot.opp_margin) close_shot = a;
    }
    if (best.kind == ActionKind::Shoot) return best;
    // Close in, a shot the goalie only just reaches still beats most passes: his catch is not certain at
    // the edge of his reach, and a parried ball stays near his goal.
    if (ball.dist(goal) < options_.close_shot_dist && close_shot.opp_margin >= options_.close_shot_margin)
      return close_shot;
  }

  // ---- passes: direct, leading points, through balls ----
  InterceptOptionsV2 mate_opt;
  mate_opt.age_bonus_max = 0;
  const double mate_control = t.player_size + t.kickable_margin + sp.ball_size - 0.2;
  for (int n = 1; n <= 11; ++n) {
    if (n == wm.unum()) continue;
    const auto& m = wm.teammates()[static_cast<std::size_t>(n)];
    if (!m.known(options_.mate_max_age) || m.goalie) continue;
    if (m.pos->x > offside - 0.3 && m.pos->x > 0.0) continue;  // offside at the kick
    // 1 direct + 8 leading points (3 and 6 m, toward their goal and the sides) + 2 through balls.
    static constexpr int kPoints = 11;
    for (int k = 0; k < kPoints && evaluated_ < options_.max_candidates; ++k) {
      Vector2D target = *m.pos;
      if (k >= 1 && k <= 8) {
        static constexpr double kAngles[4] = {0.0, 45.0, -45.0, 90.0};
        const double ang = kAngles[(k - 1) % 4] * (m.pos->y > 0 ? -1.0 : 1.0);  // toward the centre first
        target += Vector2D::polar(k <= 4 ? 3.0 : 6.0, ang);
      } else if (k >= 9) {
        target += Vector2D{k == 9 ? 10.0 : 16.0, 0.0};
      }
      if (!in_pitch(target)) continue;
      // Inside our penalty area the ball only goes away from our goal (a lost back pass there is a chance).
      if (in_our_area(target) && target.x < ball.x + 2.0) continue;
      const Vector2D to = target - ball;
      const double dist = to.length();
      if (dist < options_.pass_min_dist || dist > options_.pass_max_dist) continue;
      ++evaluated_;
      const bool direct = k == 0;
      const double end_speed = direct ? (dist > 20.0 ? 1.6 : 1.2) : 0.8;
      const double speed = first_speed_for_dist(sp, dist, end_speed);
      const int steps = ball_cycles_for(dist, speed, d);
      if (steps >= 1000) continue;
      const Vector2D u = to / dist;
      const int delay = kick_delay(u, speed);
      // The receiver has to be there when the ball arrives.
      const int recv = InterceptTable::player_cycles_to(m, target, mate_control, dashes_, mate_opt);
      if (recv > steps + delay + (direct ? 2 : 0)) continue;
      const int margin = opponent_margin(wm, ball, u, speed, steps, delay);
      const double value = field_value(target) + std::min(margin, 4) * 1.0 - (direct ? 0.0 : 0.5);
      const PlannedAction a{ActionKind::Pass, target, speed, speed * 0.85, n, steps, margin, value};
      consider_risky(a);
      // A pass lost in our third is a chance for them: ask more of those.
      const int need = options_.safety_margin + (ball.x < options_.own_third_x ? options_.own_third_extra_margin : 0);
      if (margin < need) continue;
      consider(a);
    }
  }

  // ---- dribbles: kick ahead and run after it ----
  {
    InterceptOptionsV2 io;
    io.age_bonus_max = 0;
    DashDistanceTable mine;
    mine.build(t, wm.self().effort);
    const double base = (goal - ball).dir_deg();
    static constexpr double kDirs[7] = {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0};
    static constexpr double kDists[3] = {3.0, 5.0, 8.0};
    world::PlayerObject me;
    me.pos = self;
    me.vel = wm.self().vel;
    me.body = wm.self().body;
    me.pos_count = 0;
    for (double da : kDirs) {
      for (double dd : kDists) {
        if (evaluated_ >= options_.max_candidates) break;
        const Vector2D u = Vector2D::polar(1.0, base + da);
        const Vector2D target = ball + u * dd;
        if (!in_pitch(target) || in_our_area(target)) continue;
        ++evaluated_;
        const double speed = first_speed_for_dist(sp, dd, 0.35);
        const int steps = ball_cycles_for(dd, speed, d);
        const int self_cycles = 1 + InterceptTable::player_cycles_to(me, target, mate_control, mine, io);
        if (self_cycles > steps + 2) continue;
        const int delay = kick_delay(u, speed);
        const int margin = opponent_margin(wm, ball, u, speed, std::max(steps, self_cycles), delay);
        const double value = field_value(target) + std::min(margin, 4) * 0.8 - 1.0;
        const PlannedAction a{ActionKind::Dribble, target, speed, speed * 0.8, wm.unum(), steps, margin, value};
        // A dribble the opponent only just cannot reach counts as risky: we have to reach it too.
        consider_risky({a.kind, a.target, a.first_speed, a.min_speed, a.receiver, a.ball_steps, a.opp_margin - 1, a.value});
        if (margin < options_.safety_margin + 1) continue;
        consider(a);
      }
    }
  }

  // ---- hold or clear ----
  double opp_near = 1e9;
  for (int n = 1; n <= 11; ++n) {
    const auto& o = wm.opponents()[static_cast<std::size_t>(n)];
    if (o.known(5)) opp_near = std::min(opp_near, o.pos->dist(ball));
  }
  for (const auto& o : wm.unknown_players())
    if (o.teammate != std::optional<bool>(true) && o.pos) opp_near = std::min(opp_near, o.pos->dist(ball));
  if (opp_near > options_.hold_opp_dist)
    consider({ActionKind::Hold, ball, 0.0, 0.0, wm.unum(), 0, 1000, field_value(ball) - 2.0});
  if (best.kind != ActionKind::None) return best;

  if (opp_near < options_.clear_opp_dist || self.x < -30.0) {
    // Clear forward hard, the direction where the opponents are farthest from the ball's path.
    PlannedAction c;
    int best_m = -1000;
    for (int i = -4; i <= 4; ++i) {
      const Vector2D u = Vector2D::polar(1.0, i * 15.0 + (self.y > 0 ? 10.0 : -10.0));
      const Vector2D target = ball + u * 40.0;
      // Where the ball is after the 15 checked cycles (~30 m at full speed): a clearance out of the pitch
      // is a throw-in for them.
      if (!in_pitch(ball + u * (sp.ball_speed_max * (1.0 - std::pow(d, 15)) / (1.0 - d)))) continue;
      const int m = opponent_margin(wm, ball, u, sp.ball_speed_max, 15, kick_delay(u, sp.ball_speed_max));
      ++evaluated_;
      if (m > best_m) {
        best_m = m;
        c = {ActionKind::Clear, target, sp.ball_speed_max, 1.8, 0, 15, m, field_value(target)};
      }
    }
    // A risky pass or dribble with a better margin than the best clearance (and not hopeless) goes first.
    if (risky.kind != ActionKind::None && risky.opp_margin >= 0 && risky.opp_margin >= best_m) return risky;
    if (c.kind != ActionKind::None || risky.kind == ActionKind::None) return c;
    return risky;
  }
  // Nothing safe and nobody close: keep the ball.
  return {ActionKind::Hold, ball, 0.0, 0.0, wm.unum(), 0, 0, field_value(ball) - 2.0};
}

}  // namespace fs::agent
