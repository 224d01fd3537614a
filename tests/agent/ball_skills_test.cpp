// The ball skills: the world model's ball after our own kick, the interception table (against the engine),
// the smart kick (1-3 touches, opponents, our body), hold ball, and the pass / dribble / shoot planner.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <new>

#include "fs/agent/action_planner.h"
#include "fs/agent/decision.h"
#include "fs/agent/intercept_table.h"
#include "fs/agent/smart_kick.h"
#include "fs/scenario/seeing_player.h"
#include "fs/scenario/skill_scenarios.h"
#include "../support/engine_scene.h"

// Counts heap allocations while `g_counting` is set (the per-cycle skills must not allocate).
namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fs::agent {
namespace {

using scenario::sync_world_from_engine;
using sim::Side;
using testing::EngineScene;

// ---- interception ----

TEST(InterceptTable, BallRollingTowardUsIsReachedWhenTheEngineSaysSo) {
  EngineScene s;
  sim::Engine& eng = s.eng;
  s.put(Side::Left, 5, {0.0, 0.0}, 90.0);
  eng.place_ball({12.0, 3.0}, {-1.2, 0.0});
  auto wm = s.world_of(5);
  InterceptTable table;
  table.update(wm);
  const int predicted = table.self_step();
  ASSERT_GT(predicted, 0);
  ASSERT_LT(predicted, 30);
  int actual = -1;
  for (int k = 1; k <= 40 && actual < 0; ++k) {
    CycleCommands c;
    c.body = table.self().first;
    scenario::apply_commands(eng, Side::Left, 5, c);
    eng.step();
    const auto* p = eng.find_player(Side::Left, 5);
    if (p->pos.dist(eng.ball().pos) <= 1.085) actual = k;
    sync_world_from_engine(wm, eng, Side::Left, 5);
    table.update(wm);
  }
  EXPECT_NEAR(actual, predicted, 1);
}

TEST(InterceptTable, RandomEngineScenariosArePredictedMostlyExactly) {
  // fs_skills --intercept 1000 --seed 11: 75 % exact and 97 % within one cycle for chases of <= 10 cycles;
  // long chases (> 20 cycles) are dominated by the ball's noise.
  const auto f = scenario::run_intercept_scenarios(200, 11);
  ASSERT_GT(f.short_trials, 25) << f.summary();
  EXPECT_GT(f.short_within_one, 0.9 * f.short_trials) << f.summary();
  EXPECT_GT(f.short_exact, 0.6 * f.short_trials) << f.summary();
  EXPECT_GT(f.within_one, 0.65 * f.trials) << f.summary();
}

TEST(InterceptTable, OthersAreFasterWhenNearerAndTheChaseRuleFollows) {
  EngineScene s;
  s.put(Side::Left, 5, {-20.0, 0.0}, 0.0);
  s.put(Side::Left, 6, {-2.0, 1.0}, 0.0);
  s.put(Side::Right, 9, {10.0, -8.0}, 0.0);
  s.eng.place_ball({0.0, 0.0}, {});
  auto wm5 = s.world_of(5);
  auto wm6 = s.world_of(6);
  InterceptTable t5, t6;
  t5.update(wm5);
  t6.update(wm6);
  EXPECT_EQ(t5.mate().unum, 6);
  EXPECT_LT(t5.mate_step(), t5.self_step());
  EXPECT_GT(t5.opp_step(), t5.mate_step());
  EXPECT_FALSE(should_chase(t5));
  EXPECT_TRUE(should_chase(t6));
}

TEST(InterceptTable, TheOpponentClauseLeavesABallTheOpponentWinsEasily) {
  EngineScene s;
  s.put(Side::Left, 5, {-15.0, 0.0}, 0.0);
  s.put(Side::Right, 9, {1.0, 0.0}, 180.0);  // faces the ball, 1 m from it
  s.eng.place_ball({0.0, 0.0}, {});
  auto wm = s.world_of(5);
  InterceptTable t;
  t.update(wm);
  ASSERT_GT(t.self_step(), t.opp_step() + 3);
  EXPECT_FALSE(should_chase(t, true));   // helios-base: leave it
  EXPECT_TRUE(should_chase(t, false));   // the fastest teammate presses
}

// ---- smart kick ----

KickState state(Vector2D ball_rel, Vector2D ball_vel, double body) {
  KickState s;
  s.self_pos = {0.0, 0.0};
  s.body = body;
  s.ball_pos = ball_rel;
  s.ball_vel = ball_vel;
  return s;
}

TEST(SmartKick, OneKickWhenTheBallLiesWellAndAnotherTouchWhenItDoesNot) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  // Ball close in front, kicked forward: 2.7 in one kick, which is what is accepted.
  const auto good = plan_smart_kick(sp, t, state({0.45, 0.0}, {}, 0.0), 0.0, 2.6, 2.5, {});
  ASSERT_TRUE(good.found);
  EXPECT_EQ(good.kicks, 1);
  EXPECT_GE(good.speed, 2.5);
  // Ball at the edge behind us: one kick reaches much less than 3.0; the plan touches it first and releases
  // faster than the one-kick maximum.
  const double one = max_kick_speed(sp, t, {-0.95, 0.0}, {}, 0.0, 0.0);
  EXPECT_LT(one, 2.0);
  const auto bad = plan_smart_kick(sp, t, state({-0.95, 0.0}, {}, 0.0), 0.0, 3.0, 2.9, {});
  ASSERT_TRUE(bad.found);
  EXPECT_GE(bad.kicks, 2);
  EXPECT_GT(bad.speed, one + 0.5);
  EXPECT_EQ(bad.first.kind, BodyCommand::Kind::Kick);
}

TEST(SmartKick, AvoidsSpotsNextToAnOpponent) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  // Ball behind us, opponent on our left: the preparing touch must not put the ball on his side.
  const std::array<Vector2D, 1> opp{Vector2D{0.0, 1.9}};
  const auto seq = plan_smart_kick(sp, t, state({-0.9, 0.0}, {}, 0.0), 0.0, 3.0, 2.8, opp);
  ASSERT_TRUE(seq.found);
  ASSERT_GE(seq.kicks, 2);
  EXPECT_TRUE(seq.safe);
  const Vector2D next = state({-0.9, 0.0}, {}, 0.0).ball_pos + seq.next_ball_vel;
  EXPECT_GT(next.dist(opp[0]), SmartKickOptions{}.opp_reach);
}

