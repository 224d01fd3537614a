#pragma once
/// @file
/// Exact rectangular maximum-weight assignment (Hungarian method in the shortest-augmenting-path form of
/// Jonker-Volgenant): n agents, k >= n positions, every agent gets a distinct position, the sum of weights is
/// maximal. O(n^2 k) time, O(k) workspace.

#include <vector>

#include "fs/assign/weight_matrix.h"
#include "fs/common/result.h"

namespace fs::assign {

/// One solution: `position_of_agent[i]` is the column given to agent (row) i; `total_weight` is the sum of
/// the chosen weights.
struct Assignment {
  std::vector<int> position_of_agent;
  double total_weight = 0.0;
};

/// A reusable solver: its workspace (potentials, augmenting-path arrays) is kept between calls, so solving
/// the same or smaller shapes every cycle allocates nothing (after the first call or `reserve`).
///
/// Determinism: for identical input the result is identical on every machine (no randomness, fixed scan
/// order). Among several optimal assignments the one found is fixed by the scan order: rows are inserted in
/// index order 0..n-1 and, on equal reduced cost, the lowest column index is taken first.
class HungarianSolver {
 public:
  /// Sizes the workspace for up to `max_positions` positions so that later solves do not allocate.
  void reserve(int max_positions);

  /// Solves `w` (rows = agents, cols = positions) into `out`, reusing `out`'s capacity.
  /// Errors: more agents than positions; a NaN or infinite weight (named with its row and column).
  /// n = 0 gives an empty assignment with total 0. Negative weights are fine.
  Status solve(const WeightMatrix& w, Assignment& out);

 private:
  // 1-based arrays of the shortest-augmenting-path method, index 0 is the virtual start column.
  std::vector<double> u_;     // row potentials (n+1)
  std::vector<double> v_;     // column potentials (k+1)
  std::vector<double> minv_;  // shortest reduced distance to each column in the current search (k+1)
  std::vector<int> p_;        // row matched to each column, 0 = free (k+1)
  std::vector<int> way_;      // predecessor column on the augmenting path (k+1)
  std::vector<char> used_;    // column already in the search tree (k+1)
};

/// Convenience: solves with a fresh solver. Same errors as `HungarianSolver::solve`.
Result<Assignment> solve_max_weight(const WeightMatrix& w);

}  // namespace fs::assign
