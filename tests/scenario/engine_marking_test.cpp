// Engine marking scenarios: fs_agent defenders (own see-based world models) against scripted attacks on fs_sim.
#include <gtest/gtest.h>

#include <cstdio>

#include "fs/scenario/engine_marking.h"

namespace fs::scenario {
namespace {

using assign::MarkingPolicy;

TEST(EngineMarking, ScenariosAreDrawnFromTheSeedWithinTheirRanges) {
  const auto a = make_engine_marking_scenarios(30, 5), b = make_engine_marking_scenarios(30, 5);
  ASSERT_EQ(a.size(), 30u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_TRUE(a[i].validate().ok());
    EXPECT_GE(a[i].defenders, 4);
    EXPECT_LE(a[i].defenders, 6);
    EXPECT_LE(std::abs(a[i].attackers - a[i].defenders), 1);
  }
  EXPECT_NE(make_engine_marking_scenarios(1, 6)[0].seed, a[0].seed);
}

TEST(EngineMarking, InvalidScenarioIsNamed) {
  EngineMarkingScenario s;
  s.defenders = 0;
  auto r = run_engine_marking_scenario(s, MarkingPolicy::Assignment, {}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "EngineMarkingScenario.defenders = 0: must be in 1..10");
  s = {};
  s.pass_probability = 1.5;
  r = run_engine_marking_scenario(s, MarkingPolicy::Assignment, {}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("pass_probability"), std::string::npos);
}

TEST(EngineMarking, OneAttackIsDeterministicAndTheDefendersMark) {
  EngineMarkingScenario s = make_engine_marking_scenarios(1, 11)[0];
  auto a = run_engine_marking_scenario(s, MarkingPolicy::Assignment, {}, {}, true);
  auto b = run_engine_marking_scenario(s, MarkingPolicy::Assignment, {}, {}, true);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a->frames.size(), b->frames.size());
  for (std::size_t t = 0; t < a->frames.size(); ++t) {
    ASSERT_EQ(a->frames[t].ours, b->frames[t].ours) << "cycle " << t;
    ASSERT_EQ(a->frames[t].opponents, b->frames[t].opponents) << "cycle " << t;
  }
  EXPECT_GT(a->frames.size(), 10u);
  EXPECT_EQ(a->frames.front().ours.size(), static_cast<std::size_t>(s.defenders));
  // The defenders move toward marking points: some opponent is marked in some cycle, and marking plans exist.
  assign::MarkingMetricOptions mo;
  int marked_cycles = 0;
  for (const auto& f : a->frames)
    for (int j = 0; j < static_cast<int>(f.opponents.size()); ++j)
      if (assign::marker_count(f, j, mo) > 0) {
        ++marked_cycles;
        break;
      }
  std::printf("attack of %zu cycles: %d cycles with a marked opponent, %d/%d cycles with identical marking plans\n",
              a->frames.size(), marked_cycles, a->plan_agreed, a->plan_cycles);
  EXPECT_GT(marked_cycles, 0);
  EXPECT_GT(a->plan_cycles, 0);
}

TEST(EngineMarking, EvaluationDoesNotDependOnTheThreadCount) {
  const auto sc = make_engine_marking_scenarios(6, 3);
  EngineObjectiveOptions one, three;
  three.base.threads = 3;
  int calls = 0;
  one.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 6);
    EXPECT_EQ(done, calls);
  };
  auto a = evaluate_engine({}, sc, one);
  auto b = evaluate_engine({}, sc, three);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(a->objective, b->objective);
  EXPECT_EQ(a->mean_time_to_mark, b->mean_time_to_mark);
  EXPECT_EQ(a->goals_per_attack, b->goals_per_attack);
  EXPECT_EQ(a->mark_agreement, b->mark_agreement);
  EXPECT_EQ(a->scenarios, 6);
}

TEST(EngineMarking, ObjectiveOptionsAreValidated) {
  EngineObjectiveOptions o;
  o.goal_weight = -1.0;
  auto r = evaluate_engine({}, make_engine_marking_scenarios(1, 1), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("goal_weight"), std::string::npos);
  EXPECT_FALSE(evaluate_engine({}, {}, EngineObjectiveOptions{}).ok());
}

}  // namespace
}  // namespace fs::scenario
