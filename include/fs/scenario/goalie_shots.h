#pragma once
/// @file
/// Goalie shot scenarios on the in-process engine (fs_sim, rcssserver 19 physics and referee): our goalie is
/// an fs_agent player perceiving through its own see/sense_body (seeing_player.h); an opponent holds the ball
/// still at a random point 10..30 m from our goal for `settle_cycles` (the goalie takes position), then the ball
/// is shot at 2.0..3.0 m/cycle toward a random point of the goal mouth (posts +-0.3 m inside). A shot is saved
/// when it does not end in our goal: caught, cleared, deflected wide or stopped.

#include <cstdint>

#include "fs/agent/decision.h"
#include "fs/common/result.h"

namespace fs::scenario {

struct GoalieShotOptions {
  std::uint64_t seed = 1;
  int shots = 200;           ///< number of shots (each on a fresh engine)
  int settle_cycles = 20;    ///< cycles the ball is held before the shot (goalie positioning)
  int max_cycles = 60;       ///< cycles after the shot before it is judged
  agent::GoalieOptions goalie;  ///< goalie.legacy = the previous goalie
};

struct GoalieShotResult {
  int shots = 0;
  int goals = 0;
  int caught = 0;       ///< the goalie holds the ball (our free kick)
  int back_passes = 0;  ///< must stay 0: nobody of ours kicked before
  double saved_share() const { return shots > 0 ? 1.0 - static_cast<double>(goals) / shots : 0.0; }
};

/// Runs the shots. Errors: engine set-up errors.
Result<GoalieShotResult> run_goalie_shots(const GoalieShotOptions& options);

}  // namespace fs::scenario
