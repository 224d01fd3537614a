#include "fs/scenario/skill_scenarios.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "fs/agent/action_planner.h"
#include "fs/agent/intercept_table.h"
#include "fs/agent/smart_kick.h"
#include "fs/scenario/seeing_player.h"
#include "fs/sim/player_type.h"
#include "fs/world/rcss_adapter.h"

namespace fs::scenario {

void sync_world_from_engine(world::WorldModel& wm, const sim::Engine& eng, sim::Side side, int unum) {
  const sim::PlayerState* me = eng.find_player(side, unum);
  if (!me) return;
  world::BodyPercept b;
  b.time = eng.time();
  b.stamina = me->stamina;
  b.effort = me->effort;
  b.speed = me->vel.length();
  b.speed_dir = normalize_deg(me->vel.dir_deg() - me->body - me->neck);
  b.neck = me->neck;
  b.turn_count = me->count.turn;
  b.move_count = me->count.move;
  b.kick_count = me->count.kick;
  b.dash_count = me->count.dash;
  b.tackle_expires = me->tackle_cycles;
  wm.update_body(b);
  world::FullstatePercept f;
  f.time = eng.time();
  f.play_mode = eng.play_mode();
  f.ball_pos = eng.ball().pos;
  f.ball_vel = eng.ball().vel;
  for (const auto& p : eng.players())
    if (p.enabled)
      f.players.push_back({.side = world::to_side(p.side), .unum = p.unum, .goalie = p.goalie, .pos = p.pos,
                           .vel = p.vel, .body = p.body, .neck = p.neck, .stamina = p.stamina});
  wm.update_fullstate(f);
}

world::WorldModel make_engine_world(const sim::Engine& eng, sim::Side side, int unum, bool goalie) {
  world::WorldModel wm;
  wm.set_server_param(eng.server_param());
  wm.on_init(world::to_side(side), unum, rcss::PlayMode::PlayOn, eng.team_name(side), goalie);
  return wm;
}

namespace {

rcss::ServerParam scenario_params() {
  rcss::ServerParam sp;
  sp.half_time = 3000;  // no half time inside a scenario
  return sp;
}

double kickable_of(const sim::Engine& eng, const sim::PlayerState& p) {
  return sim::kickable_area(eng.player_types()[static_cast<std::size_t>(p.type)], eng.server_param());
}

bool ball_kickable(const sim::Engine& eng, sim::Side side, int unum) {
  const sim::PlayerState* p = eng.find_player(side, unum);
  return p && p->pos.dist(eng.ball().pos) <= kickable_of(eng, *p);
}

void apply_body(sim::Engine& eng, sim::Side side, int unum, const agent::BodyCommand& c) {
  agent::CycleCommands cmds;
  cmds.body = c;
  apply_commands(eng, side, unum, cmds);
}

// The opponent of the kick scenarios: runs at the ball (omni dash when close, else turn + dash).
agent::BodyCommand chase_ball(const sim::Engine& eng, const sim::PlayerState& p) {
  const Vector2D rel = eng.ball().pos + eng.ball().vel - (p.pos + p.vel);
  const double diff = normalize_deg(rel.dir_deg() - p.body);
  if (rel.length() < 3.0) return agent::BodyCommand::dash(100.0, std::round(diff));
  if (std::abs(diff) > 20.0) return agent::BodyCommand::turn(diff * (1.0 + 5.0 * p.vel.length()));
  return agent::BodyCommand::dash(100.0, 0.0);
}

}  // namespace

std::string InterceptFigures::summary() const {
  char buf[512];
  const double n = std::max(trials, 1);
  const double ns = std::max(short_trials, 1), nm = std::max(mid_trials, 1);
  std::snprintf(buf, sizeof buf,
                "intercept: %d trials (%d skipped): exact %.1f %%, within +-1 %.1f %%, later %.1f %%, earlier %.1f %%, "
                "mean |error| %.2f cycles; predicted <= 10: %d trials, exact %.1f %%, within +-1 %.1f %%; "
                "11..20: %d trials, exact %.1f %%, within +-1 %.1f %%",
                trials, skipped, 100.0 * exact / n, 100.0 * within_one / n, 100.0 * later / n, 100.0 * earlier / n,
                mean_abs_error, short_trials, 100.0 * short_exact / ns, 100.0 * short_within_one / ns, mid_trials,
                100.0 * mid_exact / nm, 100.0 * mid_within_one / nm);
  return buf;
}

InterceptFigures run_intercept_scenarios(int trials, std::uint64_t seed) {
  InterceptFigures fig;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const rcss::ServerParam sp = scenario_params();
  double abs_sum = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    sim::EngineOptions eo;
    eo.seed = seed * 1000003 + static_cast<std::uint64_t>(trial);
    sim::Engine eng(sp, eo);
    eng.set_team_name(sim::Side::Left, "A");
    (void)eng.add_player(sim::Side::Left, false, 5);
    const Vector2D self{-30.0 + 60.0 * uni(rng), -20.0 + 40.0 * uni(rng)};
    const double body = -180.0 + 360.0 * uni(rng);
    const Vector2D svel = Vector2D::polar(0.6 * uni(rng), -180.0 + 360.0 * uni(rng));
    const Vector2D ball = self + Vector2D::polar(2.0 + 23.0 * uni(rng), -180.0 + 360.0 * uni(rng));
    const Vector2D bvel = Vector2D::polar(2.7 * uni(rng), -180.0 + 360.0 * uni(rng));
    (void)eng.place_player(sim::Side::Left, 5, self, body, svel);
    eng.place_ball(ball, bvel);
    eng.change_play_mode(rcss::PlayMode::PlayOn);
    world::WorldModel wm = make_engine_world(eng, sim::Side::Left, 5);
    agent::InterceptTable table;
    sync_world_from_engine(wm, eng, sim::Side::Left, 5);
    table.update(wm);
    const int predicted = table.self_step();
    if (predicted == 0 || predicted >= 1000) {
      ++fig.skipped;
      continue;
    }
    int actual = -1;
    for (int k = 1; k <= 60; ++k) {
      apply_body(eng, sim::Side::Left, 5, table.self().first);
      eng.step();
      if (eng.play_mode() != rcss::PlayMode::PlayOn) break;
      if (ball_kickable(eng, sim::Side::Left, 5)) {
        actual = k;
        break;
      }
      sync_world_from_engine(wm, eng, sim::Side::Left, 5);
      table.update(wm);
    }
    if (actual < 0) {
      ++fig.skipped;
      continue;
    }
    ++fig.trials;
    const int err = actual - predicted;
    abs_sum += std::abs(err);
    if (err == 0) ++fig.exact;
    if (std::abs(err) <= 1) ++fig.within_one;
    if (err > 1) ++fig.later;
    if (err < -1) ++fig.earlier;
    if (predicted <= 10) {
      ++fig.short_trials;
      fig.short_exact += err == 0;
      fig.short_within_one += std::abs(err) <= 1;
    } else if (predicted <= 20) {
      ++fig.mid_trials;
      fig.mid_exact += err == 0;
      fig.mid_within_one += std::abs(err) <= 1;
    }
  }
  fig.mean_abs_error = fig.trials > 0 ? abs_sum / fig.trials : 0.0;
  return fig;
}

