#pragma once
/// @file
/// How far a goalie gets against a shot. The v19 dash model (any dash direction, at the rate of
/// rcssserver's player.cpp dash(): 1 forward, side_dash_rate sideways, back_dash_rate backward) with the
/// player's decay, from a body state; and, for a shot from a point toward a point of the goal mouth, by how
/// many cycles the goalie is early (positive) or late (negative) at the best point of the ball's path.
///
/// The goalie positions itself where its worst shot is least late; the goalie scenario's shooter aims where
/// it is most late, as helios-base's shoot generator aims where the goalie cannot get.

#include "fs/common/vector2d.h"
#include "fs/rcss/server_param.h"
#include "fs/world/percepts.h"

namespace fs::agent {

/// A goalie's state for the reach model (own frame).
struct KeeperBody {
  Vector2D pos;
  Vector2D vel;
  double body = 0.0;  ///< deg
  double effort = 1.0;
};

/// Rate of a dash in direction `dir` (deg relative to the body), rcssserver 19.
double dash_dir_rate(const rcss::ServerParam& sp, double dir);

/// Best progress per unit of dash power toward `rel` (deg relative to the body): the dash direction (5 deg
/// steps) maximising dash_dir_rate(d) cos(rel - d), written to `dir_out` when given.
double best_dash_efficiency(const rcss::ServerParam& sp, double rel, double* dir_out = nullptr);

/// Distance covered along a line in `n` dashes of acceleration `accel` from speed `v0` along it.
double dash_cover(int n, double accel, double v0, const world::PlayerTypeParams& type);

/// Cycles until the goalie has `p` within `reach` m: dashes in the best direction without turning, or one turn
/// and forward dashes, whichever is sooner (1000 beyond `max_cycles`).
int keeper_reach_cycles(const KeeperBody& k, Vector2D p, double reach, const rcss::ServerParam& sp,
                        const world::PlayerTypeParams& type, int max_cycles = 60);

struct ShotReach {
  int margin = -1000;  ///< cycles to spare at the best point of the path (< 0: late everywhere)
  Vector2D point;      ///< that point
};

/// The ball kicked from `from` toward `aim` at `speed` m/cycle; the goalie starts dashing `reaction` cycles
/// after the kick (it sees the shot a cycle later). Points past the goal line, and the path's points after 20
/// cycles, do not count; the margin is at least -20.
ShotReach shot_reach(const KeeperBody& k, Vector2D from, Vector2D aim, double speed, int reaction, double reach,
                     const rcss::ServerParam& sp, const world::PlayerTypeParams& type);

struct WorstShot {
  Vector2D aim;
  ShotReach reach;
};

/// Over `targets` points of the goal mouth (posts `post_margin` m inside): the one the goalie is latest for.
WorstShot worst_shot(const KeeperBody& k, Vector2D from, double speed, int reaction, double reach,
                     const rcss::ServerParam& sp, const world::PlayerTypeParams& type, int targets = 9,
                     double post_margin = 0.4);

}  // namespace fs::agent
