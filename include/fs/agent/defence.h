#pragma once
/// @file
/// Defence without the ball: how urgently a positioning run is needed (the dash power by role and situation,
/// through the stamina policy), and the point where a defender blocks the dribbler's predicted path. Facts from
/// helios-base / Cyrus2D (team-skills-facts.md section 5: "correct DF line" at full power, the dribble predicted at
/// ~0.7 m/cycle toward our goal); the design is this project's. Own frame.

#include <optional>

#include "fs/agent/stamina_policy.h"
#include "fs/world/world_model.h"

namespace fs::agent {

struct DefenceOptions {
  double hurry_ball_dist = 20.0;     ///< ball this close to a defender behind its target: hurry (m)
  double far_from_target = 8.0;      ///< a target this far away with the ball in our half: hurry (m)
  double dribble_speed = 0.7;        ///< predicted speed of an opponent dribbling toward our goal (m/cycle)
  int block_horizon = 30;            ///< cycles of the dribble path searched for a block point
  bool block = true;                 ///< send one defender onto the dribbler's path (my_block_target)
  double block_max_x = 0.0;          ///< only for a dribbler in our half (ball x below this, m)
  double block_max_dist = 30.0;      ///< defenders farther than this from the block point don't go (m)
};

/// The need of a positioning dash toward `target` (own frame) for this player: Hurry when it stands offside,
/// when the ball is in our half and it is on the wrong side of the ball (ball nearer our goal than the player)
/// within hurry_ball_dist, or when its target is far and the ball is in our half; Cruise otherwise; Recover
/// when the target is near and the ball far.
DashNeed positioning_need(const world::WorldModel& wm, Vector2D target, const DefenceOptions& options = {});

/// The opponent holding (or about to hold) the ball: unum, nullopt when none is within kickable + 0.3 m.
std::optional<int> ball_holder_opponent(const world::WorldModel& wm);

/// Where `runner` (own frame pos/vel/body) can first stand on the dribbler's predicted path (the ball carried at
/// dribble_speed toward our goal centre) no later than the dribbler; nullopt when no point within the horizon.
std::optional<Vector2D> block_point(const world::WorldModel& wm, Vector2D dribbler, Vector2D runner_pos,
                                    Vector2D runner_vel, std::optional<double> runner_body,
                                    const DefenceOptions& options = {});

/// If this player is the blocker, its block point: an opponent holds the ball in our half, and of the field
/// players other than the `chaser` (who presses the ball) this one is nearest to its own block point (every
/// teammate computes the same from its view: no messages). nullopt otherwise.
std::optional<Vector2D> my_block_target(const world::WorldModel& wm, int chaser, const DefenceOptions& options = {});

}  // namespace fs::agent