TEST(SmartKick, NeverReleasesIntoOurOwnBody) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  // Ball in front, wanted backward slowly: the direct kick would land on us; whatever is chosen, the ball's
  // next position is clear of the body.
  const KickState s = state({0.6, 0.0}, {}, 0.0);
  const auto seq = plan_smart_kick(sp, t, s, 180.0, 0.5, 0.4, {});
  ASSERT_TRUE(seq.found);
  const Vector2D next = s.ball_pos + seq.next_ball_vel;
  EXPECT_GT(next.length(), t.player_size + sp.ball_size);
}

TEST(SmartKick, EngineScenariosBeatTheOneKickBaseline) {
  const auto smart = scenario::run_kick_scenarios(100, 3, true);
  const auto base = scenario::run_kick_scenarios(100, 3, false);
  EXPECT_GT(smart.mean_speed, base.mean_speed + 0.3) << smart.summary() << " / " << base.summary();
  EXPECT_GT(smart.share_speed_2_9, 0.6) << smart.summary();
  EXPECT_LT(smart.mean_dir_error, 5.0) << smart.summary();
  EXPECT_LE(smart.mean_kicks, 3.0);
}

TEST(HoldBall, KeepsTheBallOnTheSideAwayFromTheOpponent) {
  EngineScene s;
  sim::Engine& eng = s.eng;
  s.put(Side::Left, 7, {0.0, 0.0}, 0.0);
  s.put(Side::Right, 4, {0.0, 2.2}, -90.0);
  eng.place_ball({0.5, 0.3}, {});
  auto wm = s.world_of(7);
  const BodyCommand c = hold_ball(wm);
  ASSERT_EQ(c.kind, BodyCommand::Kind::Kick);
  CycleCommands cmds;
  cmds.body = c;
  scenario::apply_commands(eng, Side::Left, 7, cmds);
  eng.step();
  const Vector2D b = eng.ball().pos;
  EXPECT_LT(b.y, 0.0);                          // moved to the far side from the opponent at y = +2.2
  EXPECT_LE(b.length(), 1.085);                 // still kickable
}

