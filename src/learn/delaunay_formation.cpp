#include "fs/learn/delaunay_formation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>

namespace fs::learn {

Result<DelaunayFormation> DelaunayFormation::create(const SnapshotTable& table) {
  if (!table.has_standard_columns()) return Error{"Delaunay baseline needs ball_x..p11_y columns"};
  DelaunayFormation d;
  const int bx = table.column("ball_x"), by = table.column("ball_y");
  std::map<std::pair<double, double>, int> seen;
  for (int r = 0; r < table.rows(); ++r) {
    const Vector2D b{table.at(r, bx), table.at(r, by)};
    bool ok = !SnapshotTable::missing(b.x) && !SnapshotTable::missing(b.y);
    Targets t;
    for (int u = 1; ok && u <= kNumAgents; ++u) {
      t[u - 1] = {table.at(r, table.column(agent_column(u, 'x'))), table.at(r, table.column(agent_column(u, 'y')))};
      ok = !SnapshotTable::missing(t[u - 1].x) && !SnapshotTable::missing(t[u - 1].y);
    }
    if (!ok || !seen.emplace(std::make_pair(b.x, b.y), r).second) continue;
    d.balls_.push_back(b);
    d.players_.push_back(t);
  }
  if (d.balls_.size() < 3) return Error{"Delaunay baseline needs at least 3 complete samples with distinct balls"};

  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& b : d.balls_) {
    x0 = std::min(x0, b.x);
    y0 = std::min(y0, b.y);
    x1 = std::max(x1, b.x);
    y1 = std::max(y1, b.y);
  }
  const float margin = 10.0f;
  cv::Subdiv2D sub(cv::Rect2f(static_cast<float>(x0) - margin, static_cast<float>(y0) - margin,
                              static_cast<float>(x1 - x0) + 2 * margin, static_cast<float>(y1 - y0) + 2 * margin));
  std::map<int, int> vertex_to_sample;
  for (size_t i = 0; i < d.balls_.size(); ++i) {
    const int v = sub.insert(cv::Point2f(static_cast<float>(d.balls_[i].x), static_cast<float>(d.balls_[i].y)));
    vertex_to_sample.emplace(v, static_cast<int>(i));
  }
  // Triangles from the edge structure: each edge's left face, skipping faces touching the virtual outer
  // vertices (ids < 4) and repeated faces.
  std::vector<cv::Vec6f> list;
  sub.getTriangleList(list);
  for (const auto& t6 : list) {
    int v[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      int edge = 0, vertex = 0;
      const int loc = sub.locate(cv::Point2f(t6[2 * k], t6[2 * k + 1]), edge, vertex);
      ok = loc == cv::Subdiv2D::PTLOC_VERTEX && vertex_to_sample.count(vertex);
      if (ok) v[k] = vertex_to_sample[vertex];
    }
    if (!ok) continue;
    Tri tri;
    std::copy(v, v + 3, tri.v);
    const Vector2D a = d.balls_[v[0]], b = d.balls_[v[1]], c = d.balls_[v[2]];
    tri.x0 = a.x;
    tri.y0 = a.y;
    tri.e1x = b.x - a.x;
    tri.e1y = b.y - a.y;
    tri.e2x = c.x - a.x;
    tri.e2y = c.y - a.y;
    const double det = tri.e1x * tri.e2y - tri.e1y * tri.e2x;
    if (std::abs(det) < 1e-12) continue;
    tri.inv_det = 1.0 / det;
    d.tris_.push_back(tri);
  }
  if (d.tris_.empty()) return Error{"Delaunay baseline: the ball points are collinear"};

