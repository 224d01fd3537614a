#include "fs/assign/marking_assigner.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fs::assign {
namespace {

TEST(Marking, MarkingPointLiesBetweenOpponentAndGoal) {
  MarkingGeometry g;  // our goal (-52.5, 0), 1.5 m
  const Vector2D p = marking_point({-32.5, 0}, g);
  EXPECT_NEAR(p.x, -34.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  const Vector2D q = marking_point({-40.5, 16}, g);  // 20 m from the goal, 3-4-5 triangle
  EXPECT_NEAR(q.x, -40.5 - 1.5 * 0.6, 1e-12);
  EXPECT_NEAR(q.y, 16 - 1.5 * 0.8, 1e-12);
  EXPECT_EQ(marking_point({-52.0, 0.5}, g), g.our_goal);  // closer than mark_distance
}

TEST(Marking, DangerIsHigherNearAndInFrontOfOurGoal) {
  MarkingGeometry g;
  EXPECT_DOUBLE_EQ(danger_priority({-52.5, 0}, g), 1.0);
  EXPECT_DOUBLE_EQ(danger_priority({52.5, 0}, g), 0.0);
  EXPECT_GT(danger_priority({-35, 0}, g), danger_priority({-35, 25}, g));
  EXPECT_GT(danger_priority({-35, 0}, g), danger_priority({-10, 0}, g));
  g.our_goal = {52.5, 0};  // defending the right goal
  EXPECT_GT(danger_priority({40, 0}, g), danger_priority({-40, 0}, g));
}

TEST(Marking, EachOpponentGetsTheNearbyMarker) {
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{-30, 10}, Vector2D{-30, -10}};
  const std::vector<Vector2D> opps = {{-25, -10}, {-25, 10}};
  auto r = assign_marking(ours, opps, {0, 0}, MarkWeights{});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->opponent_of_player, (std::vector<int>{1, 0}));
  EXPECT_EQ(r->player_of_opponent, (std::vector<int>{1, 0}));
  EXPECT_TRUE(r->free_players.empty());
}

TEST(Marking, MoreOfOursThanOpponentsLeavesTheFarthestFree) {
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{-30, 0}, Vector2D{10, 30}, Vector2D{-30, 20},
                                                     std::nullopt};
  const std::vector<Vector2D> opps = {{-28, 1}, {-28, 19}};
  auto r = assign_marking(ours, opps, {0, 0}, MarkWeights{});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->opponent_of_player, (std::vector<int>{0, -1, 1, -1}));
  EXPECT_EQ(r->free_players, (std::vector<int>{1, 3}));
}

TEST(Marking, DangerWeightChoosesTheDangerousOpponentWhenShortOfMarkers) {
  // One marker, two opponents: a harmless one next to it on the wing, a dangerous one 10 m away in front
  // of our goal.
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{-20, 30}};
  const std::vector<Vector2D> opps = {{-18, 32}, {-40, 0}};
  MarkWeights distance_only{-1.0, 0.0, 0.0, 0.0};
  auto r = assign_marking(ours, opps, {0, 0}, distance_only);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->opponent_of_player[0], 0);
  MarkWeights with_danger{-1.0, 0.0, 0.0, 100.0};
  r = assign_marking(ours, opps, {0, 0}, with_danger);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->opponent_of_player[0], 1);
  EXPECT_EQ(r->player_of_opponent, (std::vector<int>{-1, 0}));
}

TEST(Marking, FeaturesAndWeightAreTheLinearFunction) {
  MarkingGeometry g;
  const MarkFeatures f = mark_features({-30, 0}, {-32.5, 0}, {-22.5, 0}, g);
  EXPECT_NEAR(f.agent_to_opponent, 4.0, 1e-12);
  EXPECT_NEAR(f.opponent_to_goal, 20.0, 1e-12);
  EXPECT_NEAR(f.opponent_to_ball, 10.0, 1e-12);
  EXPECT_NEAR(f.danger, (1.0 - 20.0 / 105.0), 1e-12);
  EXPECT_EQ(f.kept, 0.0);
  EXPECT_NEAR(mark_weight(f, {-1, -0.5, -0.25, 2, 3}), -4 - 10 - 2.5 + 2 * f.danger, 1e-12);
  const MarkFeatures k = mark_features({-30, 0}, {-32.5, 0}, {-22.5, 0}, g, true);
  EXPECT_NEAR(mark_weight(k, {-1, -0.5, -0.25, 2, 3}), mark_weight(f, {-1, -0.5, -0.25, 2, 3}) + 3, 1e-12);
}

TEST(Marking, KeepBonusHoldsLastCyclesOpponent) {
  // Player 0 is 0.5 m nearer opponent 1's marking point than opponent 0's; player 1 mirrors it.
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{-30, 0.25}, Vector2D{-30, -0.25}};
  const std::vector<Vector2D> opps = {{-28, -5}, {-28, 5}};
  MarkWeights w;
  w.keep = 0.0;
  auto fresh = assign_marking(ours, opps, {0, 0}, w);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(fresh->opponent_of_player, (std::vector<int>{1, 0}));
  const std::vector<int> previous = {0, 1};
  w.keep = 2.0;
  auto kept = assign_marking(ours, opps, {0, 0}, w, {}, previous);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept->opponent_of_player, (std::vector<int>{0, 1}));
  const std::vector<int> wrong_size = {0};
  auto bad = assign_marking(ours, opps, {0, 0}, w, {}, wrong_size);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "marking: previous has 1 entries for 2 players");
}

TEST(Marking, GreedyNearestDoubleMarks) {
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{-30, 1}, Vector2D{-30, -1}};
  const std::vector<Vector2D> opps = {{-28, 0}, {-28, 20}};
  auto greedy = greedy_nearest_marking(ours, opps);
  ASSERT_TRUE(greedy.ok());
  EXPECT_EQ(greedy->opponent_of_player, (std::vector<int>{0, 0}));
  EXPECT_EQ(greedy->player_of_opponent, (std::vector<int>{0, -1}));
  auto matched = assign_marking(ours, opps, {0, 0}, MarkWeights{});
  ASSERT_TRUE(matched.ok());
  EXPECT_NE(matched->opponent_of_player[0], matched->opponent_of_player[1]);
}

TEST(Marking, Errors) {
  const std::vector<std::optional<Vector2D>> ours = {Vector2D{std::nan(""), 0}};
  const std::vector<Vector2D> opps = {{0, 0}};
  auto r = assign_marking(ours, opps, {0, 0}, MarkWeights{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "marking: position of our player 0 is not finite");
  MarkWeights w;
  w.opponent_to_ball = INFINITY;
  r = assign_marking({}, opps, {0, 0}, w);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MarkWeights.opponent_to_ball = inf: must be finite");
  MarkingGeometry g;
  g.mark_distance = -1;
  r = assign_marking({}, opps, {0, 0}, MarkWeights{}, g);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "MarkingGeometry.mark_distance = -1.000000: must be finite and >= 0");
  EXPECT_TRUE(assign_marking({}, {}, {0, 0}, MarkWeights{}).ok());
}

}  // namespace
}  // namespace fs::assign