// ---- planner ----

TEST(ActionPlanner, PassesToAnOpenTeammateAheadAndNotThroughAnOpponent) {
  EngineScene s;
  s.put(Side::Left, 7, {-10.0, 0.0}, 0.0);
  s.put(Side::Left, 9, {5.0, 12.0}, 0.0);    // open
  s.put(Side::Left, 10, {8.0, -10.0}, 0.0);  // behind an opponent in the lane
  // Their goalie and a defender at x = 20 put the offside line at 20: both receivers are onside.
  s.put(Side::Right, 1, {50.0, 0.0}, 180.0, true);
  s.put(Side::Right, 2, {-1.0, -5.0}, 180.0);
  s.put(Side::Right, 3, {-8.0, -3.5}, 180.0);  // near us: no holding
  s.put(Side::Right, 5, {20.0, 0.0}, 180.0);
  s.eng.place_ball({-9.4, 0.0}, {});
  auto wm = s.world_of(7);
  ActionPlanner planner;
  const PlannedAction a = planner.plan(wm);
  EXPECT_EQ(a.kind, ActionKind::Pass) << to_string(a.kind);
  EXPECT_EQ(a.receiver, 9);
  EXPECT_GE(a.opp_margin, 1);
  EXPECT_LE(planner.evaluated(), ActionPlannerOptions{}.max_candidates + 10);
}

TEST(ActionPlanner, ShootsAtTheSideAwayFromTheGoalie) {
  EngineScene s;
  s.put(Side::Left, 7, {38.0, -2.0}, 0.0);
  // Right-side players are placed in global coordinates: goalie at our (51, 4) = global (51, 4).
  s.put(Side::Right, 1, {51.0, 4.0}, 180.0, true);
  s.eng.place_ball({38.5, -2.0}, {});
  auto wm = s.world_of(7);
  ActionPlanner planner;
  const PlannedAction a = planner.plan(wm);
  ASSERT_EQ(a.kind, ActionKind::Shoot) << to_string(a.kind);
  EXPECT_LT(a.target.y, 0.0);
  EXPECT_NEAR(a.target.x, 52.5, 1e-9);
}

TEST(ActionPlanner, ClearsForwardWhenPressedAndNothingIsSafe) {
  EngineScene s;
  const rcss::ServerParam& sp = s.sp;
  s.put(Side::Left, 7, {-40.0, 10.0}, 0.0);
  int u = 2;
  for (Vector2D p : {Vector2D{-38.5, 10.5}, Vector2D{-39.0, 8.5}, Vector2D{-41.5, 11.0}, Vector2D{-38.0, 13.0},
                     Vector2D{-37.0, 7.0}})
    s.put(Side::Right, u++, p, 180.0);
  s.eng.place_ball({-39.5, 10.0}, {});
  auto wm = s.world_of(7);
  ActionPlanner planner;
  const PlannedAction a = planner.plan(wm);
  EXPECT_EQ(a.kind, ActionKind::Clear) << to_string(a.kind);
  EXPECT_GT(a.target.x, wm.ball().pos->x + 20.0);
  EXPECT_NEAR(a.first_speed, sp.ball_speed_max, 1e-9);
}

