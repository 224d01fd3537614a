#include "fs/agent/decision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fs/agent/ball_handler.h"
#include "fs/agent/body_skills.h"
#include "fs/agent/intercept.h"
#include "fs/agent/smart_kick.h"

namespace fs::agent {

using world::GameType;

const char* to_string(Intent i) {
  switch (i) {
    case Intent::None: return "none";
    case Intent::Move: return "move";
    case Intent::Position: return "position";
    case Intent::Intercept: return "intercept";
    case Intent::Kick: return "kick";
    case Intent::Catch: return "catch";
    case Intent::Wait: return "wait";
    case Intent::Search: return "search";
    case Intent::Tackle: return "tackle";
  }
  return "?";
}

std::string TraceRow::to_csv() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d,%c,%d,%s,%.3f,%.3f,", cycle, side, unum, context.c_str(), target.x, target.y);
  std::string s = buf;
  if (mark_side) s += *mark_side;
  s += ',';
  if (mark_unum) s += std::to_string(*mark_unum);
  s += ',';
  if (leader) s += std::to_string(*leader);
  s += ',';
  s += intent;
  return s;
}

Decision::Decision(std::unique_ptr<Formation> formation, DecisionOptions options, ContextSource contexts)
    : formation_(std::move(formation)), options_(options), contexts_(std::move(contexts)), team_(options.team),
      blend_(options.context_blend_cycles), planner_(options.planner), goalie_(options.goalie),
      stamina_(options.stamina) {}

Vector2D formation_focus(const world::WorldModel& wm, const InterceptTable& table, bool use_reach) {
  const Vector2D ball = Formation::ball_or_centre(wm);
  if (!use_reach || wm.gameMode().type != GameType::PlayOn || !wm.ball().pos) return ball;
  const int step = std::min({table.self_step(), table.mate_step(), table.opp_step()});
  const BallPath& path = table.ball_path();
  if (step >= 1000 || path.size == 0) return ball;
  return path.at(step);
}

bool Decision::our_kickoff_expected(const world::WorldModel& wm) const {
  const auto& gm = wm.gameMode();
  if (gm.type == GameType::AfterGoal) return gm.restart_side() == wm.side();
  // Before kick-off: the left team starts the first half, the right team the second (referee.cpp).
  const bool second_half = wm.time() > 0;
  return (wm.side() == world::SideId::Left) != second_half;
}

Vector2D Decision::kickoff_position(const world::WorldModel& wm, int unum, bool our_kickoff) const {
  if (our_kickoff && unum == 10) return {-0.6, 0.0};
  const Targets t = formation_->targets_for(Vector2D{}, "before_kick_off");
  Vector2D p = t[static_cast<std::size_t>(unum - 1)];
  p.x = std::min(p.x, -1.0);
  if (p.length() < 9.6) p = p.with_length(9.6);
  if (p.x > -1.0) p.x = -1.0;
  return p;
}

int Decision::ball_chaser(const world::WorldModel& wm, int* my_cycle) const {
  if (!wm.ball().pos || !wm.self().pos) return 0;
  const auto& sp = wm.server_param();
  const Vector2D bpos = *wm.ball().pos;
  const Vector2D bvel = wm.ball().vel;
  const int mine = intercept(self_runner(wm), bpos, bvel, sp, wm.self_type()).cycle;
  if (my_cycle) *my_cycle = mine;
  int best = wm.unum(), best_cycle = mine;
  for (int u = 1; u <= 11; ++u) {
    if (u == wm.unum()) continue;
    const auto& m = wm.teammates()[u];
    if (!m.known(8)) continue;
    if (m.goalie && !wm.is_goalie()) {
      // The goalie only leaves its area for balls inside it.
      if (bpos.x > -36.0 || std::abs(bpos.y) > 20.16) continue;
    }
    RunnerState r;
    r.pos = *m.pos;
    r.vel = m.vel;
    r.body = m.body;
    const int theirs = intercept(r, bpos, bvel, sp, wm.self_type()).cycle + (m.pos_count > 2 ? 1 : 0);
    if (theirs < best_cycle || (theirs == best_cycle && u < best)) {
      best = u;
      best_cycle = theirs;
    }
  }
  return best;
}

