#pragma once
/// @file
/// Fixed field geometry of rcssserver 19 (src/field.cpp, src/serverparam.h): pitch, goals, areas, the 55 landmarks
/// a player can see (flags and goals) and the 4 lines. Global frame: metres, origin at the centre spot, +x toward
/// the right goal, +y toward the bottom touch line ("b" flags); flag names are absolute, not team-relative.

#include <array>
#include <optional>
#include <string_view>

#include "fs/common/vector2d.h"

namespace fs::rcss {

inline constexpr double kPitchLength = 105.0;       ///< goal line to goal line, m
inline constexpr double kPitchWidth = 68.0;         ///< touch line to touch line, m
inline constexpr double kPitchHalfLength = 52.5;    ///< m
inline constexpr double kPitchHalfWidth = 34.0;     ///< m
inline constexpr double kPitchMargin = 5.0;         ///< distance of the outer flags from the lines, m
inline constexpr double kCenterCircleRadius = 9.15; ///< m
inline constexpr double kPenaltyAreaLength = 16.5;  ///< depth from the goal line, m
inline constexpr double kPenaltyAreaWidth = 40.32;  ///< m (so |y| <= 20.16)
inline constexpr double kGoalAreaLength = 5.5;      ///< m
inline constexpr double kGoalAreaWidth = 18.32;     ///< m (so |y| <= 9.16)
inline constexpr double kGoalWidth = 14.02;         ///< default server::goal_width, m (posts at y = +-7.01)
inline constexpr double kGoalDepth = 2.44;          ///< m
inline constexpr double kGoalPostRadius = 0.06;     ///< m
inline constexpr double kPenaltySpotDist = 11.0;    ///< from the goal line, m
inline constexpr double kCornerArcRadius = 1.0;     ///< m

/// A named landmark: `name` is the text inside the parentheses of the see object, e.g. "f r t 10", "g l".
struct Landmark {
  std::string_view name;
  Vector2D pos;
};

/// The 55 landmarks (53 flags + 2 goals) in a fixed order; indices are stable API (used as ids in see messages).
extern const std::array<Landmark, 55> kLandmarks;

/// Index into kLandmarks of the landmark named `name` ("f c", "g r", ...; single spaces), or nullopt.
std::optional<int> landmark_index(std::string_view name);

/// The field lines as seen in `(l l)`, `(l r)`, `(l t)`, `(l b)`.
enum class LineId { Left, Right, Top, Bottom };
/// "l", "r", "t", "b".
std::string_view line_name(LineId id);
std::optional<LineId> line_from_string(std::string_view s);

/// True when `p` is inside the pitch (lines included).
inline bool in_pitch(const Vector2D& p) {
  return p.x >= -kPitchHalfLength && p.x <= kPitchHalfLength && p.y >= -kPitchHalfWidth && p.y <= kPitchHalfWidth;
}
/// True when `p` is inside the penalty area on `left` (true) or right side (lines included).
inline bool in_penalty_area(const Vector2D& p, bool left) {
  const double x = left ? -p.x : p.x;
  return x >= kPitchHalfLength - kPenaltyAreaLength && x <= kPitchHalfLength && p.y >= -kPenaltyAreaWidth / 2 &&
         p.y <= kPenaltyAreaWidth / 2;
}

}  // namespace fs::rcss
