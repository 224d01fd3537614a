#pragma once
/// @file
/// What the world model believes about one player, the ball and the agent itself (librcsc's PlayerObject,
/// BallObject, SelfObject), in the world model's own frame (our goal at x = -52.5). Unknowns are nullopt;
/// `pos_count` is the number of cycles since the value was last observed (0 = seen this cycle).

#include <optional>

#include "fs/common/vector2d.h"

namespace fs::world {

struct PlayerObject {
  std::optional<int> unum;       ///< nullopt while the uniform number was never seen
  std::optional<bool> teammate;  ///< nullopt when the team name was not seen
  bool goalie = false;
  std::optional<Vector2D> pos;   ///< m, own frame
  Vector2D vel;                  ///< m/cycle, own frame (zero unless seen with motion)
  std::optional<double> body;    ///< global body direction in the own frame (deg)
  int pos_count = 1000;          ///< cycles since last seen
  double dist_from_self = 1e9;   ///< at the last update (m)

  bool known(int max_count) const { return pos && pos_count <= max_count; }
};

struct BallObject {
  std::optional<Vector2D> pos;   ///< m, own frame
  Vector2D vel;                  ///< m/cycle, own frame (after this cycle's decay)
  int pos_count = 1000;          ///< cycles since the position was observed
  int vel_count = 1000;          ///< cycles since the velocity was observed
  std::optional<Vector2D> seen_pos;  ///< last observed position (for velocity by differencing)
  int seen_pos_cycle = -1000;        ///< world cycle of `seen_pos`
};

struct SelfObject {
  std::optional<Vector2D> pos;   ///< m, own frame
  Vector2D vel;                  ///< m/cycle, own frame (after this cycle's decay)
  double body = 0.0;             ///< body direction in the own frame (deg)
  double neck = 0.0;             ///< head angle relative to the body (deg)
  int pos_count = 1000;          ///< cycles since localised from a see or fullstate
  double stamina = 8000.0;
  double effort = 1.0;
  double localization_rms_dir = 0.0;  ///< fit quality of the last localisation (deg)
  int tackle_expires = 0;

  double head() const { return body + neck; }
};

}  // namespace fs::world