bool Decision::is_fastest_to_ball(const world::WorldModel& wm, int* my_cycle) const {
  return ball_chaser(wm, my_cycle) == wm.unum();
}

CycleCommands Decision::decide(const world::WorldModel& wm) {
  const auto& gm = wm.gameMode();
  // Stamina: recover-mode hysteresis and the recovery estimate (reset when a half starts).
  {
    const auto& sp = wm.server_param();
    const int match_cycles = 2 * sp.half_time * 1000 / std::max(1, sp.simulator_step);
    stamina_.update(wm.self().stamina, sp, gm.type == GameType::BeforeKickOff && last_mode_type_ != GameType::BeforeKickOff,
                    last_dash_cost_, std::max(1, match_cycles - wm.time()));
  }
  if (gm.play_mode != last_play_mode_) {
    last_play_mode_ = gm.play_mode;
    last_mode_type_ = gm.type;
    mode_start_cycle_ = wm.cycle();
  }
  const std::string context = contexts_.update(wm);
  // The interception table first: the chase below and the formation's focus point both read it.
  if (gm.type == GameType::PlayOn) table_.update(wm);
  const Vector2D focus = formation_focus(wm, table_, options_.focus_point);
  const Targets targets = blend_.apply(wm.cycle(), gm.type == GameType::PlayOn, context,
                                       formation_->targets_for(focus, context));

  // Dynamic position assignment: the same computation every teammate makes from its own view (no messages).
  const bool may_chase = gm.type == GameType::PlayOn || wm.our_set_play() || gm.type == GameType::DropBall;
  const int chaser = may_chase && !gm.allows_move() ? ball_chaser(wm) : 0;
  const bool marking = context == options_.mark_context && team_.has_mark_weights();
  if (const Status st = team_.update(wm, targets, chaser, marking); !st) assignment_error_ = st.error().message;
  else assignment_error_.clear();
  const int me = std::clamp(wm.unum(), 1, 11);
  const int role = wm.is_goalie() ? me : team_.self_role();
  const TeamPlan& plan = team_.plan();
  const int marked = plan.mark_of[static_cast<std::size_t>(me)];
  const bool attacking = options_.attack_line && context == "attack" && gm.type == GameType::PlayOn;
  const Vector2D role_target =
      attacking ? attack_line_target(targets, role, wm.offsideLineX(), focus, options_.attack)
                : targets[static_cast<std::size_t>(role - 1)];
  Vector2D target =
      constrain_target(marked > 0 ? plan.mark_point[static_cast<std::size_t>(me)] : role_target, wm.offsideLineX());
  if (wm.their_set_play() && wm.ball().pos && target.dist(*wm.ball().pos) < 9.5) {
    const Vector2D away = target - *wm.ball().pos;
    target = *wm.ball().pos + (away.length() > 1e-3 ? away : Vector2D{-1.0, 0.0}).with_length(9.5);
    target = constrain_target(target, 1e9);
  }
  if (gm.allows_move()) target = kickoff_position(wm, wm.unum(), our_kickoff_expected(wm));

  CycleCommands cmds;
  cmds.body = decide_body(wm, target);
  // v19 dash cost (rcssserver Player::dash, leg model): half the power per leg for a positive power whatever
  // the direction; for the capacity estimate.
  last_dash_cost_ = cmds.body.kind == BodyCommand::Kind::Dash ? std::clamp(cmds.body.a, 0.0, 100.0) : 0.0;
  // The goalie's back-pass bookkeeping: its own kicks and tackles touch the ball too.
  if (wm.is_goalie() && (cmds.body.kind == BodyCommand::Kind::Kick || cmds.body.kind == BodyCommand::Kind::Tackle))
    goalie_.note_own_touch();

  // Neck: keep the ball in view; the body turn of this cycle changes what "relative to the body" means.
  double body_after = wm.self().body;
  if (cmds.body.kind == BodyCommand::Kind::Turn)
    body_after += cmds.body.a / (1.0 + wm.self_type().inertia_moment * wm.self().vel.length());
  if (wm.ball().pos && wm.ball().pos_count < 30) {
    cmds.turn_neck = neck_to_point(wm, *wm.ball().pos, body_after);
  } else if (std::abs(wm.self().neck) > 1.0) {
    cmds.turn_neck = -wm.self().neck;
  }
  if (wm.is_goalie() && !options_.goalie.legacy) cmds.change_view = goalie_.view_change(wm);

  trace_.cycle = wm.time();
  trace_.side = world::side_char(wm.side());
  trace_.unum = wm.unum();
  trace_.context = context;
  trace_.target = wm.to_global(target);
  trace_.mark_side.reset();
  trace_.mark_unum.reset();
  if (marked > 0 && !gm.allows_move()) {
    trace_.mark_side = wm.side() == world::SideId::Left ? 'r' : 'l';
    trace_.mark_unum = marked;
  }
  trace_.leader.reset();
  // A play-on kick names the planned action (pass, dribble, shoot, hold, clear) for match analysis.
  trace_.intent = intent_ == Intent::Kick && gm.type == GameType::PlayOn && last_action_cycle_ == wm.cycle()
                      ? to_string(last_action_.kind)
                      : to_string(intent_);
  return cmds;
}

