#include "fs/assign/marking_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fs::assign {

Status MarkingMetricOptions::validate() const {
  if (auto s = geometry.validate(); !s.ok()) return s;
  if (!(mark_radius > 0.0) || !std::isfinite(mark_radius))
    return Error{"MarkingMetricOptions.mark_radius = " + std::to_string(mark_radius) +
                 ": must be finite and > 0"};
  if (!(danger_threshold >= 0.0 && danger_threshold <= 1.0))
    return Error{"MarkingMetricOptions.danger_threshold = " + std::to_string(danger_threshold) +
                 ": must be in [0, 1]"};
  return ok_status();
}

int marker_count(const MarkingFrame& frame, int opponent, const MarkingMetricOptions& o) {
  const Vector2D p = marking_point(frame.opponents[opponent], o.geometry);
  int count = 0;
  for (const Vector2D& ours : frame.ours)
    if (ours.dist(p) <= o.mark_radius) ++count;
  return count;
}

int most_dangerous_opponent(const MarkingFrame& frame, const MarkingMetricOptions& o) {
  int best = -1;
  double best_danger = -1.0;
  for (int j = 0; j < static_cast<int>(frame.opponents.size()); ++j) {
    const double d = danger_priority(frame.opponents[j], o.geometry);
    if (d > best_danger) {
      best_danger = d;
      best = j;
    }
  }
  return best;
}

std::vector<int> unmarked_dangerous_per_cycle(const std::vector<MarkingFrame>& frames,
                                              const MarkingMetricOptions& o) {
  std::vector<int> out;
  out.reserve(frames.size());
  for (const auto& f : frames) {
    int count = 0;
    for (int j = 0; j < static_cast<int>(f.opponents.size()); ++j)
      if (danger_priority(f.opponents[j], o.geometry) >= o.danger_threshold && marker_count(f, j, o) == 0)
        ++count;
    out.push_back(count);
  }
  return out;
}

std::vector<int> double_marked_per_cycle(const std::vector<MarkingFrame>& frames,
                                         const MarkingMetricOptions& o) {
  std::vector<int> out;
  out.reserve(frames.size());
  for (const auto& f : frames) {
    int count = 0;
    for (int j = 0; j < static_cast<int>(f.opponents.size()); ++j)
      if (marker_count(f, j, o) >= 2) ++count;
    out.push_back(count);
  }
  return out;
}

int time_to_mark_most_dangerous(const std::vector<MarkingFrame>& frames, const MarkingMetricOptions& o) {
  for (int t = 0; t < static_cast<int>(frames.size()); ++t) {
    const int j = most_dangerous_opponent(frames[t], o);
    if (j >= 0 && marker_count(frames[t], j, o) > 0) return t;
  }
  return static_cast<int>(frames.size());
}

MarkingMetrics compute_marking_metrics(const std::vector<MarkingFrame>& frames,
                                       const MarkingMetricOptions& o) {
  MarkingMetrics m;
  m.cycles = static_cast<int>(frames.size());
  m.time_to_mark_most_dangerous = time_to_mark_most_dangerous(frames, o);
  if (frames.empty()) return m;
  const auto unmarked = unmarked_dangerous_per_cycle(frames, o);
  const auto doubled = double_marked_per_cycle(frames, o);
  int all_marked = 0;
  bool last_all = false;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    m.mean_unmarked_dangerous += unmarked[t];
    m.mean_double_marked += doubled[t];
    // "All marked" = as many opponents marked as our players can cover.
    int marked = 0;
    for (int j = 0; j < static_cast<int>(frames[t].opponents.size()); ++j)
      marked += marker_count(frames[t], j, o) > 0;
    const bool all = marked >= static_cast<int>(std::min(frames[t].ours.size(), frames[t].opponents.size()));
    all_marked += all ? 1 : 0;
    last_all = all;
  }
  m.mean_unmarked_dangerous /= m.cycles;
  m.mean_double_marked /= m.cycles;
  m.all_marked_fraction = static_cast<double>(all_marked) / m.cycles;
  m.all_marked_at_end = last_all;
  return m;
}

}  // namespace fs::assign
