#include "fs/assign/hungarian_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fs::assign {

void HungarianSolver::reserve(int max_positions) {
  const auto size = static_cast<std::size_t>(max_positions) + 1;
  u_.reserve(size);
  v_.reserve(size);
  minv_.reserve(size);
  p_.reserve(size);
  way_.reserve(size);
  used_.reserve(size);
}

Status HungarianSolver::solve(const WeightMatrix& w, Assignment& out) {
  const int n = w.rows();
  const int k = w.cols();
  if (n > k)
    return Error{"assignment: " + std::to_string(n) + " agents but only " + std::to_string(k) +
                 " positions (need positions >= agents)"};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j)
      if (!std::isfinite(w(i, j)))
        return Error{"assignment: weight (" + std::to_string(i) + ", " + std::to_string(j) + ") is " +
                     (std::isnan(w(i, j)) ? "NaN" : "infinite") + "; weights must be finite"};

  out.position_of_agent.resize(static_cast<std::size_t>(n));
  out.total_weight = 0.0;
  if (n == 0) return ok_status();

  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto cols = static_cast<std::size_t>(k) + 1;
  u_.assign(static_cast<std::size_t>(n) + 1, 0.0);
  v_.assign(cols, 0.0);
  minv_.assign(cols, kInf);
  p_.assign(cols, 0);
  way_.assign(cols, 0);
  used_.assign(cols, 0);

  // Minimise cost = -weight. Each row is inserted by a Dijkstra-like search over reduced costs
  // c(i,j) - u_i - v_j >= 0 from the virtual column 0, then the path is flipped (e-maxx / JV formulation).
  for (int i = 1; i <= n; ++i) {
    p_[0] = i;
    int j0 = 0;
    std::fill(minv_.begin(), minv_.end(), kInf);
    std::fill(used_.begin(), used_.end(), 0);
    do {
      used_[j0] = 1;
      const int i0 = p_[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= k; ++j) {
        if (used_[j]) continue;
        const double cur = -w(i0 - 1, j - 1) - u_[i0] - v_[j];
        if (cur < minv_[j]) {
          minv_[j] = cur;
          way_[j] = j0;
        }
        if (minv_[j] < delta) {
          delta = minv_[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= k; ++j) {
        if (used_[j]) {
          u_[p_[j]] += delta;
          v_[j] -= delta;
        } else {
          minv_[j] -= delta;
        }
      }
      j0 = j1;
    } while (p_[j0] != 0);
    do {
      const int j1 = way_[j0];
      p_[j0] = p_[j1];
      j0 = j1;
    } while (j0 != 0);
  }

  for (int j = 1; j <= k; ++j)
    if (p_[j] != 0) out.position_of_agent[static_cast<std::size_t>(p_[j] - 1)] = j - 1;
  for (int i = 0; i < n; ++i) out.total_weight += w(i, out.position_of_agent[static_cast<std::size_t>(i)]);
  return ok_status();
}

Result<Assignment> solve_max_weight(const WeightMatrix& w) {
  HungarianSolver solver;
  Assignment a;
  if (auto s = solver.solve(w, a); !s.ok()) return s.error();
  return a;
}

}  // namespace fs::assign
