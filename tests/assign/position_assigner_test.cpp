#include "fs/assign/position_assigner.h"

#include <gtest/gtest.h>

#include <random>

namespace fs::assign {
namespace {

TEST(PositionAssigner, NearestConsistentAssignment) {
  std::vector<AgentInput> agents(3);
  agents[0].pos = Vector2D{10, 0};
  agents[1].pos = Vector2D{0, 10};
  agents[2].pos = Vector2D{-10, 0};
  const std::vector<Vector2D> targets = {{-9, 0}, {11, 0}, {0, 9}};
  auto r = assign_positions(agents, targets);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->agent_of_role, (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{1, 2, 0}));
  EXPECT_NEAR(r->total_weight, -3.0, 1e-9);
}

TEST(PositionAssigner, ExcludedAgentLeavesItsRoleToAnother) {
  std::vector<AgentInput> agents(3);
  agents[0].pos = Vector2D{0, 0};
  agents[1].pos = Vector2D{20, 0};
  agents[1].excluded = true;  // chasing the ball
  agents[2].pos = Vector2D{30, 0};
  const std::vector<Vector2D> targets = {{0, 0}, {20, 0}, {40, 0}};
  PositionAssignerOptions o;
  o.quantum = 0.0;
  auto r = assign_positions(agents, targets, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent[1], -1);
  EXPECT_EQ(r->role_of_agent[0], 0);
  // Agent 2 at x=30 is 10 m from both role 1 (x=20) and role 2 (x=40); role 1 is on the lower index.
  EXPECT_EQ(r->role_of_agent[2], 1);
  EXPECT_EQ(r->agent_of_role[2], -1);
}

TEST(PositionAssigner, UnknownPositionUsesPreviousRoleOrTakesTheLeftover) {
  std::vector<AgentInput> agents(3);
  agents[0].previous_role = 2;  // unknown, was going to role 2
  agents[1].pos = Vector2D{-20, 0};
  agents[2] = AgentInput{};  // unknown, no history
  const std::vector<Vector2D> targets = {{-20, 1}, {0, 0}, {20, 0}};
  auto r = assign_positions(agents, targets);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{2, 0, 1}));
}

TEST(PositionAssigner, Errors) {
  std::vector<AgentInput> agents(3);
  for (auto& a : agents) a.pos = Vector2D{};
  const std::vector<Vector2D> two = {{0, 0}, {1, 1}};
  auto r = assign_positions(agents, two);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "position assignment: 3 available agents but only 2 target positions");
  agents[2].excluded = true;
  EXPECT_TRUE(assign_positions(agents, two).ok());
  agents[0].previous_role = 5;
  r = assign_positions(agents, two);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "position assignment: agent 0 previous_role 5 is not a role in [0, 2)");
  agents[0].previous_role.reset();
  PositionAssignerOptions o;
  o.quantum = -1.0;
  r = assign_positions(agents, two, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PositionAssignerOptions.quantum = -1.000000: must be finite and >= 0");
  const std::vector<Vector2D> bad = {{0, 0}, {std::nan(""), 1}};
  r = assign_positions(agents, bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "position assignment: target 1 is not finite");
  r = assign_positions(agents, two, {}, [](int, const Vector2D&, int, const Vector2D&) { return INFINITY; });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "position assignment: weight of agent 0 for role 0 is not finite");
}

TEST(PositionAssigner, CustomWeightFunction) {
  std::vector<AgentInput> agents(2);
  agents[0].pos = Vector2D{0, 0};
  agents[1].pos = Vector2D{1, 0};
  const std::vector<Vector2D> targets = {{0, 0}, {1, 0}};
  // A weight that ignores geometry and wants agent i in role 1 - i.
  auto r = assign_positions(agents, targets, {}, [](int i, const Vector2D&, int j, const Vector2D&) {
    return i + j == 1 ? 5.0 : 0.0;
  });
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{1, 0}));
}

