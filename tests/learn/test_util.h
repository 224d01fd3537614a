#pragma once
// Helpers shared by the learn tests: fixture paths and a small synthetic formation data set.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <random>
#include <string>

#include "fs/learn/formation_function.h"
#include "fs/learn/formation_weights.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn::test {

inline std::string shared_dir() {
  const char* d = std::getenv("FS_SHARED_DIR");
  return d ? d : "";
}
inline std::string test_data(const std::string& name) {
  const char* d = std::getenv("FS_TEST_DATA");
  return std::string(d ? d : "tests/data") + "/learn/" + name;
}
inline std::string tmp_path(const std::string& name) {
  return (std::getenv("TMPDIR") ? std::string(std::getenv("TMPDIR")) : std::string("/tmp")) + "/fs_learn_test_" +
         std::to_string(::getpid()) + "_" + name;
}

/// A smooth, mirror-symmetric synthetic formation: agent u sits at a fixed base plus a fraction of the ball
/// position; followers (2, 3, 5) are offsets from agent 4.
inline SnapshotTable synthetic_table(int n, unsigned seed = 7) {
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= kNumAgents; ++u) {
    cols.push_back(agent_column(u, 'x'));
    cols.push_back(agent_column(u, 'y'));
  }
  SnapshotTable t(cols);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-52.0, 52.0), uy(-34.0, 34.0);
  for (int i = 0; i < n; ++i) {
    const double bx = ux(rng), by = uy(rng);
    std::vector<double> row{bx, by};
    for (int u = 1; u <= kNumAgents; ++u) {
      const double base_x = -50.0 + 9.0 * u, base_y = (u % 2 ? 1.0 : -1.0) * 2.0 * u;
      double px = base_x + 0.4 * bx + 3.0 * std::sin(by / 20.0), py = 0.5 * base_y + 0.45 * by;
      row.push_back(px);
      row.push_back(py);
    }
    t.add_row(row);
  }
  return t;
}

/// Largest |G - A'A| over the lower triangle (row >= column), A'A in double: the check of the Gram kernels.
inline double gram_lower_error(const Eigen::MatrixXf& a, const Eigen::MatrixXf& g) {
  const Eigen::MatrixXd ref = a.cast<double>().transpose() * a.cast<double>();
  double err = 0.0;
  for (Eigen::Index q = 0; q < a.cols(); ++q)
    for (Eigen::Index r = q; r < a.cols(); ++r) err = std::max(err, std::abs(g(r, q) - ref(r, q)));
  return err;
}

/// The double-precision Mlp chain in learning order, leaders' estimates feeding followers, ensemble means:
/// the reference of FormationModel's float inference.
inline Targets reference_targets(const FormationWeights& w, Vector2D ball) {
  Targets est{};
  for (int u : w.scheme.order()) {
    std::vector<double> x;
    for (const auto& s : w.agents[u - 1].inputs) {
      const Vector2D v = s.is_agent() ? est[s.agent - 1] : ball;
      x.push_back(v.x);
      x.push_back(v.y);
    }
    double sx = 0, sy = 0;
    for (const Mlp& net : w.agents[u - 1].nets) {
      double y[2];
      net.predict(x.data(), y);
      sx += y[0];
      sy += y[1];
    }
    est[u - 1] = {sx / w.agents[u - 1].nets.size(), sy / w.agents[u - 1].nets.size()};
  }
  return est;
}

}  // namespace fs::learn::test
