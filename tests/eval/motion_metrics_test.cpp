// The measures of the moving-ball experiments and the kinematics they run on.
#include <gtest/gtest.h>

#include <cmath>

#include "fs/eval/experiment_setup.h"
#include "fs/eval/motion_experiments.h"

namespace fs::eval {
namespace {

// Every agent's target is a fixed point, whatever the ball.
class FixedFormation final : public learn::FormationFunction {
 public:
  explicit FixedFormation(Positions p) : p_(p) {}
  learn::Targets targets(const learn::FormationFeatures&) const override { return p_; }
  const std::vector<std::string>& extra_features() const override { return none_; }
  std::string kind() const override { return "fixed"; }

 private:
  Positions p_;
  std::vector<std::string> none_;
};

// Agent u's target is the ball shifted by u metres, or (with teammates) agent 1's position + (u, 0).
class FollowFirst final : public learn::FormationFunction {
 public:
  learn::Targets targets(const learn::FormationFeatures& f) const override {
    learn::Targets t;
    for (int u = 1; u <= learn::kNumAgents; ++u) t[u - 1] = Vector2D{f.extra[0] + u, f.extra[1]};
    t[0] = f.ball;
    return t;
  }
  const std::vector<std::string>& extra_features() const override { return names_; }
  std::string kind() const override { return "follow"; }

 private:
  std::vector<std::string> names_{"p1_x", "p1_y"};
};

TEST(MotionMetrics, LargestEmptyCircleOfAnEmptyHalfIsHalfItsDepth) {
  // Our half is 52.5 x 68: the largest circle touching the boundary has radius 52.5 / 2.
  EXPECT_NEAR(largest_empty_circle({}, 0.25), 26.25, 0.3);
}

TEST(MotionMetrics, LargestEmptyCircleShrinksWithAPlayerInTheMiddle) {
  const double empty = largest_empty_circle({}, 0.5);
  const double one = largest_empty_circle({{-26.25, 0}}, 0.5);
  EXPECT_LT(one, empty - 5);
  EXPECT_GT(one, 10);
}

TEST(MotionMetrics, DistanceToSegmentClampsToTheEnds) {
  EXPECT_DOUBLE_EQ(distance_to_segment({0, 3}, {-5, 0}, {5, 0}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({8, 4}, {-5, 0}, {5, 0}), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({1, 1}, {0, 0}, {0, 0}), std::sqrt(2.0));
}

TEST(MotionMetrics, DirectionReversalsCountBackAndForthOnly) {
  EXPECT_EQ(direction_reversals({{0, 0}, {1, 0}, {2, 0}, {3, 0}}), 0);
  EXPECT_EQ(direction_reversals({{0, 0}, {1, 0}, {0, 0}, {1, 0}}), 2);
  // A right-angle turn is not a reversal; tiny moves are ignored.
  EXPECT_EQ(direction_reversals({{0, 0}, {1, 0}, {1, 1}, {1, 1.01}, {1, 0.5}}), 1);
}

TEST(MotionMetrics, MovementStatsAnglesAndDistances) {
  std::vector<double> a, d;
  movement_stats({{0, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}}, 0.01, a, d);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d[2], 0.0);
  ASSERT_EQ(a.size(), 2u);  // the standstill has no direction
  EXPECT_NEAR(a[0], 90.0, 1e-9);
  EXPECT_NEAR(a[1], 90.0, 1e-9);
}

TEST(Simulate, AgentsApproachTargetsAtMostHalfAMetrePerCycleAndTheBallDecays) {
  Positions targets{};
  for (int i = 0; i < learn::kNumAgents; ++i) targets[i] = {-30.0 + 3 * i, 10};
  FixedFormation f(targets);
  Positions start{};
  for (int i = 0; i < learn::kNumAgents; ++i) start[i] = {-30.0 + 3 * i, 0};
  MotionOptions o;
  o.cycles = 30;
  o.chaser = false;
  const auto tr = simulate(f, {20, 0}, {1, 0}, start, o);
  ASSERT_EQ(tr.ball.size(), 31u);
  for (size_t c = 1; c < tr.agents.size(); ++c)
    for (int i = 0; i < learn::kNumAgents; ++i) EXPECT_LE(tr.agents[c][i].dist(tr.agents[c - 1][i]), 0.5 + 1e-12);
  for (int i = 0; i < learn::kNumAgents; ++i) EXPECT_NEAR(tr.agents[20][i].y, 10.0, 1e-12);  // 10 m in 20 cycles
  EXPECT_NEAR(tr.agents[10][0].y, 5.0, 1e-12);
  EXPECT_NEAR(tr.ball[2].x, 20 + 1 + 0.94, 1e-12);
  EXPECT_NEAR(tr.ball[30].x, 20 + (1 - std::pow(0.94, 30)) / 0.06, 1e-9);
}

TEST(Simulate, TheClosestAgentChasesTheBall) {
  Positions targets{};
  for (int i = 0; i < learn::kNumAgents; ++i) targets[i] = {-40.0 + 2 * i, 20};
  FixedFormation f(targets);
  MotionOptions o;
  o.cycles = 40;
  const auto tr = simulate(f, {-20, 20}, {0, 0}, targets, o);
  // Agent 11 at (-20, 20) is on the ball: it stays the chaser and on the ball.
  EXPECT_EQ(tr.chaser[1], 11);
  EXPECT_LT(tr.agents.back()[10].dist(tr.ball.back()), 1e-9);
}

TEST(Simulate, TeammateFeaturesReadTheCurrentPositions) {
  FollowFirst f;
  Positions guess{};
  const auto rest = settle(f, {5, 7}, guess);
  EXPECT_NEAR(rest[0].x, 5, 1e-12);
  EXPECT_NEAR(rest[3].x, 9, 1e-12);  // agent 4: agent 1 + 4 m
  EXPECT_NEAR(rest[3].y, 7, 1e-12);
}

TEST(ExperimentSetup, NoiseAndSubsampleAreSeededAndLeaveTheOriginal) {
  auto t = sbsp_table(40, 3);
  ASSERT_TRUE(t.ok()) << t.error().message;
  const auto a = with_ball_noise(*t, 0.5, 9), b = with_ball_noise(*t, 0.5, 9);
  const int bx = t->column("ball_x");
  EXPECT_EQ(a.at(0, bx), b.at(0, bx));
  EXPECT_NE(a.at(0, bx), t->at(0, bx));
  const auto p = with_placement_noise(*t, 1.0, 4);
  const int g = t->column("p1_x"), q = t->column("p5_y");
  EXPECT_EQ(p.at(3, g), t->at(3, g));  // the goalie is left exact
  EXPECT_NE(p.at(3, q), t->at(3, q));
  EXPECT_EQ(subsample(*t, 10, 1).rows(), 10);
  const auto m = mean_std({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std, std::sqrt(5.0 / 3.0), 1e-12);
}

TEST(ExperimentSetup, OptionsAreValidated) {
  EvalOptions o;
  EXPECT_TRUE(o.validate().ok());
  o.seeds = 0;
  EXPECT_FALSE(o.validate().ok());
}

}  // namespace
}  // namespace fs::eval
