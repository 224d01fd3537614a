#pragma once
/// @file
/// Marking quality over a run: pure functions of positions over time, so they apply to the kinematic
/// scenario runner here and to a full simulator later.

#include <vector>

#include "fs/assign/marking_assigner.h"
#include "fs/common/vector2d.h"

namespace fs::assign {

/// One cycle: true positions (m) of our markers, the opponents and the ball.
struct MarkingFrame {
  std::vector<Vector2D> ours;
  std::vector<Vector2D> opponents;
  Vector2D ball;
};

/// What counts as marked and as dangerous.
struct MarkingMetricOptions {
  MarkingGeometry geometry;  ///< marking points and danger priority
  double mark_radius =
      2.0;  ///< an opponent is marked when one of ours is within this of its marking point (m)
  double danger_threshold = 0.55;  ///< an opponent is dangerous when its danger priority is >= this (0..1)

  Status validate() const;
};

/// Number of our players within `mark_radius` of opponent j's marking point.
int marker_count(const MarkingFrame& frame, int opponent, const MarkingMetricOptions& o);
/// Index of the opponent with the highest danger priority (lowest index on ties); -1 when there is none.
int most_dangerous_opponent(const MarkingFrame& frame, const MarkingMetricOptions& o);
/// Per cycle: dangerous opponents with no marker.
std::vector<int> unmarked_dangerous_per_cycle(const std::vector<MarkingFrame>& frames,
                                              const MarkingMetricOptions& o);
/// Per cycle: opponents with two or more markers.
std::vector<int> double_marked_per_cycle(const std::vector<MarkingFrame>& frames,
                                         const MarkingMetricOptions& o);
/// First cycle at which the opponent that is most dangerous in that cycle is marked; frames.size() if never.
int time_to_mark_most_dangerous(const std::vector<MarkingFrame>& frames, const MarkingMetricOptions& o);

/// All metrics of one run.
struct MarkingMetrics {
  int cycles = 0;
  int time_to_mark_most_dangerous = 0;   ///< cycles; == cycles when never marked
  double mean_unmarked_dangerous = 0.0;  ///< per cycle
  double mean_double_marked = 0.0;       ///< per cycle
  /// Cycles in which all markable opponents were marked (min(ours, opponents) of them) / cycles.
  double all_marked_fraction = 0.0;
  bool all_marked_at_end = false;  ///< all markable opponents marked in the last cycle
};
MarkingMetrics compute_marking_metrics(const std::vector<MarkingFrame>& frames,
                                       const MarkingMetricOptions& o);

}  // namespace fs::assign
