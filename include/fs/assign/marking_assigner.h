#pragma once
/// @file
/// Marking (paper §6 "Mark"): each opponent gives a marking point, our players are matched to opponents by
/// maximum total weight of a linear function of features (`MarkWeights`). Coordinates: our team's frame in
/// the rcssserver global frame (metres); `MarkingGeometry::our_goal` says which goal we defend.

#include <optional>
#include <span>
#include <vector>

#include "fs/assign/hungarian_solver.h"
#include "fs/assign/mark_weights.h"
#include "fs/common/result.h"
#include "fs/common/vector2d.h"

namespace fs::assign {

/// Where marking points are and how dangerous an opponent is.
struct MarkingGeometry {
  Vector2D our_goal{-52.5, 0.0};  ///< centre of the goal we defend (m); (+52.5, 0) when defending right
  double mark_distance = 1.5;     ///< marking point distance from the opponent toward our goal (m, >= 0)
  double field_length = 105.0;    ///< for the danger's depth term (m, > 0)
  double half_width = 34.0;       ///< for the danger's centrality term (m, > 0)

  Status validate() const;
};

/// The marking point of an opponent: on the segment opponent -> our goal centre, `mark_distance` from the
/// opponent (the goal centre itself when the opponent is closer than that).
Vector2D marking_point(const Vector2D& opponent, const MarkingGeometry& g);

/// Danger priority in [0, 1]: depth * (0.5 + 0.5 * centrality), depth = 1 - |x - goal.x| / field_length
/// (1 on our goal line), centrality = 1 - |y - goal.y| / half_width (1 on the goal's axis), both clamped.
double danger_priority(const Vector2D& opponent, const MarkingGeometry& g);

/// The features of pairing one of ours with one opponent (metres; danger 0..1).
struct MarkFeatures {
  double agent_to_opponent = 0.0;  ///< our player -> the opponent's marking point
  double opponent_to_goal = 0.0;   ///< opponent -> our goal centre
  double opponent_to_ball = 0.0;   ///< opponent -> ball
  double danger = 0.0;             ///< `danger_priority(opponent)`
  double kept = 0.0;               ///< 1 when our player marked this opponent last cycle, else 0
};
MarkFeatures mark_features(const Vector2D& ours, const Vector2D& opponent, const Vector2D& ball,
                           const MarkingGeometry& g, bool kept = false);
/// The linear weight: dot(weights, features).
double mark_weight(const MarkFeatures& f, const MarkWeights& w);

/// Who marks whom. Indices refer to the input spans.
struct MarkingResult {
  std::vector<int> opponent_of_player;   ///< opponent marked by each of ours, -1 = free
  std::vector<int> player_of_opponent;   ///< marker of each opponent, -1 = unmarked
  std::vector<int> free_players;         ///< ours with no opponent (more of ours than opponents, or unknown)
  std::vector<Vector2D> marking_points;  ///< per opponent
  double total_weight = 0.0;
};

/// Solves marking every cycle with a reused workspace. With at most as many (known) players of ours as
/// opponents every one of ours marks someone and the weights choose which opponents; with more of ours,
/// every opponent is marked and the rest of ours stay free. Players of ours with unknown position stay free.
class MarkingAssigner {
 public:
  explicit MarkingAssigner(MarkingGeometry geometry = {});
  const MarkingGeometry& geometry() const { return geometry_; }

  /// `previous` (empty, or one entry per player of ours): the opponent each marked last cycle (-1 none),
  /// rewarded by `MarkWeights::keep`. Errors: invalid geometry or weights, a non-finite position, a
  /// `previous` of the wrong size.
  Status assign(std::span<const std::optional<Vector2D>> ours, std::span<const Vector2D> opponents,
                const Vector2D& ball, const MarkWeights& weights, MarkingResult& out,
                std::span<const int> previous = {});

 private:
  MarkingGeometry geometry_;
  HungarianSolver solver_;
  WeightMatrix w_;
  Assignment solution_;
  std::vector<int> known_;  // indices of ours with a position
};

/// Convenience wrapper with a fresh assigner.
Result<MarkingResult> assign_marking(std::span<const std::optional<Vector2D>> ours,
                                     std::span<const Vector2D> opponents, const Vector2D& ball,
                                     const MarkWeights& weights, const MarkingGeometry& geometry = {},
                                     std::span<const int> previous = {});

/// The opponent each of ours is visibly marking already: the one whose marking point is nearest to it and
/// within `radius` (m), else -1 (also for unknown positions). Every teammate can compute this from its own
/// view, so as a `previous` for `MarkingAssigner::assign` it keeps established marks without memory or
/// communication, and teammates agree on it up to noise.
void current_marks(std::span<const std::optional<Vector2D>> ours, std::span<const Vector2D> opponents,
                   const MarkingGeometry& geometry, double radius, std::vector<int>& out);

/// Baseline for comparison: every one of ours marks the opponent whose marking point is nearest to it,
/// independently (what a team without assignment does); opponents may be marked twice or not at all.
/// `player_of_opponent` holds the lowest-index marker.
Result<MarkingResult> greedy_nearest_marking(std::span<const std::optional<Vector2D>> ours,
                                             std::span<const Vector2D> opponents,
                                             const MarkingGeometry& geometry = {});

}  // namespace fs::assign
