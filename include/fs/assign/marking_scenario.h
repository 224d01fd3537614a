#pragma once
/// @file
/// A tiny kinematic marking scenario (not the full simulator): opponents run from midfield toward spots in
/// front of our goal with random heading noise, one of them carries the ball; our defenders each see the
/// others with Gaussian observation noise (no communication), re-solve marking every cycle on their own view
/// and move at most `defender_speed` toward their own marking point. It feeds the metrics of
/// marking_metrics.h and the PSO tuning of `MarkWeights` (fs_tune).

#include <cstdint>
#include <span>
#include <vector>

#include "fs/assign/mark_weights.h"
#include "fs/assign/marking_metrics.h"
#include "fs/common/result.h"

namespace fs::assign {

/// One episode; all randomness comes from `seed`.
struct MarkingScenario {
  std::uint64_t seed = 1;                    ///< episode RNG seed
  int defenders = 5;                         ///< our markers (>= 0)
  int opponents = 5;                         ///< attackers (>= 1)
  int cycles = 100;                          ///< simulated cycles (>= 1)
  double opponent_speed = 0.5;               ///< attackers' speed (m/cycle, >= 0)
  double opponent_heading_noise_deg = 25.0;  ///< s.d. of the attackers' heading noise per cycle (deg, >= 0)
  double defender_speed = 0.75;    ///< defenders' maximum speed (m/cycle, > 0; the brief's 0.5..1.0)
  double observation_noise = 0.3;  ///< s.d. per coordinate of each defender's view of the others (m, >= 0)

  Status validate() const;
};

/// `count` scenarios drawn from `seed`: 4..6 defenders, defenders-1..defenders+1 opponents, defender speed
/// uniform 0.5..1.0 m/cycle, opponent speed uniform 0.3..0.8 m/cycle, the other fields at their defaults.
std::vector<MarkingScenario> make_marking_scenarios(int count, std::uint64_t seed);

/// How the defenders choose whom to mark.
enum class MarkingPolicy {
  Assignment,     ///< `MarkingAssigner` with the given weights (max-weight matching)
  GreedyNearest,  ///< each defender the opponent nearest to it (`greedy_nearest_marking`)
};

/// A finished episode: its metrics and, when asked for, the frames (true positions per cycle).
struct ScenarioRun {
  MarkingMetrics metrics;
  std::vector<MarkingFrame> frames;
};

/// Runs one episode. Errors: invalid scenario, weights or metric options.
Result<ScenarioRun> run_marking_scenario(const MarkingScenario& scenario, MarkingPolicy policy,
                                         const MarkWeights& weights,
                                         const MarkingMetricOptions& metric_options,
                                         bool keep_frames = false);

/// Objective = time_weight * mean(time to mark the most dangerous / cycles)
///           + unmarked_weight * mean(unmarked dangerous per cycle) + double_weight * mean(double marked per
///           cycle).
struct MarkingObjectiveOptions {
  MarkingMetricOptions metrics;  ///< marked/dangerous definitions
  double time_weight =
      1.0;  ///< per fraction of the episode until the most dangerous opponent is marked (>= 0)
  double unmarked_weight = 1.0;  ///< per unmarked dangerous opponent per cycle (>= 0)
  double double_weight = 1.0;    ///< per double-marked opponent per cycle (>= 0)
  int threads = 1;               ///< scenarios run in parallel (>= 1); the result does not depend on it

  Status validate() const;
};

/// Means over the scenarios.
struct MarkingEvaluation {
  double objective = 0.0;
  double mean_time_to_mark = 0.0;        ///< cycles
  double mean_unmarked_dangerous = 0.0;  ///< per cycle
  double mean_double_marked = 0.0;       ///< per cycle
  double all_marked_fraction = 0.0;      ///< of cycles
  double all_marked_at_end = 0.0;        ///< fraction of scenarios with every opponent marked at the end
  int scenarios = 0;
};

/// Runs every scenario with `weights` (seeded, parallel over scenarios) and combines the metrics.
Result<MarkingEvaluation> evaluate(const MarkWeights& weights, std::span<const MarkingScenario> scenarios,
                                   const MarkingObjectiveOptions& options,
                                   MarkingPolicy policy = MarkingPolicy::Assignment);

}  // namespace fs::assign
