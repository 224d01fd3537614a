#pragma once
/// @file
/// FormationFunction: the common interface of everything that maps the features a player has (ball position,
/// optional further columns) to the 11 agents' target positions: the trained nets (FormationModel) and the
/// Delaunay-interpolation baseline (DelaunayFormation). Positions in metres, rcssserver's global frame, our
/// goal at x = -52.5 (the frame of the training data).

#include <array>
#include <span>
#include <string>
#include <vector>

#include "fs/common/vector2d.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

/// What the function reads. `extra` holds the values of `FormationFunction::extra_features()` in that order
/// (empty for ball-only schemes).
struct FormationFeatures {
  Vector2D ball;
  std::span<const double> extra = {};
};

using Targets = std::array<Vector2D, kNumAgents>;

class FormationFunction {
 public:
  virtual ~FormationFunction() = default;
  /// Targets of agents 1..11 (index unum-1).
  virtual Targets targets(const FormationFeatures& f) const = 0;
  /// Target of agent `unum` (1..11); computes only what that agent depends on where the function can.
  virtual Vector2D target(int unum, const FormationFeatures& f) const { return targets(f)[unum - 1]; }
  /// Data columns besides ball_x/ball_y that `FormationFeatures::extra` must carry, in order.
  virtual const std::vector<std::string>& extra_features() const = 0;
  /// Short name for reports ("nets", "delaunay").
  virtual std::string kind() const = 0;
};

}  // namespace fs::learn