std::string KickFigures::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "kick: %d trials: release speed %.3f m/cycle (%.1f %% >= 2.9), direction error %.2f deg, %.2f kicks, "
                "lost %d (%.1f %%)",
                trials, mean_speed, 100.0 * share_speed_2_9, mean_dir_error, mean_kicks, lost,
                100.0 * lost / std::max(trials, 1));
  return buf;
}

KickFigures run_kick_scenarios(int trials, std::uint64_t seed, bool smart) {
  KickFigures fig;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const rcss::ServerParam sp = scenario_params();
  double speed_sum = 0.0, dir_sum = 0.0, kicks_sum = 0.0;
  int fast = 0;
  for (int trial = 0; trial < trials; ++trial) {
    sim::EngineOptions eo;
    eo.seed = seed * 1000003 + static_cast<std::uint64_t>(trial);
    sim::Engine eng(sp, eo);
    eng.set_team_name(sim::Side::Left, "A");
    eng.set_team_name(sim::Side::Right, "B");
    (void)eng.add_player(sim::Side::Left, false, 7);
    (void)eng.add_player(sim::Side::Right, false, 4);
    const Vector2D self{-20.0 + 40.0 * uni(rng), -15.0 + 30.0 * uni(rng)};
    const double body = -180.0 + 360.0 * uni(rng);
    const sim::PlayerState* me = eng.find_player(sim::Side::Left, 7);
    const double kickable = kickable_of(eng, *me);
    const double inner = 0.3 + sp.ball_size + 0.05;
    const Vector2D ball = self + Vector2D::polar(inner + (kickable - 0.05 - inner) * uni(rng), -180.0 + 360.0 * uni(rng));
    const Vector2D bvel = Vector2D::polar(1.0 * uni(rng), -180.0 + 360.0 * uni(rng));
    const double want_dir = -180.0 + 360.0 * uni(rng);
    const Vector2D opp = self + Vector2D::polar(2.0 + 3.0 * uni(rng), -180.0 + 360.0 * uni(rng));
    (void)eng.place_player(sim::Side::Left, 7, self, body);
    (void)eng.place_player(sim::Side::Right, 4, opp, (self - opp).dir_deg());
    // The ball is placed where it will be after this step's motion: kickable at the first decision.
    eng.place_ball(ball - bvel, bvel / sp.ball_decay);
    eng.change_play_mode(rcss::PlayMode::PlayOn);
    eng.step();
    if (!ball_kickable(eng, sim::Side::Left, 7)) {
      --trial;  // the ball's noise took it out already: draw again (the rng moved on)
      continue;
    }
    world::WorldModel wm = make_engine_world(eng, sim::Side::Left, 7);
    int kicks = 0;
    bool released = false, lost = false;
    Vector2D release_vel;
    while (kicks < 4) {
      sync_world_from_engine(wm, eng, sim::Side::Left, 7);
      if (ball_kickable(eng, sim::Side::Right, 4)) { lost = true; break; }
      if (!ball_kickable(eng, sim::Side::Left, 7)) { lost = true; break; }
      agent::BodyCommand cmd;
      bool last = false;
      if (smart) {
        const Vector2D target = *wm.ball().pos + Vector2D::polar(20.0, want_dir);
        const agent::KickSequence seq = agent::smart_kick(wm, target, 3.0, 2.9);
        cmd = seq.first;
        last = seq.kicks <= 1 || kicks == 2;
        if (kicks == 2 && seq.kicks > 1) {
          // Out of touches: the fastest one kick from here.
          cmd = agent::kick_for_velocity(sp, wm.self_type(), *wm.ball().pos - *wm.self().pos, wm.ball().vel,
                                         wm.self().body, Vector2D::polar(3.0, want_dir));
        }
      } else {
        cmd = agent::kick_for_velocity(sp, wm.self_type(), *wm.ball().pos - *wm.self().pos, wm.ball().vel,
                                       wm.self().body, Vector2D::polar(3.0, want_dir));
        last = true;
      }
      apply_body(eng, sim::Side::Left, 7, cmd);
      if (const sim::PlayerState* o = eng.find_player(sim::Side::Right, 4)) apply_body(eng, sim::Side::Right, 4, chase_ball(eng, *o));
      eng.step();
      ++kicks;
      if (last) {
        released = true;
        release_vel = eng.ball().vel / sp.ball_decay;
        break;
      }
    }
    if (released) {
      // The opponent must not get it in the next two cycles either.
      for (int k = 0; k < 2 && !lost; ++k) {
        if (ball_kickable(eng, sim::Side::Right, 4)) lost = true;
        if (const sim::PlayerState* o = eng.find_player(sim::Side::Right, 4)) apply_body(eng, sim::Side::Right, 4, chase_ball(eng, *o));
        eng.step();
      }
    }
    ++fig.trials;
    if (lost) ++fig.lost;
    kicks_sum += kicks;
    if (released && !lost) {
      speed_sum += release_vel.length();
      if (release_vel.length() >= 2.9) ++fast;
      dir_sum += std::abs(normalize_deg(release_vel.dir_deg() - want_dir));
    }
  }
  const int ok = std::max(fig.trials - fig.lost, 1);
  fig.mean_speed = speed_sum / ok;
  fig.share_speed_2_9 = static_cast<double>(fast) / ok;
  fig.mean_dir_error = dir_sum / ok;
  fig.mean_kicks = kicks_sum / std::max(fig.trials, 1);
  return fig;
}