BodyCommand Decision::play_with_ball(const world::WorldModel& wm) {
  // A sequence whose previous touch only prepared the ball: finish it rather than re-plan from a spot that
  // was chosen for that kick.
  if (commit_.cycle == wm.cycle() - 1) {
    const KickSequence seq = smart_kick(wm, commit_.target, commit_.speed, commit_.min_speed);
    if (seq.found) {
      commit_.cycle = seq.kicks > 1 ? wm.cycle() : -1000;
      last_action_cycle_ = wm.cycle();
      return seq.first;
    }
  }
  commit_.cycle = -1000;
  last_action_ = planner_.plan(wm);
  last_action_cycle_ = wm.cycle();
  const Vector2D self = wm.self().pos.value_or(Vector2D{});
  switch (last_action_.kind) {
    case ActionKind::None:
      return hold_ball(wm);
    case ActionKind::Hold: {
      // Face their goal while keeping the ball (turn with it when the body points far away).
      const double to_goal = (Vector2D{52.5, 0.0} - self).dir_deg();
      if (std::abs(normalize_deg(to_goal - wm.self().body)) > 60.0) return turn_with_ball(wm, to_goal);
      return hold_ball(wm);
    }
    default: break;
  }
  SmartKickOptions ko;
  if (last_action_.kind == ActionKind::Dribble) ko.max_kicks = 2;
  // Pressed: every preparing touch gives the opponent a cycle; release now with what one kick gives.
  double opp_near = 1e9;
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[static_cast<std::size_t>(u)];
    if (o.known(3) && wm.ball().pos) opp_near = std::min(opp_near, o.pos->dist(*wm.ball().pos));
  }
  if (opp_near < options_.pressed_dist) ko.max_kicks = 1;
  const KickSequence seq = smart_kick(wm, last_action_.target, last_action_.first_speed, last_action_.min_speed, ko);
  if (!seq.found) return hold_ball(wm);
  if (seq.kicks > 1) commit_ = {wm.cycle(), last_action_.target, last_action_.first_speed, last_action_.min_speed};
  return seq.first;
}

