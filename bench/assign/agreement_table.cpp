// How often two players with independently noisy world models compute the same role assignment, by
// quantum and keep bonus. Prints a markdown table.
//   build/bin/assign_agreement_table
#include <cstdio>
#include <random>

#include "fs/assign/position_assigner.h"

int main() {
  using namespace fs::assign;
  constexpr int kTrials = 4000;
  std::printf("| noise s.d. (m) | quantum | keep_bonus | identical assignments |\n|---|---|---|---|\n");
  for (double noise : {0.1, 0.5, 1.0}) {
    for (auto [quantum, keep] : {std::pair{0.0, 0.0}, std::pair{0.05, 0.0}, std::pair{0.2, 0.0},
                                 std::pair{0.05, 1.0}, std::pair{0.05, 3.0}}) {
      std::mt19937 rng(2026);
      std::uniform_real_distribution<double> x(-40.0, 40.0), y(-30.0, 30.0);
      std::normal_distribution<double> g(0.0, noise);
      PositionAssignerOptions o;
      o.quantum = quantum;
      o.keep_bonus = keep;
      PositionAssigner a1(o), a2(o), truth(o);
      RoleAssignment r1, r2, rt;
      int same = 0;
      for (int t = 0; t < kTrials; ++t) {
        std::vector<fs::Vector2D> targets(11);
        for (auto& p : targets) p = {x(rng), y(rng)};
        // Agents near (within a few metres of) the targets, as in play; previous roles from the true scene.
        std::vector<AgentInput> real(10);
        for (int i = 0; i < 10; ++i)
          real[i].pos = targets[i] + fs::Vector2D{4.0 * (x(rng) / 40.0), 4.0 * (y(rng) / 30.0)};
        if (!truth.assign(real, targets, rt).ok()) return 1;
        for (int i = 0; i < 10; ++i) real[i].previous_role = rt.role_of_agent[i];
        auto view = [&] {
          std::vector<AgentInput> v = real;
          for (auto& a : v) *a.pos += fs::Vector2D{g(rng), g(rng)};
          return v;
        };
        if (!a1.assign(view(), targets, r1).ok() || !a2.assign(view(), targets, r2).ok()) return 1;
        same += r1.role_of_agent == r2.role_of_agent ? 1 : 0;
      }
      std::printf("| %.1f | %.2f | %.1f | %.1f%% |\n", noise, quantum, keep, 100.0 * same / kTrials);
    }
  }
  return 0;
}
