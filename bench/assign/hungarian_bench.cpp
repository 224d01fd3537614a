// Per-cycle cost of the assignment solver on the shapes a player solves every cycle.
//   build/bin/hungarian_bench
#include <benchmark/benchmark.h>

#include <random>

#include "fs/assign/hungarian_solver.h"
#include "fs/assign/marking_assigner.h"
#include "fs/assign/position_assigner.h"

namespace {

using fs::assign::Assignment;
using fs::assign::HungarianSolver;
using fs::assign::WeightMatrix;

// Negative distances between random points on the field, like the position-assignment weights.
WeightMatrix field_weights(int n, int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34.0, 34.0);
  std::vector<double> ax(n), ay(n), px(k), py(k);
  for (int i = 0; i < n; ++i) {
    ax[i] = x(rng);
    ay[i] = y(rng);
  }
  for (int j = 0; j < k; ++j) {
    px[j] = x(rng);
    py[j] = y(rng);
  }
  WeightMatrix w(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) w(i, j) = -std::hypot(ax[i] - px[j], ay[i] - py[j]);
  return w;
}

void BM_Hungarian(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  std::vector<WeightMatrix> inputs;
  for (unsigned s = 0; s < 64; ++s) inputs.push_back(field_weights(n, k, s));
  HungarianSolver solver;
  solver.reserve(k);
  Assignment out;
  out.position_of_agent.reserve(static_cast<std::size_t>(n));
  std::size_t i = 0;
  for (auto _ : state) {
    auto status = solver.solve(inputs[i++ % inputs.size()], out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out.total_weight);
  }
}
BENCHMARK(BM_Hungarian)->Args({11, 11})->Args({11, 22})->Args({5, 5})->Args({22, 22});

// A player's role assignment: 10 field players (one excluded: chasing the ball) to 11 formation targets.
void BM_PositionAssigner(benchmark::State& state) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34.0, 34.0);
  std::vector<fs::assign::AgentInput> agents(11);
  std::vector<fs::Vector2D> targets(11);
  for (auto& a : agents) a.pos = fs::Vector2D{x(rng), y(rng)};
  agents[3].excluded = true;
  for (auto& t : targets) t = {x(rng), y(rng)};
  fs::assign::PositionAssigner assigner;
  fs::assign::RoleAssignment out;
  for (auto _ : state) {
    auto status = assigner.assign(agents, targets, out);
    benchmark::DoNotOptimize(status);
  }
}
BENCHMARK(BM_PositionAssigner);

// Marking: 6 of ours against 6 opponents, weights and features included.
void BM_Marking(benchmark::State& state) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> x(-52.5, 0.0), y(-34.0, 34.0);
  std::vector<std::optional<fs::Vector2D>> ours(6);
  std::vector<fs::Vector2D> opponents(6);
  for (auto& o : ours) o = fs::Vector2D{x(rng), y(rng)};
  for (auto& o : opponents) o = {x(rng), y(rng)};
  fs::assign::MarkingAssigner assigner;
  fs::assign::MarkingResult out;
  for (auto _ : state) {
    auto status = assigner.assign(ours, opponents, {-20, 0}, fs::assign::MarkWeights{}, out);
    benchmark::DoNotOptimize(status);
  }
}
BENCHMARK(BM_Marking);

}  // namespace

BENCHMARK_MAIN();
