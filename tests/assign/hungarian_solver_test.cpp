#include "fs/assign/hungarian_solver.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace fs::assign {
namespace {

// rapidcheck reads RC_PARAMS lazily on first use: fix its seed unless the caller chose one.
const bool kSeeded = [] { return setenv("RC_PARAMS", "seed=20261214", 0) == 0; }();

// Best total over all injective agent -> position maps (DFS over permutations).
double brute_force_best(const WeightMatrix& w) {
  const int n = w.rows(), k = w.cols();
  std::vector<char> used(static_cast<std::size_t>(k), 0);
  double best = -std::numeric_limits<double>::infinity();
  auto dfs = [&](auto&& self, int i, double sum) -> void {
    if (i == n) {
      best = std::max(best, sum);
      return;
    }
    for (int j = 0; j < k; ++j) {
      if (used[j]) continue;
      used[j] = 1;
      self(self, i + 1, sum + w(i, j));
      used[j] = 0;
    }
  };
  dfs(dfs, 0, 0.0);
  return n == 0 ? 0.0 : best;
}

bool is_injective(const Assignment& a, int k) {
  std::vector<char> seen(static_cast<std::size_t>(k), 0);
  for (int j : a.position_of_agent) {
    if (j < 0 || j >= k || seen[j]) return false;
    seen[j] = 1;
  }
  return true;
}

WeightMatrix random_matrix(std::mt19937& rng, int n, int k, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  WeightMatrix w(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) w(i, j) = d(rng);
  return w;
}

TEST(HungarianSolver, SmallKnownCase) {
  WeightMatrix w(3, 3);
  const double v[3][3] = {{7, 5, 1}, {6, 8, 2}, {1, 3, 9}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w(i, j) = v[i][j];
  auto a = solve_max_weight(w);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->position_of_agent, (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(a->total_weight, 24.0);
}

TEST(HungarianSolver, GreedyWouldBeWrong) {
  // Greedy (agent 0 takes its best column 0) gives 10 + 1 = 11; optimum is 9 + 8 = 17.
  WeightMatrix w(2, 2);
  w(0, 0) = 10;
  w(0, 1) = 9;
  w(1, 0) = 8;
  w(1, 1) = 1;
  auto a = solve_max_weight(w);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->position_of_agent, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a->total_weight, 17.0);
}

TEST(HungarianSolver, EmptyProblem) {
  auto a = solve_max_weight(WeightMatrix(0, 5));
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a->position_of_agent.empty());
  EXPECT_EQ(a->total_weight, 0.0);
  EXPECT_TRUE(solve_max_weight(WeightMatrix(0, 0)).ok());
}

TEST(HungarianSolver, MoreAgentsThanPositionsIsAnError) {
  auto a = solve_max_weight(WeightMatrix(3, 2));
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message, "assignment: 3 agents but only 2 positions (need positions >= agents)");
}

TEST(HungarianSolver, NonFiniteWeightsAreErrorsNamingTheCell) {
  WeightMatrix w(2, 3, 1.0);
  w(1, 2) = std::numeric_limits<double>::quiet_NaN();
  auto a = solve_max_weight(w);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message, "assignment: weight (1, 2) is NaN; weights must be finite");
  w(1, 2) = 0.0;
  w(0, 1) = -std::numeric_limits<double>::infinity();
  a = solve_max_weight(w);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().message, "assignment: weight (0, 1) is infinite; weights must be finite");
}

TEST(HungarianSolver, NegativeWeights) {
  WeightMatrix w(2, 3);
  w(0, 0) = -1;
  w(0, 1) = -5;
  w(0, 2) = -0.5;
  w(1, 0) = -2;
  w(1, 1) = -9;
  w(1, 2) = -0.1;
  auto a = solve_max_weight(w);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->position_of_agent, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(a->total_weight, -1.1);
}

TEST(HungarianSolver, AllTiesGiveAValidDeterministicAnswer) {
  WeightMatrix w(4, 6, 2.5);
  HungarianSolver s;
  Assignment a, b;
  ASSERT_TRUE(s.solve(w, a).ok());
  ASSERT_TRUE(s.solve(w, b).ok());
  EXPECT_TRUE(is_injective(a, 6));
  EXPECT_EQ(a.position_of_agent, b.position_of_agent);
  EXPECT_DOUBLE_EQ(a.total_weight, 10.0);
}

