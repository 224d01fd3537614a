#include "fs/agent/goalie.h"

#include <algorithm>
#include <cmath>

#include "fs/agent/body_skills.h"
#include "fs/agent/intercept.h"
#include "fs/agent/keeper_reach.h"
#include "fs/agent/kick_planner.h"
#include "fs/agent/tackle.h"

namespace fs::agent {

using world::GameType;

const char* to_string(Toucher t) {
  switch (t) {
    case Toucher::Nobody: return "nobody";
    case Toucher::Self: return "self";
    case Toucher::Teammate: return "teammate";
    case Toucher::Opponent: return "opponent";
  }
  return "?";
}

// ---- BallTouchTracker --------------------------------------------------------------------------------------

void BallTouchTracker::set(Toucher t) {
  if (t == last_) return;
  before_last_ = last_;
  last_ = t;
}

void BallTouchTracker::note_own_touch() { set(Toucher::Self); }

void BallTouchTracker::update(const world::WorldModel& wm) {
  const rcss::PlayMode pm = wm.gameMode().play_mode;
  if (mode_ != pm) {
    // CatchRef::playModeChange clears the back passer on every mode except play_on, so a set-play kick
    // followed by play_on still counts.
    if (pm != rcss::PlayMode::PlayOn) last_ = before_last_ = Toucher::Nobody;
    mode_ = pm;
  }
  const auto& ball = wm.ball();
  if (!ball.pos || ball.pos_count != 0) return;
  double mate = 1e9, opp = 1e9;
  auto consider = [&](const world::PlayerObject& p, bool teammate) {
    if (!p.known(options_.max_player_age)) return;
    const double d = p.pos->dist(*ball.pos);
    (teammate ? mate : opp) = std::min(teammate ? mate : opp, d);
  };
  for (int u = 1; u <= 11; ++u) {
    if (u != wm.unum()) consider(wm.teammates()[u], true);
    consider(wm.opponents()[u], false);
  }
  for (const auto& p : wm.unknown_players())
    if (p.teammate) consider(p, *p.teammate);
  const double radius = options_.touch_radius +
                        options_.touch_radius_per_m * (wm.self().pos ? wm.self().pos->dist(*ball.pos) : 0.0);
  const bool mate_near = mate <= radius, opp_near = opp <= radius;
  if (mate_near && !opp_near) set(Toucher::Teammate);
  else if (opp_near && !mate_near) set(Toucher::Opponent);
  else if (mate_near && opp_near) set(ball.vel.x < -0.3 ? Toucher::Opponent : Toucher::Teammate);
}

// ---- geometry ------------------------------------------------------------------------------------------------

bool in_our_penalty_area(Vector2D p, double margin) {
  return p.x < -36.0 - margin && p.x > -52.5 + margin && std::abs(p.y) < 20.16 - margin;
}

Vector2D goalie_position(Vector2D ball, const GoaliePositionOptions& o) {
  const double post = 7.01 - o.post_margin;
  if (ball.x < o.line_x + 1.0) {
    // Ball about level with the goalie or nearer the goal line: guard the near post (or the centre).
    return {o.near_post_x, std::clamp(ball.y, -post, post)};
  }
  // The line from the ball to the aim point, cut at x = line_x.
  const Vector2D d = o.aim - ball;
  const double t = (o.line_x - ball.x) / d.x;
  return {o.line_x, std::clamp(ball.y + d.y * t, -post, post)};
}

std::optional<double> catch_direction(Vector2D ball_rel, double body, const rcss::ServerParam& sp,
                                      const world::PlayerTypeParams& type, double margin) {
  // Player::goalieCatch: rectangle from the goalie along body + dir, length l (reliable part without the
  // stretch), half width w / 2.
  const double l = sp.catchable_area_l - margin;
  const double hw = sp.catchable_area_w * 0.5 - margin;
  (void)type;  // the stretched part only catches with a probability falling to 0; aim at the reliable one
  const double d = ball_rel.length();
  if (d > std::hypot(l, hw)) return std::nullopt;
  // Angle between the ball and the rectangle's axis: 0 when the ball is within l, else the smallest angle
  // that brings it within l along the axis (then its side offset is checked).
  const double off = d <= l ? 0.0 : std::acos(l / d) * kRadToDeg + 0.5;
  const double ball_dir = normalize_deg(ball_rel.dir_deg() - body);
  for (double s : {0.0, 1.0, -1.0}) {
    const double dir = ball_dir + s * off;
    if (dir < -90.0 || dir > 90.0) continue;
    const Vector2D r = ball_rel.rotated(-(body + dir));
    if (r.x >= 0.0 && r.x <= l && std::abs(r.y) <= hw) return dir;
    if (off == 0.0) break;
  }
  // The ball is too far to the side or behind: clamp to the nearest allowed direction and check.
  const double dir = std::clamp(ball_dir, -90.0, 90.0);
  const Vector2D r = ball_rel.rotated(-(body + dir));
  if (r.x >= 0.0 && r.x <= l && std::abs(r.y) <= hw) return dir;
  return std::nullopt;
}

// ---- movement ------------------------------------------------------------------------------------------------

namespace {

KeeperBody keeper_body(const world::WorldModel& wm) {
  const auto& self = wm.self();
  return {*self.pos, self.vel, self.body, self.effort};
}

}  // namespace

BodyCommand Goalie::move_to(const world::WorldModel& wm, Vector2D target, double power, double tolerance,
                            bool allow_turn) {
  const auto& self = wm.self();
  const auto& sp = wm.server_param();
  const Vector2D to = target - (*self.pos + self.vel);
  const double dist = to.length();
  if ((target - *self.pos).length() < tolerance) return BodyCommand::none();
  // Omni-directional dash: the direction with the best progress toward the target per unit of power, so the
  // goalie slides along its line forward or backward without turning.
  const double rel = normalize_deg(to.dir_deg() - self.body);
  double best_dir = 0.0;
  const double best_eff = best_dash_efficiency(sp, rel, &best_dir);
  // Turn first when a turn and forward dashes get there sooner than dashing in the best direction now.
  {
    const auto& t = wm.self_type();
    const double a = sp.max_dash_power * t.dash_power_rate * std::max(self.effort, 0.1);
    int omni = 1000, turned = 1000;
    for (int n = 1; n <= 40 && (omni == 1000 || turned == 1000); ++n) {
      if (omni == 1000 && dash_cover(n, a * std::max(best_eff, 0.0), 0.0, t) >= dist) omni = n;
      if (turned == 1000 && n >= 2 && dash_cover(n - 1, a, 0.0, t) >= dist) turned = n;
    }
    // Never two turns in a row (a new estimate next cycle would turn again and the goalie never runs).
    if (allow_turn && turned < omni && std::abs(rel) > 20.0 && wm.cycle() - last_turn_cycle_ > 1) {
      last_turn_cycle_ = wm.cycle();
      return turn_to_point(wm, *self.pos + to);
    }
  }
  const double accel_per_power = wm.self_type().dash_power_rate * std::max(self.effort, 0.1) * best_eff;
  const double p = std::min(power, dist / std::max(accel_per_power, 1e-6));
  return BodyCommand::dash(std::max(p, 0.0), best_dir);
}

BodyCommand Goalie::face_for_lateral_moves(const world::WorldModel& wm, Vector2D ball) {
  // Body across the ball line (tilted 15 deg toward the ball so the ball stays inside the catch angle): the
  // goalie then covers its line with forward/back dashes at full dash rate.
  const auto& self = wm.self();
  const double to_ball = (ball - *self.pos).dir_deg();
  const double a = normalize_deg(to_ball + 75.0), b = normalize_deg(to_ball - 75.0);
  const double want = std::abs(normalize_deg(a - self.body)) < std::abs(normalize_deg(b - self.body)) ? a : b;
  const double diff = normalize_deg(want - self.body);
  if (std::abs(diff) < 20.0) return BodyCommand::none();
  return BodyCommand::turn(std::clamp(diff * (1.0 + wm.self_type().inertia_moment * self.vel.length()), -180.0, 180.0));
}

// ---- restart after a catch -----------------------------------------------------------------------------------

std::optional<BodyCommand> Goalie::restart(const world::WorldModel& wm) {
  const int since = wm.cycle() - caught_cycle_;
  const Vector2D ball = *wm.ball().pos;
  if (since < options_.restart_first_move) {
    action_ = GoalieAction::Wait;
    return BodyCommand::none();
  }
  if (restart_moves_ == 0) {
    // The (move) inside the area to the restart spot with the most room: ~(-39, +-12) or (-39, 0).
    const Vector2D spots[] = {{-39.0, 12.0}, {-39.0, -12.0}, {-39.0, 0.0}};
    double best = -1e9;
    Vector2D spot = spots[0];
    for (const Vector2D s : spots) {
      double danger = 0.0;
      for (int u = 1; u <= 11; ++u) {
        const auto& o = wm.opponents()[u];
        if (o.known(30)) danger += 1.0 / std::max(1.0, std::pow(o.pos->dist(s), 2));
      }
      const double score = -danger * 100.0 + (s.y * ball.y > 0.0 ? -0.01 : 0.0);
      if (score > best) {
        best = score;
        spot = s;
      }
    }
    ++restart_moves_;
    action_ = GoalieAction::Move;
    target_ = spot;
    return BodyCommand::move(spot);
  }
  // Pick the kick: a free teammate 12..45 m away, forward of us, whose lane no opponent cuts; else a long
  // kick to the wing with fewer opponents.
  std::optional<Vector2D> kick_target;
  double best = -1e9;
  for (int u = 2; u <= 11; ++u) {
    const auto& m = wm.teammates()[u];
    if (!m.known(10) || u == wm.unum()) continue;
    const double d = m.pos->dist(ball);
    if (d < 12.0 || d > 45.0 || m.pos->x < ball.x - 3.0) continue;
    double free = 1e9;
    bool cut = false;
    for (int o = 1; o <= 11; ++o) {
      const auto& op = wm.opponents()[o];
      if (!op.known(20)) continue;
      free = std::min(free, op.pos->dist(*m.pos));
      // Lane: the opponent's distance to the segment ball -> mate, against how far along it he is.
      const Vector2D seg = *m.pos - ball;
      const double t = std::clamp((*op.pos - ball).dot(seg) / seg.dot(seg), 0.0, 1.0);
      const double lane = op.pos->dist(ball + seg * t);
      if (lane < 2.0 + 0.12 * t * d) cut = true;
    }
    if (cut || free < 6.0) continue;
    const double score = m.pos->x + 0.5 * std::min(free, 15.0);
    if (score > best) {
      best = score;
      kick_target = *m.pos;
    }
  }
  const bool ready = since >= options_.restart_kick_after && wm.self().pos_count == 0;
  if (!ready && since < options_.restart_kick_latest) {
    action_ = GoalieAction::Wait;
    target_ = kick_target.value_or(Vector2D{-5.0, ball.y >= 0.0 ? 28.0 : -28.0});
    const double diff = normalize_deg((target_ - *wm.self().pos).dir_deg() - wm.self().body);
    return std::abs(diff) > 10.0 ? turn_to_point(wm, target_) : BodyCommand::none();
  }
  Vector2D aim;
  double end_speed = 1.2;
  if (kick_target) {
    aim = *kick_target;
  } else {
    int up = 0, down = 0;
    for (int o = 1; o <= 11; ++o) {
      const auto& op = wm.opponents()[o];
      if (op.known(30) && op.pos->x < 10.0) (op.pos->y > 0.0 ? down : up)++;
    }
    aim = {-2.0, down < up ? 27.0 : -27.0};
    end_speed = 1.6;
  }
  action_ = GoalieAction::RestartKick;
  target_ = aim;
  holding_ = false;
  restart_done_cycle_ = wm.cycle();
  return kick_to_point(wm, aim, end_speed, 0.0).command;
}

std::optional<std::string> Goalie::view_change(const world::WorldModel& wm) const {
  const auto& b = wm.ball();
  const bool near = wm.gameMode().type == GameType::PlayOn && b.pos && b.pos_count < 3 && b.pos->x < -17.5 &&
                    wm.ball_dist() < options_.narrow_view_dist;
  const world::ViewWidth want = near ? world::ViewWidth::Narrow : world::ViewWidth::Normal;
  if (wm.view_width() == want) return std::nullopt;
  return std::string(near ? "narrow" : "normal");
}

// ---- the decision --------------------------------------------------------------------------------------------

std::optional<BodyCommand> Goalie::decide(const world::WorldModel& wm, StaminaPolicy& stamina, Vector2D formation_target) {
  touches_.update(wm);
  action_ = GoalieAction::None;
  target_ = formation_target;
  const auto& self = wm.self();
  const auto& ballo = wm.ball();
  if (!self.pos || !ballo.pos || ballo.pos_count >= 20) return std::nullopt;
  const auto& gm = wm.gameMode();
  const auto& sp = wm.server_param();
  const auto& type = wm.self_type();

  // Our catch turned into our free kick: the goalie restarts (move, wait, kick).
  if (gm.type == GameType::FreeKick && wm.our_set_play()) {
    if (!holding_ && wm.cycle() - last_catch_try_ <= 3 && wm.ball_dist() < 2.0) {
      holding_ = true;
      caught_cycle_ = last_catch_try_ + 1;
      restart_moves_ = 0;
    }
    if (holding_) return restart(wm);
    return std::nullopt;
  }
  holding_ = false;
  if (gm.type != GameType::PlayOn) return std::nullopt;

  const Vector2D ball = *ballo.pos;
  const Vector2D bvel = ballo.vel;
  const Vector2D rel = ball - *self.pos;
  const bool just_restarted = wm.cycle() - restart_done_cycle_ < 20;

  // 1. Catch: inside our area, by the real catchable rectangle, never after our own team's kick (back pass).
  if (wm.cycle() - last_catch_try_ > sp.catch_ban_cycle && in_our_penalty_area(ball, options_.area_margin) &&
      touches_.catch_allowed() && !just_restarted) {
    // Where the ball is now (the catch acts at once, before the next step moves it).
    if (const auto dir = catch_direction(rel, self.body, sp, type, options_.catch_margin)) {
      last_catch_try_ = wm.cycle();
      action_ = GoalieAction::Catch;
      return BodyCommand::catch_ball(*dir);
    }
  }
  // 2. Kickable but not catchable (our own team's ball, or outside the area): the decision's ball handler
  // clears it.
  if (wm.kickable() && !just_restarted) {
    action_ = GoalieAction::Clear;
    return std::nullopt;
  }

  // Intercept estimates: the fastest opponent and teammate (the same model for everybody).
  const RunnerState me = self_runner(wm);
  const int my_cycle = intercept(me, ball, bvel, sp, type).cycle;
  int opp_cycle = 1000, mate_cycle = 1000;
  for (int u = 1; u <= 11; ++u) {
    auto est = [&](const world::PlayerObject& p) {
      RunnerState r;
      r.pos = *p.pos;
      r.vel = p.vel;
      r.body = p.body;
      return intercept(r, ball, bvel, sp, type).cycle;
    };
    if (wm.opponents()[u].known(10)) opp_cycle = std::min(opp_cycle, est(wm.opponents()[u]));
    if (u != wm.unum() && wm.teammates()[u].known(10)) mate_cycle = std::min(mate_cycle, est(wm.teammates()[u]));
  }

  // 3. A shot: the ball line crosses our goal mouth (+ margin). Go to the first point where the ball comes
  // within catch (or kick) reach before it crosses; otherwise to where it crosses.
  Vector2D cross;
  if (bvel.length() > options_.shot_min_speed &&
      ball_heading_into_our_goal(ball, bvel, sp, options_.shot_post_margin, &cross)) {
    const double reach = touches_.catch_allowed() ? sp.catchable_area_l - 0.1
                                                  : type.player_size + sp.ball_size + type.kickable_margin - 0.15;
    // The point of the ball's path the goalie is least late for (first one it is in time for, if any).
    Vector2D b = ball, v = bvel;
    std::optional<Vector2D> point;
    int best_late = 1000;
    for (int k = 1; k <= 40 && b.x > -52.5 - 0.5; ++k) {
      b += v;
      v *= sp.ball_decay;
      const int late = keeper_reach_cycles(keeper_body(wm), b, reach, sp, type) - k;
      if (late < best_late) {
        best_late = late;
        point = b;
      }
      if (late <= 0) break;
    }
    action_ = GoalieAction::Intercept;
    target_ = point.value_or(Vector2D{-51.5, std::clamp(cross.y, -7.0, 7.0)});
    if (target_.x < -52.0) target_.x = -52.0;
    const double power = stamina.dash_power(DashNeed::Decisive, self.stamina, sp, type);
    // No turn against a shot: the body already stands across the ball line (face_for_lateral_moves), and a
    // turn costs one of the few cycles there are.
    BodyCommand c = move_to(wm, target_, power, 0.2, false);
    if (!c.is_none()) return c;
    return face_for_lateral_moves(wm, ball);
  }

  // 4. Chase a loose ball we reach first inside our area (with a margin that grows with the distance).
  {
    const Vector2D point = predict_ball(ball, bvel, sp.ball_decay, my_cycle);
    const bool safe_inside = in_our_penalty_area(point, std::min(2.0, 0.5 + 0.1 * self.pos->dist(point)));
    // Near the goal mouth the catch reach (1.2 m against 1.085 m) lets the goalie contest even balls.
    const bool mouth = point.x < -52.5 + 8.0 && std::abs(point.y) < sp.goal_width * 0.5 + 3.0;
    const bool first = my_cycle < opp_cycle - 1 || (mouth && my_cycle <= opp_cycle + 1);
    if (safe_inside && first && my_cycle <= mate_cycle && !just_restarted) {
      action_ = GoalieAction::Intercept;
      target_ = point;
      const double power = stamina.dash_power(opp_cycle <= my_cycle + 4 ? DashNeed::Decisive : DashNeed::Full,
                                              self.stamina, sp, type);
      GoToOptions go;
      go.dist_thr = 0.3;
      go.max_power = power;
      BodyCommand c = go_to_point(wm, point, go);
      if (!c.is_none()) return c;
      return turn_to_point(wm, ball);
    }
  }

  // 5. Position on the ball-goal line, for the ball where the first player will reach it.
  const int ref_step = std::clamp(std::min(opp_cycle, mate_cycle), 0, 10);
  const Vector2D ref = predict_ball(ball, bvel, sp.ball_decay, ref_step);
  target_ = goalie_position(ref, options_.position);
  // An opponent on the ball close in front of goal: come out toward him (narrow the angle), helios-style.
  if (options_.rush_dist > 0.0 && opp_cycle <= 1 && in_our_penalty_area(ball) &&
      ball.dist(Vector2D{-52.5, 0.0}) < options_.rush_dist) {
    const Vector2D out = ball + (Vector2D{-52.5, 0.0} - ball).with_length(options_.rush_keep);
    if (out.x > target_.x) target_ = out;
  }
  action_ = GoalieAction::Position;
  DashNeed need = DashNeed::Cruise;
  if (std::abs(self.pos->x - target_.x) > 3.0 || ref.x < -25.0) need = DashNeed::Hurry;
  if (ref.x < -36.0 && opp_cycle <= 3) need = DashNeed::Full;
  const double tol = std::max(0.4, 0.04 * self.pos->dist(ref));
  BodyCommand c = move_to(wm, target_, stamina.dash_power(need, self.stamina, sp, type), tol);
  if (!c.is_none()) return c;
  action_ = GoalieAction::Wait;
  return face_for_lateral_moves(wm, ball);
}

}  // namespace fs::agent