TEST(PositionAssigner, SquaredDistanceBalancesTravel) {
  // Agents at 0 and 10 on a line, targets at 10 and 20. Total distance ties (20 either way, and with the
  // tie order agent 0 takes target 0); squared distance prefers 10+10 (200) over 0+20 (400).
  std::vector<AgentInput> agents(2);
  agents[0].pos = Vector2D{0, 0};
  agents[1].pos = Vector2D{10, 0};
  const std::vector<Vector2D> targets = {{20, 0}, {10, 0}};
  PositionAssignerOptions o;
  o.weight = DistanceWeight::NegativeSquaredDistance;
  auto r = assign_positions(agents, targets, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{1, 0}));
  EXPECT_NEAR(r->total_weight, -200.0, 1e-9);
}

TEST(PositionAssigner, QuantisationMakesNoisyNearTiesAgree) {
  // A symmetric scene: both assignments have the same total. Two players see agent 0 1 mm off the axis, in
  // opposite directions. Unquantised, each picks a different answer; quantised, both break the exact tie
  // the same way.
  const std::vector<Vector2D> targets = {{5, 5}, {5, -5}};
  auto view = [](double dy) {
    std::vector<AgentInput> a(2);
    a[0].pos = Vector2D{0, dy};
    a[1].pos = Vector2D{10, 0};
    return a;
  };
  PositionAssignerOptions raw;
  raw.quantum = 0.0;
  auto p1 = assign_positions(view(0.001), targets, raw), p2 = assign_positions(view(-0.001), targets, raw);
  ASSERT_TRUE(p1.ok() && p2.ok());
  EXPECT_NE(p1->role_of_agent, p2->role_of_agent);
  auto q1 = assign_positions(view(0.001), targets), q2 = assign_positions(view(-0.001), targets);
  ASSERT_TRUE(q1.ok() && q2.ok());
  EXPECT_EQ(q1->role_of_agent, q2->role_of_agent);
}

TEST(PositionAssigner, KeepBonusHoldsThePreviousRoleOnNearTies) {
  std::vector<AgentInput> agents(2);
  agents[0].pos = Vector2D{0, 0.3};
  agents[0].previous_role = 1;
  agents[1].pos = Vector2D{10, 0};
  agents[1].previous_role = 0;
  const std::vector<Vector2D> targets = {{5, 5}, {5, -5}};
  auto r = assign_positions(agents, targets);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{1, 0}));  // kept although role 0 is 0.3 m "better"
  PositionAssignerOptions o;
  o.keep_bonus = 0.0;
  r = assign_positions(agents, targets, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->role_of_agent, (std::vector<int>{0, 1}));
}

bool segments_cross(Vector2D a, Vector2D b, Vector2D c, Vector2D d) {
  auto orient = [](Vector2D p, Vector2D q, Vector2D r) { return (q - p).cross(r - p); };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  return ((d1 > 1e-9 && d2 < -1e-9) || (d1 < -1e-9 && d2 > 1e-9)) &&
         ((d3 > 1e-9 && d4 < -1e-9) || (d3 < -1e-9 && d4 > 1e-9));
}

TEST(PositionAssigner, MinimumTotalDistanceNeverCrossesPaths) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  PositionAssignerOptions o;
  o.quantum = 0.0;
  o.keep_bonus = 0.0;
  PositionAssigner assigner(o);
  RoleAssignment r;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<AgentInput> agents(10);
    std::vector<Vector2D> targets(10 + trial % 5);
    for (auto& a : agents) a.pos = Vector2D{x(rng), y(rng)};
    for (auto& t : targets) t = {x(rng), y(rng)};
    ASSERT_TRUE(assigner.assign(agents, targets, r).ok());
    for (int i = 0; i < 10; ++i)
      for (int k = i + 1; k < 10; ++k)
        ASSERT_FALSE(segments_cross(*agents[i].pos, targets[r.role_of_agent[i]], *agents[k].pos,
                                    targets[r.role_of_agent[k]]))
            << "trial " << trial;
  }
}

}  // namespace
}  // namespace fs::assign
