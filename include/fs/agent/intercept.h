#pragma once
/// @file
/// Ball interception estimates (librcsc's InterceptTable, much simplified): the ball is predicted with
/// ball_decay and no noise (rcssserver object.cpp: pos += vel, vel *= decay); a player reaches a point after
/// the turns it needs plus the dashes of a full-power run from its current speed. The earliest cycle at which the
/// player's reach is within the kickable area wins.

#include <optional>

#include "fs/common/vector2d.h"
#include "fs/world/percepts.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Ball position after `cycles` steps from (pos, vel) with decay `decay` and no noise.
Vector2D predict_ball(Vector2D pos, Vector2D vel, double decay, int cycles);

/// What a player needs to get somewhere: type parameters plus its state.
struct RunnerState {
  Vector2D pos;
  Vector2D vel;
  std::optional<double> body;   ///< deg; unknown -> one turn is assumed whenever the direction is off
  double effort = 1.0;
};

/// Cycles a runner needs to bring `target` within `tolerance` metres (turns + dashes), from physics of type `t`.
int cycles_to_reach(const RunnerState& r, Vector2D target, double tolerance, const world::PlayerTypeParams& t,
                    double max_dash_power = 100.0);

struct InterceptResult {
  int cycle = 0;        ///< cycles from now until the runner can kick the ball
  Vector2D point;       ///< where the ball is then (own frame)
  bool reachable = true;  ///< false when no cycle within the horizon works (then `point` = ball at the horizon)
};

struct InterceptOptions {
  int horizon = 60;            ///< cycles searched
  double control_margin = 0.15;  ///< subtracted from the kickable radius to absorb estimate noise (m)
};

/// Earliest interception of a ball at (pos, vel) by `runner` of type `t`.
InterceptResult intercept(const RunnerState& runner, Vector2D ball_pos, Vector2D ball_vel,
                          const rcss::ServerParam& sp, const world::PlayerTypeParams& t,
                          const InterceptOptions& options = {});

/// The runner state of ourselves from the world model.
RunnerState self_runner(const world::WorldModel& wm);

}  // namespace fs::agent
