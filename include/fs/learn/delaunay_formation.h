#pragma once
/// @file
/// DelaunayFormation: the baseline HELIOS uses (librcsc's FormationDT): the ball points of the samples are
/// triangulated (OpenCV Subdiv2D Delaunay), a ball inside a triangle gets the barycentric interpolation of
/// the three samples' player positions, a ball outside the convex hull gets the nearest sample's positions.
/// Duplicate ball points keep the first sample. Point location uses a uniform grid over the triangles, so a
/// lookup allocates nothing.

#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_function.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

class DelaunayFormation final : public FormationFunction {
 public:
  /// Builds from the rows of `table` that have the ball and all 11 players; error with < 3 such rows.
  static Result<DelaunayFormation> create(const SnapshotTable& table);

  Targets targets(const FormationFeatures& f) const override;
  const std::vector<std::string>& extra_features() const override { return no_extra_; }
  std::string kind() const override { return "delaunay"; }

  int num_samples() const { return static_cast<int>(balls_.size()); }
  int num_triangles() const { return static_cast<int>(tris_.size()); }

 private:
  struct Tri {
    int v[3];
    double x0, y0, inv_det, e1x, e1y, e2x, e2y;  // barycentric set-up
  };
  bool locate(const Vector2D& p, int& tri, double& l1, double& l2) const;
  int nearest(const Vector2D& p) const;

  std::vector<Vector2D> balls_;
  std::vector<Targets> players_;
  std::vector<Tri> tris_;
  // Grid over the samples' bounding box: cell -> [begin, end) into cell_tris_.
  double gx0_ = 0, gy0_ = 0, gcw_ = 1, gch_ = 1;
  int gnx_ = 1, gny_ = 1;
  std::vector<int> cell_begin_, cell_tris_;
  std::vector<std::string> no_extra_;
};

}  // namespace fs::learn