TEST(ActionPlanner, AClearanceNearTheTouchlineStaysOnThePitch) {
  EngineScene s;
  const rcss::ServerParam& sp = s.sp;
  s.put(Side::Left, 7, {-32.0, 29.0}, 0.0);
  // Opponents close on the side away from the touchline and ahead in the middle: the freest direction is the
  // touchline's, which would give them a throw-in.
  int u = 2;
  for (Vector2D p : {Vector2D{-30.5, 27.5}, Vector2D{-31.0, 26.5}, Vector2D{-33.5, 27.0}, Vector2D{-20.0, 20.0},
                     Vector2D{-15.0, 25.0}})
    s.put(Side::Right, u++, p, 180.0);
  s.eng.place_ball({-31.5, 29.0}, {});
  auto wm = s.world_of(7);
  ActionPlanner planner;
  const PlannedAction a = planner.plan(wm);
  ASSERT_EQ(a.kind, ActionKind::Clear) << to_string(a.kind);
  // Where a full-speed ball is after 15 cycles along the clearance: still inside the touchlines.
  const Vector2D dir = (a.target - *wm.ball().pos).with_length(1.0);
  const double run = sp.ball_speed_max * (1.0 - std::pow(sp.ball_decay, 15)) / (1.0 - sp.ball_decay);
  const Vector2D after = *wm.ball().pos + dir * run;
  EXPECT_LT(std::abs(after.y), 34.0) << after.x << "," << after.y;
}

TEST(ActionPlanner, BallCyclesFollowTheDecay) {
  // 3.0 m/cycle covers 3 + 2.82 + 2.6508 = 8.4708 m in three cycles.
  EXPECT_EQ(ball_cycles_for(8.47, 3.0, 0.94), 3);
  EXPECT_EQ(ball_cycles_for(8.48, 3.0, 0.94), 4);
  EXPECT_EQ(ball_cycles_for(60.0, 3.0, 0.94), 1000);  // a 3.0 ball rolls 50 m at most
}

// ---- decision wiring ----

TEST(DecisionWithBall, KickableBallInPlayOnIsKickedAndTheActionRecorded) {
  EngineScene s;
  s.put(Side::Left, 7, {20.0, 0.0}, 0.0);
  s.put(Side::Right, 4, {-30.0, 20.0}, 0.0);
  s.eng.place_ball({20.5, 0.0}, {});
  auto wm = s.world_of(7);
  Decision d(make_formation("static", "").value());
  const CycleCommands c = d.decide(wm);
  EXPECT_EQ(d.intent(), Intent::Kick);
  EXPECT_EQ(c.body.kind, BodyCommand::Kind::Kick);
  // 32.5 m from the goal, nobody near: a dribble toward the goal (no shot from there).
  EXPECT_EQ(d.last_action().kind, ActionKind::Dribble) << to_string(d.last_action().kind);
  EXPECT_GT(d.last_action().target.x, 20.5);
}

TEST(BallSkills, PerCycleWorkDoesNotAllocate) {
  EngineScene s;
  for (int u = 2; u <= 11; ++u) {
    const Vector2D ours = u == 7 ? Vector2D{7.0, 0.0} : Vector2D{-40.0 + 7.0 * u, (u % 3 - 1) * 12.0};
    s.put(Side::Left, u, ours, 0.0);
    s.put(Side::Right, u, {-35.0 + 7.0 * u, (u % 3 - 1) * 10.0 + 4.0}, 180.0);
  }
  s.eng.place_ball({7.5, 0.3}, {});  // kickable by our 7 at (7, 0)
  auto wm = s.world_of(7);
  ASSERT_TRUE(wm.kickable());
  InterceptTable table;
  ActionPlanner planner;
  table.update(wm);  // warm-up (nothing is built lazily on the second call)
  g_allocations = 0;
  g_counting = true;
  table.update(wm);
  const PlannedAction a = planner.plan(wm);
  const KickSequence k = smart_kick(wm, a.target, 3.0, 2.8);
  const BodyCommand h = hold_ball(wm);
  g_counting = false;
  EXPECT_EQ(g_allocations, 0);
  EXPECT_NE(a.kind, ActionKind::None);
  EXPECT_TRUE(k.found);
  EXPECT_EQ(h.kind, BodyCommand::Kind::Kick);
}

}  // namespace
}  // namespace fs::agent