TEST(HungarianSolver, DegenerateTiesMatchBruteForce) {
  // Integer weights from a tiny range: many optimal assignments, the total must still be optimal.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(0, 2);
  HungarianSolver s;
  Assignment a;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 6, k = n + trial % 3;
    WeightMatrix w(n, k);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < k; ++j) w(i, j) = d(rng);
    ASSERT_TRUE(s.solve(w, a).ok());
    ASSERT_TRUE(is_injective(a, k));
    ASSERT_EQ(a.total_weight, brute_force_best(w)) << "trial " << trial;
  }
}

TEST(HungarianSolver, SeededRandomAgainstBruteForceUpToEight) {
  std::mt19937 rng(20261214);
  HungarianSolver s;
  Assignment a;
  for (int n = 0; n <= 8; ++n) {
    for (int extra = 0; extra <= (n >= 7 ? 1 : 3); ++extra) {
      const int k = n + extra;
      for (int trial = 0; trial < (n >= 7 ? 3 : 20); ++trial) {
        WeightMatrix w = random_matrix(rng, n, k, -50.0, 50.0);
        ASSERT_TRUE(s.solve(w, a).ok());
        ASSERT_TRUE(is_injective(a, k));
        double sum = 0.0;
        for (int i = 0; i < n; ++i) sum += w(i, a.position_of_agent[i]);
        EXPECT_DOUBLE_EQ(a.total_weight, sum);
        EXPECT_NEAR(a.total_weight, brute_force_best(w), 1e-9) << "n=" << n << " k=" << k;
      }
    }
  }
}

TEST(HungarianSolver, WorkspaceReuseAcrossShapes) {
  std::mt19937 rng(3);
  HungarianSolver s;
  s.reserve(22);
  Assignment a;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = trial % 7, k = n + (trial * 5) % 4;
    WeightMatrix w = random_matrix(rng, n, k, 0.0, 1.0);
    ASSERT_TRUE(s.solve(w, a).ok());
    EXPECT_NEAR(a.total_weight, brute_force_best(w), 1e-12);
  }
}

RC_GTEST_PROP(HungarianProperty, OptimalInjectiveAndShiftInvariant, ()) {
  const int n = *rc::gen::inRange(0, 7);
  const int k = n + *rc::gen::inRange(0, 3);
  const auto cells =
      *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(n * k), rc::gen::inRange(-1000, 1000));
  WeightMatrix w(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) w(i, j) = cells[static_cast<std::size_t>(i * k + j)] / 10.0;
  auto a = solve_max_weight(w);
  RC_ASSERT(a.ok());
  RC_ASSERT(is_injective(*a, k));
  RC_ASSERT(std::abs(a->total_weight - brute_force_best(w)) < 1e-9);

  // Adding a constant to one agent's row changes the optimum total by exactly that constant.
  if (n > 0) {
    const int row = *rc::gen::inRange(0, n);
    WeightMatrix shifted = w;
    for (int j = 0; j < k; ++j) shifted(row, j) += 12.5;
    auto b = solve_max_weight(shifted);
    RC_ASSERT(b.ok());
    RC_ASSERT(std::abs(b->total_weight - (a->total_weight + 12.5)) < 1e-9);
  }
}

RC_GTEST_PROP(HungarianProperty, NoSwapImprovesTheSolution, ()) {
  const int n = *rc::gen::inRange(2, 12);
  const int k = n + *rc::gen::inRange(0, 12);
  const auto cells =
      *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(n * k), rc::gen::inRange(-500, 500));
  WeightMatrix w(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) w(i, j) = cells[static_cast<std::size_t>(i * k + j)];
  auto a = solve_max_weight(w);
  RC_ASSERT(a.ok());
  const auto& pos = a->position_of_agent;
  std::vector<char> taken(static_cast<std::size_t>(k), 0);
  for (int j : pos) taken[j] = 1;
  for (int i = 0; i < n; ++i) {
    for (int i2 = i + 1; i2 < n; ++i2)  // pairwise swap
      RC_ASSERT(w(i, pos[i]) + w(i2, pos[i2]) >= w(i, pos[i2]) + w(i2, pos[i]));
    for (int j = 0; j < k; ++j)  // move to a free position
      if (!taken[j]) RC_ASSERT(w(i, pos[i]) >= w(i, j));
  }
}

}  // namespace
}  // namespace fs::assign
