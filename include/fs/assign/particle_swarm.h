#pragma once
/// @file
/// A seeded global-best particle swarm optimiser (Kennedy & Eberhart 1995 with inertia weight, Shi & Eberhart
/// 1998) minimising f: R^d -> R inside box bounds. Used to tune `MarkWeights` (paper §6 "Mark").

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fs/common/result.h"

namespace fs::assign {

/// Options of `ParticleSwarm`. Defaults are the common constriction-equivalent constants (w = 0.7298,
/// c1 = c2 = 1.49618, Clerc & Kennedy 2002).
struct PsoOptions {
  std::vector<double> lower;    ///< lower bound per dimension (required, size d >= 1)
  std::vector<double> upper;    ///< upper bound per dimension (> lower)
  std::vector<double> initial;  ///< optional start position of particle 0 (inside the bounds); empty = random
  int particles = 24;           ///< swarm size (>= 1)
  int iterations = 60;          ///< velocity/position updates after the initial evaluation (>= 0)
  double inertia = 0.7298;      ///< w: weight of the previous velocity ([0, 1))
  double cognitive = 1.49618;   ///< c1: pull toward the particle's own best (>= 0)
  double social = 1.49618;      ///< c2: pull toward the swarm's best (>= 0)
  double max_velocity_fraction = 0.2;  ///< |v_d| <= fraction * (upper_d - lower_d) ((0, 1])
  std::uint64_t seed = 1;              ///< RNG seed; the result depends on the seed only, not on `threads`
  int threads = 1;                     ///< objective evaluations in parallel (>= 1); f must be thread-safe

  /// Names the first invalid field, its value and the rule.
  Status validate() const;
};

/// Reported after every iteration (iteration 0 = the initial swarm).
struct PsoProgress {
  int iteration = 0;
  int evaluations = 0;
  double best_value = 0.0;
  const std::vector<double>* best_position = nullptr;
};

/// Outcome of a run.
struct PsoSummary {
  std::vector<double> best_position;
  double best_value = 0.0;
  int iterations = 0;              ///< updates done
  int evaluations = 0;             ///< objective calls
  int non_finite_evaluations = 0;  ///< calls that returned NaN/inf (counted as +inf)
  bool stopped_by_callback = false;
  std::vector<double> best_per_iteration;  ///< swarm best after iteration 0..iterations
};

/// The objective to minimise; must be thread-safe when `threads > 1`.
using PsoObjective = std::function<double(const std::vector<double>&)>;
/// Evaluates one generation: the positions in particle order -> their values in the same order. It may run them
/// anywhere (other processes, other machines); the run depends only on the values it returns. May throw.
using PsoBatchObjective = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;
/// Progress callback; return false to stop early.
using PsoCallback = std::function<bool(const PsoProgress&)>;

class ParticleSwarm {
 public:
  explicit ParticleSwarm(PsoOptions options);
  const PsoOptions& options() const { return options_; }

  /// Runs the swarm. Errors: invalid options; an exception thrown by the objective (its message).
  Result<PsoSummary> minimize(const PsoObjective& f, const PsoCallback& progress = {}) const;
  /// The same with a whole generation per call (`threads` is not used). Also an error: a generation whose
  /// value count is not the particle count.
  Result<PsoSummary> minimize_batch(const PsoBatchObjective& f, const PsoCallback& progress = {}) const;

 private:
  PsoOptions options_;
};

}  // namespace fs::assign
