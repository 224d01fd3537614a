#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <set>

#include "fs/agent/decision.h"
#include "fs/agent/team_assignment.h"
#include "../support/fullstate_world.h"

namespace fs::agent {
namespace {

world::FullstatePlayer lineup_player(world::SideId side, int unum, Vector2D pos) {
  return testing::fullstate_player(side, unum, pos, 0.0, unum == 1);
}

world::WorldModel world_of(int unum, rcss::PlayMode mode, Vector2D ball, std::vector<world::FullstatePlayer> ps) {
  return testing::fullstate_world(world::SideId::Left, unum, mode, ball, std::move(ps));
}

// Our 11 standing on the static formation's targets, with optional per-player offsets.
std::vector<world::FullstatePlayer> team_on_targets(const Targets& t) {
  std::vector<world::FullstatePlayer> ps;
  for (int u = 1; u <= 11; ++u) ps.push_back(lineup_player(world::SideId::Left, u, t[static_cast<std::size_t>(u - 1)]));
  return ps;
}

TEST(TeamAssignment, EveryoneOnItsTargetKeepsItsRole) {
  StaticFormation f;
  const Targets t = f.targets_for({}, "play_on");
  auto wm = world_of(5, rcss::PlayMode::PlayOn, {}, team_on_targets(t));
  TeamAssignment ta;
  ASSERT_TRUE(ta.update(wm, t, 0, false));
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(ta.role_of(u), u);
}

TEST(TeamAssignment, ChaserLeavingItsRoleIsReplacedByTheNearestOther) {
  StaticFormation f;
  const Vector2D ball{-30.0, 25.0};
  const Targets t = f.targets_for(ball, "play_on");
  auto ps = team_on_targets(t);
  // Player 7 ran to the ball (the chaser); player 3 stands halfway between its own target and 7's.
  ps[6].pos = ball;
  ps[2].pos = (t[2] + t[6]) * 0.5;
  auto wm = world_of(5, rcss::PlayMode::PlayOn, ball, ps);
  TeamAssignmentOptions o;
  o.exclude_chaser = true;
  o.role_cover = 2.0;  // the role nearest the ball is the one left empty
  TeamAssignment ta(o);
  ASSERT_TRUE(ta.update(wm, t, 7, false));
  const TeamPlan& p = ta.plan();
  EXPECT_EQ(p.role_of[7], 0);  // the chaser has no role
  // Role 7 is filled, and by the nearest other player to its target.
  const int taker = p.unum_of_role[7];
  ASSERT_GT(taker, 0);
  int nearest = 0;
  double best = 1e9;
  for (int u = 2; u <= 11; ++u) {
    if (u == 7) continue;
    const double d = ps[static_cast<std::size_t>(u - 1)].pos.dist(t[6]);
    if (d < best) best = d, nearest = u;
  }
  EXPECT_EQ(taker, nearest);
  // Exactly one field role is empty: the one nearest the ball (the chaser covers it).
  int empty = 0, empty_role = 0;
  for (int r = 2; r <= 11; ++r)
    if (p.unum_of_role[static_cast<std::size_t>(r)] == 0) ++empty, empty_role = r;
  EXPECT_EQ(empty, 1);
  int nearest_role = 2;
  for (int r = 2; r <= 11; ++r)
    if (t[static_cast<std::size_t>(r - 1)].dist(ball) < t[static_cast<std::size_t>(nearest_role - 1)].dist(ball))
      nearest_role = r;
  EXPECT_EQ(empty_role, nearest_role);
  EXPECT_EQ(ta.role_of(1), 1);  // the goalie keeps role 1
}

TEST(TeamAssignment, OffKeepsUnumRoles) {
  StaticFormation f;
  const Targets t = f.targets_for({}, "play_on");
  auto ps = team_on_targets(t);
  std::swap(ps[3].pos, ps[4].pos);
  auto wm = world_of(4, rcss::PlayMode::PlayOn, {}, ps);
  TeamAssignmentOptions o;
  o.assignment = false;
  TeamAssignment off(o), on;
  ASSERT_TRUE(off.update(wm, t, 0, false));
  ASSERT_TRUE(on.update(wm, t, 0, false));
  EXPECT_EQ(off.role_of(4), 4);
  EXPECT_EQ(on.role_of(4), 5);  // standing on 5's target: swaps
  EXPECT_EQ(on.role_of(5), 4);
}

TEST(TeamAssignment, HomeMemoryMakesThePlanIndependentOfWhatWasSolvedBefore) {
  StaticFormation f;
  const Targets t = f.targets_for({}, "play_on");
  auto swapped = team_on_targets(t);
  std::swap(swapped[3].pos, swapped[4].pos);
  // Now 4 and 5 stand halfway: a swap gains nothing, so only the memory decides.
  auto halfway = team_on_targets(t);
  halfway[3].pos = halfway[4].pos = (t[3] + t[4]) * 0.5;
  const auto wm_swapped = world_of(8, rcss::PlayMode::PlayOn, {}, swapped);
  const auto wm_halfway = world_of(8, rcss::PlayMode::PlayOn, {}, halfway);
  for (RoleMemory memory : {RoleMemory::Home, RoleMemory::Previous}) {
    SCOPED_TRACE(to_string(memory));
    TeamAssignmentOptions o;
    o.role_memory = memory;
    TeamAssignment with_past(o), fresh(o);
    ASSERT_TRUE(with_past.update(wm_swapped, t, 0, false));
    EXPECT_EQ(with_past.role_of(4), 5);
    ASSERT_TRUE(with_past.update(wm_halfway, t, 0, false));
    ASSERT_TRUE(fresh.update(wm_halfway, t, 0, false));
    EXPECT_EQ(fresh.role_of(4), 4);
    if (memory == RoleMemory::Home) EXPECT_EQ(with_past.plan().role_of, fresh.plan().role_of);
    else EXPECT_EQ(with_past.role_of(4), 5);  // the old solution is kept by its bonus
  }
}

TEST(TeamAssignment, OwnNewRoleIsTakenAfterConfirmCyclesInARow) {
  StaticFormation f;
  const Targets t = f.targets_for({}, "play_on");
  auto ps = team_on_targets(t);
  std::swap(ps[3].pos, ps[4].pos);
  const auto swapped = world_of(4, rcss::PlayMode::PlayOn, {}, ps);
  const auto home = world_of(4, rcss::PlayMode::PlayOn, {}, team_on_targets(t));
  TeamAssignmentOptions o;
  o.confirm_cycles = 3;
  TeamAssignment ta(o);
  ASSERT_TRUE(ta.update(home, t, 0, false));
  EXPECT_EQ(ta.self_role(), 4);
  // One noisy cycle that plans the swap changes nothing ...
  ASSERT_TRUE(ta.update(swapped, t, 0, false));
  EXPECT_EQ(ta.role_of(4), 5);
  EXPECT_EQ(ta.self_role(), 4);
  ASSERT_TRUE(ta.update(home, t, 0, false));
  // ... three in a row do.
  for (int k = 1; k <= 3; ++k) {
    ASSERT_TRUE(ta.update(swapped, t, 0, false));
    EXPECT_EQ(ta.self_role(), k < 3 ? 4 : 5) << "cycle " << k;
  }
  // While chasing (excluded, no role) the role is kept for afterwards.
  o.exclude_chaser = true;
  TeamAssignment chasing(o);
  ASSERT_TRUE(chasing.update(swapped, t, 4, false));
  EXPECT_EQ(chasing.plan().role_of[4], 0);
  EXPECT_EQ(chasing.self_role(), 4);
}

TEST(TeamAssignment, ChaserKeepsItsPlaceInTheAssignmentByDefault) {
  StaticFormation f;
  const Vector2D ball{-30.0, 25.0};
  const Targets t = f.targets_for(ball, "play_on");
  auto ps = team_on_targets(t);
  ps[6].pos = ball;
  TeamAssignment ta;
  ASSERT_TRUE(ta.update(world_of(5, rcss::PlayMode::PlayOn, ball, ps), t, 7, false));
  EXPECT_GT(ta.plan().role_of[7], 0);
  for (int r = 2; r <= 11; ++r) EXPECT_GT(ta.plan().unum_of_role[static_cast<std::size_t>(r)], 0) << "role " << r;
}

TEST(TeamAssignment, RoleMemoryNamesParse) {
  EXPECT_EQ(*parse_role_memory("home"), RoleMemory::Home);
  EXPECT_EQ(*parse_role_memory("previous"), RoleMemory::Previous);
  const auto bad = parse_role_memory("last");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'last'"), std::string::npos);
}

TEST(TeamAssignment, NoisyWorldModelsMostlyAgree) {
  // Two players see the same scene with independent Gaussian noise (0.5 m) on every teammate; both run
  // 50 cycles of a slowly moving scene, each with its own keep-bonus memory. Agreement = identical plans.
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::uniform_real_distribution<double> jitter(-4.0, 4.0);
  SbspFormation f;
  int agree = 0, total = 0;
  for (int scene = 0; scene < 40; ++scene) {
    TeamAssignment a, b;
    Vector2D ball{jitter(rng) * 10.0, jitter(rng) * 6.0};
    std::array<Vector2D, 11> truth;
    const Targets t0 = f.targets_for(ball, "play_on");
    for (int i = 0; i < 11; ++i) truth[static_cast<std::size_t>(i)] = t0[static_cast<std::size_t>(i)] + Vector2D{jitter(rng), jitter(rng)};
    for (int cycle = 0; cycle < 50; ++cycle) {
      ball += Vector2D{0.3, 0.1};
      const Targets t = f.targets_for(ball, "play_on");
      auto seen = [&](int observer) {
        std::vector<world::FullstatePlayer> ps;
        for (int u = 1; u <= 11; ++u) {
          Vector2D p = truth[static_cast<std::size_t>(u - 1)];
          if (u != observer) p += Vector2D{noise(rng), noise(rng)};
          ps.push_back(lineup_player(world::SideId::Left, u, p));
        }
        return world_of(observer, rcss::PlayMode::PlayOn, ball, ps);
      };
      auto wa = seen(3), wb = seen(8);
      ASSERT_TRUE(a.update(wa, t, 0, false));
      ASSERT_TRUE(b.update(wb, t, 0, false));
      ++total;
      if (a.plan().role_of == b.plan().role_of) ++agree;
      // Everybody moves a little toward the role observer a gave it.
      for (int u = 2; u <= 11; ++u) {
        auto& p = truth[static_cast<std::size_t>(u - 1)];
        p += (t[static_cast<std::size_t>(a.role_of(u) - 1)] - p) * 0.1;
      }
    }
  }
  const double rate = static_cast<double>(agree) / total;
  std::printf("assignment agreement between two noisy views (0.5 m): %.1f%% of %d cycles\n", 100.0 * rate, total);
  EXPECT_GE(rate, 0.85);
}

TEST(TeamAssignment, MarkingAssignsDistinctOpponents) {
  StaticFormation f;
  const Vector2D ball{-35.0, 5.0};
  const Targets t = f.targets_for(ball, "mark");
  auto ps = team_on_targets(t);
  const std::vector<Vector2D> theirs = {{-40.0, -10.0}, {-38.0, 0.0}, {-42.0, 12.0}, {-30.0, 20.0}, {-25.0, -5.0}};
  for (std::size_t i = 0; i < theirs.size(); ++i)
    ps.push_back(lineup_player(world::SideId::Right, static_cast<int>(i) + 2, theirs[i]));
  ps.push_back(lineup_player(world::SideId::Right, 9, {10.0, 0.0}));  // in their half: not marked
  auto wm = world_of(4, rcss::PlayMode::PlayOn, ball, ps);
  TeamAssignment ta;
  ta.set_mark_weights(assign::MarkWeights{});
  ASSERT_TRUE(ta.update(wm, t, 6, true));
  std::set<int> marked;
  int markers = 0;
  for (int u = 2; u <= 11; ++u) {
    const int m = ta.plan().mark_of[static_cast<std::size_t>(u)];
    if (m == 0) continue;
    ++markers;
    EXPECT_NE(u, 6) << "the chaser does not mark";
    EXPECT_TRUE(marked.insert(m).second) << "opponent " << m << " marked twice";
    EXPECT_NE(m, 9);
  }
  EXPECT_EQ(markers, 5);  // every opponent in our half is marked once
  EXPECT_EQ(ta.plan().mark_of[1], 0);  // not the goalie
}

TEST(TeamAssignment, DecisionWritesMarkAndRoleIntoTheTrace) {
  const Vector2D ball{-35.0, 5.0};
  StaticFormation f;
  const Targets t = f.targets_for(ball, "play_on");
  auto ps = team_on_targets(t);
  ps.push_back(lineup_player(world::SideId::Right, 7, {-40.0, -8.0}));
  ps.push_back(lineup_player(world::SideId::Right, 8, {-38.0, 10.0}));
  DecisionOptions o;
  o.mark_context = "play_on";  // the built-in context mapping has no "mark" context
  Decision d(std::make_unique<StaticFormation>(), o);
  d.set_mark_weights(assign::MarkWeights{});
  auto wm = world_of(2, rcss::PlayMode::PlayOn, ball, ps);
  d.decide(wm);
  const TeamPlan& p = d.team().plan();
  ASSERT_NE(p.chaser, 2);
  const int m = p.mark_of[2];
  const std::string row = d.trace().to_csv();
  if (m > 0) {
    EXPECT_EQ(d.trace().mark_side, 'r');
    EXPECT_EQ(d.trace().mark_unum, m);
    EXPECT_NE(row.find(",r," + std::to_string(m) + ","), std::string::npos) << row;
    EXPECT_NEAR(d.trace().target.dist(p.mark_point[2]), 0.0, 1e-6);
  }
  // Two opponents, nine available markers: both opponents marked by somebody.
  int markers = 0;
  for (int u = 2; u <= 11; ++u) markers += p.mark_of[static_cast<std::size_t>(u)] > 0;
  EXPECT_EQ(markers, 2);
  // Without weights nothing is marked and the columns stay empty.
  Decision plain(std::make_unique<StaticFormation>(), o);
  plain.decide(wm);
  EXPECT_FALSE(plain.trace().mark_unum.has_value());
  EXPECT_NE(plain.trace().to_csv().find(",,,"), std::string::npos);
}

}  // namespace
}  // namespace fs::agent
