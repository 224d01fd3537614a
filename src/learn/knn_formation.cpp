#include "fs/learn/knn_formation.h"

#include <algorithm>
#include <utility>

namespace fs::learn {

Result<KnnFormation> KnnFormation::create(const SnapshotTable& t, int k) {
  if (k < 1) return Error{"kNN: k = " + std::to_string(k) + ": must be >= 1"};
  if (!t.has_standard_columns()) return Error{"kNN: data lacks standard columns (ball_x..p11_y)"};
  KnnFormation f;
  f.k_ = k;
  const int bx = t.column("ball_x"), by = t.column("ball_y");
  for (int r = 0; r < t.rows(); ++r) {
    Targets p{};
    bool ok = !SnapshotTable::missing(t.at(r, bx)) && !SnapshotTable::missing(t.at(r, by));
    for (int u = 1; ok && u <= kNumAgents; ++u) {
      p[u - 1] = {t.at(r, t.column(agent_column(u, 'x'))), t.at(r, t.column(agent_column(u, 'y')))};
      ok = !SnapshotTable::missing(p[u - 1].x) && !SnapshotTable::missing(p[u - 1].y);
    }
    if (!ok) continue;
    f.balls_.push_back({t.at(r, bx), t.at(r, by)});
    f.players_.push_back(p);
  }
  if (static_cast<int>(f.balls_.size()) < k)
    return Error{"kNN: " + std::to_string(f.balls_.size()) + " complete rows, fewer than k = " + std::to_string(k)};
  return f;
}

Targets KnnFormation::targets(const FormationFeatures& f) const {
  std::vector<std::pair<double, int>> d(balls_.size());
  for (size_t i = 0; i < balls_.size(); ++i) {
    const double dx = balls_[i].x - f.ball.x, dy = balls_[i].y - f.ball.y;
    d[i] = {dx * dx + dy * dy, static_cast<int>(i)};
  }
  std::partial_sort(d.begin(), d.begin() + k_, d.end());  // ties broken by the row index: deterministic
  Targets out{};
  for (int j = 0; j < k_; ++j)
    for (int u = 0; u < kNumAgents; ++u) {
      out[u].x += players_[static_cast<size_t>(d[static_cast<size_t>(j)].second)][u].x / k_;
      out[u].y += players_[static_cast<size_t>(d[static_cast<size_t>(j)].second)][u].y / k_;
    }
  return out;
}

}  // namespace fs::learn
