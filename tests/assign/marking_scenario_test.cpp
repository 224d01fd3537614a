#include "fs/assign/marking_scenario.h"

#include <gtest/gtest.h>

namespace fs::assign {
namespace {

TEST(MarkingScenario, RunIsDeterministicAndKinematicallyBounded) {
  MarkingScenario s;
  s.seed = 1234;
  auto a = run_marking_scenario(s, MarkingPolicy::Assignment, MarkWeights{}, {}, true);
  auto b = run_marking_scenario(s, MarkingPolicy::Assignment, MarkWeights{}, {}, true);
  ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
  ASSERT_EQ(a->frames.size(), 100u);
  for (std::size_t t = 0; t < a->frames.size(); ++t) {
    EXPECT_EQ(a->frames[t].ours, b->frames[t].ours);
    EXPECT_EQ(a->frames[t].opponents, b->frames[t].opponents);
  }
  for (std::size_t t = 1; t < a->frames.size(); ++t)
    for (int d = 0; d < s.defenders; ++d)
      EXPECT_LE(a->frames[t].ours[d].dist(a->frames[t - 1].ours[d]), s.defender_speed + 1e-12);
  // Equal numbers and 1 m/cycle margin over the attackers: everyone ends up marked.
  EXPECT_TRUE(a->metrics.all_marked_at_end);
  EXPECT_LT(a->metrics.time_to_mark_most_dangerous, 100);
}

TEST(MarkingScenario, AssignmentBeatsGreedyNearestOnDoubleMarking) {
  const auto scenarios = make_marking_scenarios(20, 5);
  MarkingObjectiveOptions o;
  auto matched = evaluate(MarkWeights{}, scenarios, o);
  auto greedy = evaluate(MarkWeights{}, scenarios, o, MarkingPolicy::GreedyNearest);
  ASSERT_TRUE(matched.ok() && greedy.ok());
  EXPECT_LT(matched->mean_double_marked, greedy->mean_double_marked);
  EXPECT_GT(matched->all_marked_fraction, greedy->all_marked_fraction);
  EXPECT_LT(matched->objective, greedy->objective);
}

TEST(MarkingScenario, EvaluationDoesNotDependOnThreads) {
  const auto scenarios = make_marking_scenarios(9, 77);
  MarkingObjectiveOptions o;
  auto one = evaluate(MarkWeights{}, scenarios, o);
  o.threads = 3;
  auto three = evaluate(MarkWeights{}, scenarios, o);
  ASSERT_TRUE(one.ok() && three.ok());
  EXPECT_EQ(one->objective, three->objective);
  EXPECT_EQ(one->mean_time_to_mark, three->mean_time_to_mark);
  EXPECT_EQ(one->scenarios, 9);
}

TEST(MarkingScenario, GeneratedScenariosFollowTheStatedRanges) {
  const auto scenarios = make_marking_scenarios(200, 3);
  ASSERT_EQ(scenarios.size(), 200u);
  for (const auto& s : scenarios) {
    EXPECT_TRUE(s.validate().ok());
    EXPECT_GE(s.defenders, 4);
    EXPECT_LE(s.defenders, 6);
    EXPECT_LE(std::abs(s.opponents - s.defenders), 1);
    EXPECT_GE(s.defender_speed, 0.5);
    EXPECT_LE(s.defender_speed, 1.0);
  }
  EXPECT_EQ(make_marking_scenarios(5, 3)[4].seed, scenarios[4].seed);
}

TEST(MarkingScenario, Errors) {
  MarkingScenario s;
  s.defender_speed = 0;
  auto r = run_marking_scenario(s, MarkingPolicy::Assignment, MarkWeights{}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MarkingScenario.defender_speed = 0.000000: must be finite and > 0");
  std::vector<MarkingScenario> bad = {MarkingScenario{}, s};
  auto e = evaluate(MarkWeights{}, bad, {});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message,
            "scenario 1: MarkingScenario.defender_speed = 0.000000: must be finite and > 0");
  e = evaluate(MarkWeights{}, std::span<const MarkingScenario>{}, {});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, "marking evaluation: no scenarios");
}

}  // namespace
}  // namespace fs::assign