BodyCommand Decision::decide_body(const world::WorldModel& wm, Vector2D target) {
  const auto& gm = wm.gameMode();
  const auto& self = wm.self();
  const auto& sp = wm.server_param();
  intent_ = Intent::None;
  if (gm.type == GameType::TimeOver) return BodyCommand::none();
  if (gm.allows_move() && !self.pos) {
    // (move) needs no localisation: go to the kick-off spot right away.
    intent_ = Intent::Move;
    return BodyCommand::move(target);
  }
  if (!self.pos) {
    intent_ = Intent::Search;
    return BodyCommand::turn(60.0);
  }

  if (gm.allows_move()) {
    if (self.pos->dist(target) > 1.0) {
      intent_ = Intent::Move;
      return BodyCommand::move(target);
    }
    intent_ = Intent::Wait;
    const double diff = normalize_deg((Vector2D{} - *self.pos).dir_deg() - self.body);
    return std::abs(diff) > 10.0 ? turn_to_point(wm, Vector2D{}) : BodyCommand::none();
  }

  const bool ball_known = wm.ball().pos && wm.ball().pos_count < 20;
  if (!ball_known) {
    intent_ = Intent::Search;
    return BodyCommand::turn(90.0);
  }
  const Vector2D ball = *wm.ball().pos;
  const bool play_on = gm.type == GameType::PlayOn;

  // Goalie (goalie.h): positioning, shots, catches without back passes, the restart after a catch; nullopt
  // leaves the cycle to the branches below (kickable ball -> ball handler).
  if (wm.is_goalie() && !options_.goalie.legacy) {
    if (auto c = goalie_.decide(wm, stamina_, target)) {
      switch (goalie_.action()) {
        case GoalieAction::Catch: intent_ = Intent::Catch; break;
        case GoalieAction::RestartKick: intent_ = Intent::Kick; break;
        case GoalieAction::Move: intent_ = Intent::Move; break;
        case GoalieAction::Intercept: intent_ = Intent::Intercept; break;
        case GoalieAction::Wait: intent_ = Intent::Wait; break;
        default: intent_ = Intent::Position; break;
      }
      return *c;
    }
  }
  // The previous goalie (options.goalie.legacy): catch balls coming into our penalty area.
  if (wm.is_goalie() && options_.goalie.legacy && play_on && wm.cycle() - last_catch_cycle_ > sp.catch_ban_cycle &&
      ball.x < -36.0 + 0.5 && std::abs(ball.y) < 20.16 - 0.5 && wm.ball_dist() < sp.catchable_area_l - 0.05 &&
      wm.ball().vel.x <= 0.05) {
    intent_ = Intent::Catch;
    last_catch_cycle_ = wm.cycle();
    return BodyCommand::catch_ball(normalize_deg((ball - *self.pos).dir_deg() - self.body));
  }

  // After our set-play kick the kicker must not touch the ball before somebody else did (free_kick_fault):
  // the cooldown ends when another player was seen at the ball, at the latest after kicker_cooldown cycles.
  if (wm.cycle() < cooldown_until_) {
    auto at_ball = [&](const world::PlayerObject& p) { return p.known(1) && p.pos->dist(ball) < 1.2; };
    for (int u = 1; u <= 11; ++u)
      if ((u != wm.unum() && at_ball(wm.teammates()[u])) || at_ball(wm.opponents()[u])) cooldown_until_ = -1;
  }
  const bool cooling = wm.cycle() < cooldown_until_;
  if (wm.kickable() && !cooling) {
    if (play_on) {
      intent_ = Intent::Kick;
      return play_with_ball(wm);
    }
    // Only the restart modes themselves accept a kick; offender modes (offside_X, foul_*, back_pass_X, ...)
    // are stoppages the referee turns into a free kick after a while.
    const bool restart_mode = gm.type == GameType::KickOff || gm.type == GameType::KickIn ||
                              gm.type == GameType::FreeKick || gm.type == GameType::CornerKick ||
                              gm.type == GameType::GoalKick || gm.type == GameType::IndirectFreeKick;
    if (wm.our_set_play() && restart_mode) {
      const int waited = wm.cycle() - mode_start_cycle_;
      const bool kick_off = gm.type == GameType::KickOff;
      if ((kick_off && waited >= 2) || waited >= options_.set_play_wait || waited >= options_.set_play_max_wait) {
        intent_ = Intent::Kick;
        cooldown_until_ = wm.cycle() + options_.kicker_cooldown;
        return handle_ball(wm, true);
      }
      intent_ = Intent::Wait;
      return BodyCommand::none();
    }
  }

  // Tackle (tackle.h) before the chase: only when likely, not a foul, and the ball is otherwise lost.
  if (options_.tackles && play_on && !cooling) {
    if (const auto t = choose_tackle(wm, options_.tackle)) {
      intent_ = Intent::Tackle;
      return BodyCommand::tackle(t->dir);
    }
  }

  // Play on: the interception table decides who chases (helios-base's rule: self <= 3 cycles, or no slower
  // than the fastest teammate and, unless chaser_presses, less than 3 cycles behind the fastest opponent) and how (the plan's first
  // command: turn, dash or omni dash toward the reach point, stamina-safe).
  if (play_on && !cooling && should_chase(table_, !options_.chaser_presses) &&
      (!wm.is_goalie() || (table_.self().point.x < -36.0 && std::abs(table_.self().point.y) < 20.16))) {
    intent_ = Intent::Intercept;
    const BodyCommand& c = table_.self().first;
    if (!c.is_none()) return c;
    return turn_to_point(wm, ball);
  }
  // Who goes for the ball in our set plays: the nearest teammate (same estimate for everybody).
  const bool may_chase = !cooling && (wm.our_set_play() || gm.type == GameType::DropBall);
  int my_cycle = 0;
  if (may_chase && is_fastest_to_ball(wm, &my_cycle)) {
    if (!wm.is_goalie() || (ball.x < -36.0 && std::abs(ball.y) < 20.16)) {
      intent_ = Intent::Intercept;
      const auto res = intercept(self_runner(wm), ball, wm.ball().vel, sp, wm.self_type());
      GoToOptions go;
      go.dist_thr = 0.3;
      go.max_power = options_.stamina_policy
                         ? stamina_.dash_power(ball.x < -36.0 && std::abs(ball.y) < 20.16 ? DashNeed::Decisive : DashNeed::Full,
                                               self.stamina, sp,
                                               wm.self_type())
                         : (self.stamina > 1000.0 ? sp.max_dash_power : 50.0);
      // Set-play balls do not move: stand next to it rather than on it.
      const Vector2D point = play_on ? res.point : ball + (*self.pos - ball).with_length(0.6);
      BodyCommand c = go_to_point(wm, point, go);
      if (!c.is_none()) return c;
      return turn_to_point(wm, ball);
    }
  }

  // Defence (defence.h): one field player besides the chaser blocks the dribbler's path toward our goal.
  if (play_on && !wm.is_goalie()) {
    if (const auto b = my_block_target(wm, ball_chaser(wm), options_.defence)) {
      intent_ = Intent::Position;
      GoToOptions go;
      go.dist_thr = 0.5;
      go.max_power = stamina_.dash_power(DashNeed::Full, self.stamina, sp, wm.self_type());
      BodyCommand c = go_to_point(wm, *b, go);
      if (!c.is_none()) return c;
      return turn_to_point(wm, ball);
    }
  }

  intent_ = Intent::Position;
  GoToOptions go;
  go.dist_thr = 1.0;
  go.max_power = options_.stamina_policy
                     ? stamina_.dash_power(positioning_need(wm, target, options_.defence), self.stamina, sp,
                                           wm.self_type())
                     : (self.stamina > options_.tired_stamina ? options_.positioning_power : options_.tired_power);
  BodyCommand c = go_to_point(wm, target, go);
  if (!c.is_none()) return c;
  intent_ = Intent::Wait;
  const double diff = normalize_deg((ball - *self.pos).dir_deg() - self.body);
  return std::abs(diff) > 30.0 ? turn_to_point(wm, ball) : BodyCommand::none();
}

}  // namespace fs::agent
