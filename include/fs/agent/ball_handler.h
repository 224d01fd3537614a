#pragma once
/// @file
/// What to do with the ball when it is kickable: shoot (aim at the goal corner away from the goalie), pass to
/// the best teammate (open, forward), dribble, or clear. Stateless; positions in the own frame.

#include <optional>

#include "fs/agent/kick_planner.h"
#include "fs/world/world_model.h"

namespace fs::agent {

struct PassCandidate {
  int unum = 0;
  Vector2D target;     ///< receive point (own frame)
  double score = 0.0;  ///< higher is better
};

struct BallHandlerOptions {
  double shoot_dist = 30.0;       ///< shoot when the goal centre is closer than this (m)
  double pass_min_dist = 4.0;     ///< m
  double pass_max_dist = 32.0;    ///< m
  double pass_end_speed = 0.9;    ///< ball speed at the receiver (m/cycle)
  int teammate_max_age = 15;      ///< ignore teammates not seen for longer (cycles)
  double pressure_dist = 4.0;     ///< an opponent closer than this means: get rid of the ball (m)
  double dribble_speed = 0.75;    ///< first ball speed of a dribble kick (m/cycle)
};

/// The goal corner to shoot at: y = +-(goal_width/2 - 0.8) on the side farther from the opponent goalie (or
/// the nearest opponent to the goal when no goalie is known).
Vector2D shoot_target(const world::WorldModel& wm);

/// The best pass; nullopt when no teammate is open.
std::optional<PassCandidate> best_pass(const world::WorldModel& wm, const BallHandlerOptions& options = {},
                                       bool allow_backward = false);

/// Distance of the nearest known opponent to `p` (1e9 when none).
double nearest_opponent_dist(const world::WorldModel& wm, Vector2D p, int max_age = 10);

/// The kick for this cycle when the ball is kickable in play_on (or a set play when `set_play`).
BodyCommand handle_ball(const world::WorldModel& wm, bool set_play, const BallHandlerOptions& options = {});

}  // namespace fs::agent
