// The per-cycle solvers must not allocate once warmed up: this binary counts global operator new calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "fs/assign/hungarian_solver.h"
#include "fs/assign/marking_assigner.h"
#include "fs/assign/position_assigner.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fs::assign {
namespace {

TEST(Allocation, WarmSolversAllocateNothingPerCycle) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34, 34);
  HungarianSolver solver;
  Assignment out;
  WeightMatrix w(11, 22);
  PositionAssigner positions;
  RoleAssignment roles;
  std::vector<AgentInput> agents(11);
  std::vector<Vector2D> targets(11);
  MarkingAssigner marking;
  MarkingResult marks;
  std::vector<std::optional<Vector2D>> ours(6);
  std::vector<Vector2D> opponents(6);

  auto cycle = [&] {
    for (int i = 0; i < 11; ++i)
      for (int j = 0; j < 22; ++j) w(i, j) = x(rng);
    ASSERT_TRUE(solver.solve(w, out).ok());
    for (auto& a : agents) a.pos = Vector2D{x(rng), y(rng)};
    for (auto& t : targets) t = {x(rng), y(rng)};
    ASSERT_TRUE(positions.assign(agents, targets, roles).ok());
    for (auto& o : ours) o = Vector2D{x(rng), y(rng)};
    for (auto& o : opponents) o = {x(rng), y(rng)};
    ASSERT_TRUE(marking.assign(ours, opponents, {0, 0}, MarkWeights{}, marks).ok());
  };
  cycle();  // warm-up sizes every workspace
  const long before = g_allocations.load();
  for (int t = 0; t < 100; ++t) cycle();
  EXPECT_EQ(g_allocations.load() - before, 0);
  // Control: the counter does see allocations (a fresh solver sizes its workspace).
  const long control = g_allocations.load();
  ASSERT_TRUE(solve_max_weight(w).ok());
  EXPECT_GT(g_allocations.load() - control, 0);
}

}  // namespace
}  // namespace fs::assign
