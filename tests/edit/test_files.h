#pragma once
// Helpers of the edit tests: a scratch directory per test process and a small snapshot table.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "fs/learn/snapshot_table.h"

namespace fs::edit::test {

inline std::filesystem::path scratch(const std::string& name) {
  const char* t = std::getenv("TMPDIR");
  const auto dir = std::filesystem::path(t ? t : "/tmp") / ("fs_edit_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path test_data(const std::string& name) {
  const char* d = std::getenv("FS_TEST_DATA");
  return std::filesystem::path(d ? d : "tests/data") / name;
}

/// n rows: the ball zigzags, (10 i - 20, i + (i odd ? 10 : -6)); player u at (-50 + 9 u + ball_x / 4,
/// (u odd ? 1 : -1) * 2 u + ball_y / 2): affine in the ball, so any interpolation inside the samples is exact.
inline learn::SnapshotTable rows(int n) {
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    cols.push_back(learn::agent_column(u, 'x'));
    cols.push_back(learn::agent_column(u, 'y'));
  }
  learn::SnapshotTable t(cols);
  for (int i = 0; i < n; ++i) {
    const double bx = 10.0 * i - 20.0, by = i + (i % 2 ? 10.0 : -6.0);
    std::vector<double> v{bx, by};
    for (int u = 1; u <= learn::kNumAgents; ++u) {
      v.push_back(-50.0 + 9.0 * u + bx / 4);
      v.push_back((u % 2 ? 1.0 : -1.0) * 2.0 * u + by / 2);
    }
    t.add_row(v);
  }
  return t;
}

}  // namespace fs::edit::test
