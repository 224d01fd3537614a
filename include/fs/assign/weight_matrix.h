#pragma once
/// @file
/// A dense row-major matrix of agent-position weights: row i = agent i, column j = position j.

#include <cstddef>
#include <vector>

#include "fs/common/assert.h"

namespace fs::assign {

/// Weights `w(i, j)` of giving position j to agent i (larger is better). `resize` keeps the capacity, so a
/// matrix reused every cycle allocates only when it grows.
class WeightMatrix {
 public:
  WeightMatrix() = default;
  /// `rows` agents x `cols` positions, every weight `fill`.
  WeightMatrix(int rows, int cols, double fill = 0.0) { resize(rows, cols, fill); }

  /// Reshapes to `rows` x `cols` with every weight `fill`; allocation-free when it fits the capacity.
  void resize(int rows, int cols, double fill = 0.0) {
    FS_DEMAND(rows >= 0 && cols >= 0);
    rows_ = rows;
    cols_ = cols;
    data_.assign(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), fill);
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }

  double& operator()(int i, int j) {
    FS_ASSERT(i >= 0 && i < rows_ && j >= 0 && j < cols_);
    return data_[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(j)];
  }
  double operator()(int i, int j) const {
    FS_ASSERT(i >= 0 && i < rows_ && j >= 0 && j < cols_);
    return data_[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(j)];
  }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<double> data_;
};

}  // namespace fs::assign
