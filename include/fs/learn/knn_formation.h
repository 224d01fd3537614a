#pragma once
/// @file
/// KnnFormation: a k-nearest-neighbours baseline: the targets for a ball are the mean positions of the k
/// samples whose ball points are nearest (Euclidean, brute force). Rows lacking the ball or a player are not
/// used. For comparisons only (fs_train compare); a lookup allocates its k-best list.

#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_function.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

class KnnFormation final : public FormationFunction {
 public:
  /// Error when `k` < 1 or the table has fewer than `k` complete rows.
  static Result<KnnFormation> create(const SnapshotTable& table, int k);

  Targets targets(const FormationFeatures& f) const override;
  const std::vector<std::string>& extra_features() const override { return no_extra_; }
  std::string kind() const override { return "knn"; }
  int k() const { return k_; }

 private:
  int k_ = 1;
  std::vector<Vector2D> balls_;
  std::vector<Targets> players_;
  std::vector<std::string> no_extra_;
};

}  // namespace fs::learn