std::string PlannerFigures::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "planner: %d states: %.0f us per plan (max %.0f), %.0f candidates; chose shoot %d, pass %d, dribble %d, "
                "hold %d, clear %d",
                trials, mean_us, max_us, mean_evaluated, shoot, pass, dribble, hold, clear);
  return buf;
}

PlannerFigures run_planner_scenarios(int trials, std::uint64_t seed) {
  PlannerFigures fig;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const rcss::ServerParam sp = scenario_params();
  agent::ActionPlanner planner;
  double sum_us = 0.0, sum_eval = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    sim::Engine eng(sp);
    eng.set_team_name(sim::Side::Left, "A");
    eng.set_team_name(sim::Side::Right, "B");
    for (auto side : {sim::Side::Left, sim::Side::Right})
      for (int u = 1; u <= 11; ++u) (void)eng.add_player(side, u == 1, u);
    const Vector2D self{-45.0 + 90.0 * uni(rng), -30.0 + 60.0 * uni(rng)};
    for (auto side : {sim::Side::Left, sim::Side::Right}) {
      for (int u = 1; u <= 11; ++u) {
        Vector2D p{-50.0 + 100.0 * uni(rng), -32.0 + 64.0 * uni(rng)};
        if (u == 1) p = {side == sim::Side::Left ? -50.0 : 50.0, -5.0 + 10.0 * uni(rng)};
        if (side == sim::Side::Left && u == 7) p = self;
        (void)eng.place_player(side, u, p, -180.0 + 360.0 * uni(rng));
      }
    }
    eng.place_ball(self + Vector2D::polar(0.6, -180.0 + 360.0 * uni(rng)), {});
    eng.change_play_mode(rcss::PlayMode::PlayOn);
    world::WorldModel wm = make_engine_world(eng, sim::Side::Left, 7);
    sync_world_from_engine(wm, eng, sim::Side::Left, 7);
    const auto t0 = std::chrono::steady_clock::now();
    const agent::PlannedAction a = planner.plan(wm);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    ++fig.trials;
    sum_us += us;
    fig.max_us = std::max(fig.max_us, us);
    sum_eval += planner.evaluated();
    switch (a.kind) {
      case agent::ActionKind::Shoot: ++fig.shoot; break;
      case agent::ActionKind::Pass: ++fig.pass; break;
      case agent::ActionKind::Dribble: ++fig.dribble; break;
      case agent::ActionKind::Hold: ++fig.hold; break;
      case agent::ActionKind::Clear: ++fig.clear; break;
      case agent::ActionKind::None: break;
    }
  }
  fig.mean_us = sum_us / std::max(fig.trials, 1);
  fig.mean_evaluated = sum_eval / std::max(fig.trials, 1);
  return fig;
}

}  // namespace fs::scenario
