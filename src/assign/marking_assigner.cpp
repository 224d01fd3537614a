#include "fs/assign/marking_assigner.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fs::assign {

namespace {
bool finite(const Vector2D& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

Status check_inputs(std::span<const std::optional<Vector2D>> ours, std::span<const Vector2D> opponents) {
  for (std::size_t i = 0; i < ours.size(); ++i)
    if (ours[i] && !finite(*ours[i]))
      return Error{"marking: position of our player " + std::to_string(i) + " is not finite"};
  for (std::size_t j = 0; j < opponents.size(); ++j)
    if (!finite(opponents[j]))
      return Error{"marking: position of opponent " + std::to_string(j) + " is not finite"};
  return ok_status();
}
}  // namespace

Status MarkingGeometry::validate() const {
  if (!finite(our_goal)) return Error{"MarkingGeometry.our_goal: must be finite"};
  if (!(mark_distance >= 0.0) || !std::isfinite(mark_distance))
    return Error{"MarkingGeometry.mark_distance = " + std::to_string(mark_distance) +
                 ": must be finite and >= 0"};
  if (!(field_length > 0.0) || !std::isfinite(field_length))
    return Error{"MarkingGeometry.field_length = " + std::to_string(field_length) +
                 ": must be finite and > 0"};
  if (!(half_width > 0.0) || !std::isfinite(half_width))
    return Error{"MarkingGeometry.half_width = " + std::to_string(half_width) + ": must be finite and > 0"};
  return ok_status();
}

Vector2D marking_point(const Vector2D& opponent, const MarkingGeometry& g) {
  const Vector2D to_goal = g.our_goal - opponent;
  const double d = to_goal.length();
  if (d <= g.mark_distance) return g.our_goal;
  return opponent + to_goal * (g.mark_distance / d);
}

double danger_priority(const Vector2D& opponent, const MarkingGeometry& g) {
  const double depth = std::clamp(1.0 - std::abs(opponent.x - g.our_goal.x) / g.field_length, 0.0, 1.0);
  const double centrality = std::clamp(1.0 - std::abs(opponent.y - g.our_goal.y) / g.half_width, 0.0, 1.0);
  return depth * (0.5 + 0.5 * centrality);
}

MarkFeatures mark_features(const Vector2D& ours, const Vector2D& opponent, const Vector2D& ball,
                           const MarkingGeometry& g, bool kept) {
  return {ours.dist(marking_point(opponent, g)), opponent.dist(g.our_goal), opponent.dist(ball),
          danger_priority(opponent, g), kept ? 1.0 : 0.0};
}

double mark_weight(const MarkFeatures& f, const MarkWeights& w) {
  return w.agent_to_opponent * f.agent_to_opponent + w.opponent_to_goal * f.opponent_to_goal +
         w.opponent_to_ball * f.opponent_to_ball + w.danger * f.danger + w.keep * f.kept;
}

MarkingAssigner::MarkingAssigner(MarkingGeometry geometry) : geometry_(geometry) {}

Status MarkingAssigner::assign(std::span<const std::optional<Vector2D>> ours,
                               std::span<const Vector2D> opponents, const Vector2D& ball,
                               const MarkWeights& weights, MarkingResult& out,
                               std::span<const int> previous) {
  if (auto s = geometry_.validate(); !s.ok()) return s;
  if (auto s = weights.validate(); !s.ok()) return s;
  if (auto s = check_inputs(ours, opponents); !s.ok()) return s;
  if (!finite(ball)) return Error{"marking: ball position is not finite"};
  if (!previous.empty() && previous.size() != ours.size())
    return Error{"marking: previous has " + std::to_string(previous.size()) + " entries for " +
                 std::to_string(ours.size()) + " players"};

  known_.clear();
  for (int i = 0; i < static_cast<int>(ours.size()); ++i)
    if (ours[i]) known_.push_back(i);
  const int n = static_cast<int>(known_.size());
  const int m = static_cast<int>(opponents.size());

  out.marking_points.resize(opponents.size());
  for (int j = 0; j < m; ++j) out.marking_points[j] = marking_point(opponents[j], geometry_);
  out.opponent_of_player.assign(ours.size(), -1);
  out.player_of_opponent.assign(opponents.size(), -1);
  out.free_players.clear();

  // Rows must not outnumber columns: transpose when we have more players than there are opponents.
  const bool transposed = n > m;
  w_.resize(transposed ? m : n, transposed ? n : m);
  for (int r = 0; r < n; ++r)
    for (int j = 0; j < m; ++j) {
      const bool kept = !previous.empty() && previous[known_[r]] == j;
      const double value =
          mark_weight(mark_features(*ours[known_[r]], opponents[j], ball, geometry_, kept), weights);
      if (transposed)
        w_(j, r) = value;
      else
        w_(r, j) = value;
    }
  if (auto s = solver_.solve(w_, solution_); !s.ok()) return s;
  out.total_weight = solution_.total_weight;
  for (int row = 0; row < w_.rows(); ++row) {
    const int col = solution_.position_of_agent[row];
    const int player = known_[transposed ? col : row];
    const int opponent = transposed ? row : col;
    out.opponent_of_player[player] = opponent;
    out.player_of_opponent[opponent] = player;
  }
  for (int i = 0; i < static_cast<int>(ours.size()); ++i)
    if (out.opponent_of_player[i] < 0) out.free_players.push_back(i);
  return ok_status();
}

Result<MarkingResult> assign_marking(std::span<const std::optional<Vector2D>> ours,
                                     std::span<const Vector2D> opponents, const Vector2D& ball,
                                     const MarkWeights& weights, const MarkingGeometry& geometry,
                                     std::span<const int> previous) {
  MarkingAssigner assigner(geometry);
  MarkingResult out;
  if (auto s = assigner.assign(ours, opponents, ball, weights, out, previous); !s.ok()) return s.error();
  return out;
}

void current_marks(std::span<const std::optional<Vector2D>> ours, std::span<const Vector2D> opponents,
                   const MarkingGeometry& g, double radius, std::vector<int>& out) {
  out.assign(ours.size(), -1);
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (!ours[i]) continue;
    double best = radius;
    for (std::size_t j = 0; j < opponents.size(); ++j) {
      const double d = ours[i]->dist(marking_point(opponents[j], g));
      if (d <= best) {
        best = d;
        out[i] = static_cast<int>(j);
      }
    }
  }
}

Result<MarkingResult> greedy_nearest_marking(std::span<const std::optional<Vector2D>> ours,
                                             std::span<const Vector2D> opponents, const MarkingGeometry& g) {
  if (auto s = g.validate(); !s.ok()) return s.error();
  if (auto s = check_inputs(ours, opponents); !s.ok()) return s.error();
  MarkingResult out;
  out.marking_points.resize(opponents.size());
  for (std::size_t j = 0; j < opponents.size(); ++j) out.marking_points[j] = marking_point(opponents[j], g);
  out.opponent_of_player.assign(ours.size(), -1);
  out.player_of_opponent.assign(opponents.size(), -1);
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (!ours[i] || opponents.empty()) {
      out.free_players.push_back(static_cast<int>(i));
      continue;
    }
    int best = 0;
    for (std::size_t j = 1; j < opponents.size(); ++j)
      if (ours[i]->dist(out.marking_points[j]) < ours[i]->dist(out.marking_points[best]))
        best = static_cast<int>(j);
    out.opponent_of_player[i] = best;
    if (out.player_of_opponent[best] < 0) out.player_of_opponent[best] = static_cast<int>(i);
    out.total_weight -= ours[i]->dist(out.marking_points[best]);
  }
  return out;
}

}  // namespace fs::assign