  d.gnx_ = 24;
  d.gny_ = 16;
  d.gx0_ = x0;
  d.gy0_ = y0;
  d.gcw_ = std::max(1e-9, (x1 - x0) / d.gnx_);
  d.gch_ = std::max(1e-9, (y1 - y0) / d.gny_);
  std::vector<std::vector<int>> cells(static_cast<size_t>(d.gnx_ * d.gny_));
  for (size_t k = 0; k < d.tris_.size(); ++k) {
    const Tri& t = d.tris_[k];
    const double tx0 = std::min({t.x0, t.x0 + t.e1x, t.x0 + t.e2x}), tx1 = std::max({t.x0, t.x0 + t.e1x, t.x0 + t.e2x});
    const double ty0 = std::min({t.y0, t.y0 + t.e1y, t.y0 + t.e2y}), ty1 = std::max({t.y0, t.y0 + t.e1y, t.y0 + t.e2y});
    const int cx0 = std::clamp(static_cast<int>(std::floor((tx0 - x0) / d.gcw_)), 0, d.gnx_ - 1);
    const int cx1 = std::clamp(static_cast<int>(std::floor((tx1 - x0) / d.gcw_)), 0, d.gnx_ - 1);
    const int cy0 = std::clamp(static_cast<int>(std::floor((ty0 - y0) / d.gch_)), 0, d.gny_ - 1);
    const int cy1 = std::clamp(static_cast<int>(std::floor((ty1 - y0) / d.gch_)), 0, d.gny_ - 1);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) cells[static_cast<size_t>(cy * d.gnx_ + cx)].push_back(static_cast<int>(k));
  }
  d.cell_begin_.push_back(0);
  for (const auto& c : cells) {
    d.cell_tris_.insert(d.cell_tris_.end(), c.begin(), c.end());
    d.cell_begin_.push_back(static_cast<int>(d.cell_tris_.size()));
  }
  return d;
}

bool DelaunayFormation::locate(const Vector2D& p, int& tri, double& l1, double& l2) const {
  const double fx = (p.x - gx0_) / gcw_, fy = (p.y - gy0_) / gch_;
  if (fx < 0 || fy < 0 || fx > gnx_ || fy > gny_) return false;
  const int cx = std::min(static_cast<int>(fx), gnx_ - 1), cy = std::min(static_cast<int>(fy), gny_ - 1);
  const int c = cy * gnx_ + cx;
  constexpr double eps = 1e-9;
  for (int k = cell_begin_[c]; k < cell_begin_[c + 1]; ++k) {
    const Tri& t = tris_[static_cast<size_t>(cell_tris_[static_cast<size_t>(k)])];
    const double px = p.x - t.x0, py = p.y - t.y0;
    const double a = (px * t.e2y - py * t.e2x) * t.inv_det;
    const double b = (t.e1x * py - t.e1y * px) * t.inv_det;
    if (a >= -eps && b >= -eps && a + b <= 1.0 + eps) {
      tri = cell_tris_[static_cast<size_t>(k)];
      l1 = a;
      l2 = b;
      return true;
    }
  }
  return false;
}

int DelaunayFormation::nearest(const Vector2D& p) const {
  int best = 0;
  double bd = std::numeric_limits<double>::max();
  for (size_t i = 0; i < balls_.size(); ++i) {
    const double d = (balls_[i] - p).length_sq();
    if (d < bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Targets DelaunayFormation::targets(const FormationFeatures& f) const {
  int tri = 0;
  double l1 = 0, l2 = 0;
  if (!locate(f.ball, tri, l1, l2)) return players_[static_cast<size_t>(nearest(f.ball))];
  const Tri& t = tris_[static_cast<size_t>(tri)];
  const Targets& a = players_[static_cast<size_t>(t.v[0])];
  const Targets& b = players_[static_cast<size_t>(t.v[1])];
  const Targets& c = players_[static_cast<size_t>(t.v[2])];
  const double l0 = 1.0 - l1 - l2;
  Targets out;
  for (int u = 0; u < kNumAgents; ++u) out[u] = a[u] * l0 + b[u] * l1 + c[u] * l2;
  return out;
}

}  // namespace fs::learn
