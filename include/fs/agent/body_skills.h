#pragma once
/// @file
/// Movement skills (librcsc Body_GoToPoint, Body_TurnToPoint, Neck_TurnToBall in spirit): each returns the
/// command for this cycle; none keeps state. Positions in the world model's own frame.

#include "fs/agent/body_command.h"
#include "fs/world/world_model.h"

namespace fs::agent {

struct GoToOptions {
  double dist_thr = 0.5;        ///< arrived when closer than this (m)
  double max_power = 100.0;     ///< dash power cap
  double side_dash_dist = 2.5;  ///< closer than this, side/back dashes (dash direction) replace turning (m)
  double angle_thr = 15.0;      ///< turn first when the target is further off the body direction (deg)
};

/// Turn + dash toward `target`; None when arrived.
BodyCommand go_to_point(const world::WorldModel& wm, Vector2D target, const GoToOptions& options = {});

/// Turn moment that makes the body face `target` (accounts for inertia at the current speed).
BodyCommand turn_to_point(const world::WorldModel& wm, Vector2D target);

/// Relative neck moment so that the head looks at `point` (within the neck range); nullopt when already there.
std::optional<double> neck_to_point(const world::WorldModel& wm, Vector2D point, double body_after_turn);

/// Dash power that does not overshoot: the accel needed to end the next step on the target line.
double dash_power_for(const world::WorldModel& wm, double dist_along, double max_power);

}  // namespace fs::agent
