#pragma once
/// @file
/// Goalie shot scenarios on the in-process engine (fs_sim, rcssserver 19 physics and referee): our goalie is
/// an fs_agent player perceiving through its own see/sense_body (seeing_player.h); an opponent holds the ball
/// still at a random point 10..30 m from our goal for `settle_cycles` (the goalie takes position), then the ball
/// is shot at 2.0..3.0 m/cycle toward a random point of the goal mouth (posts +-0.3 m inside). A shot is saved
/// when it does not end in our goal: caught, cleared, deflected wide or stopped.
///
/// `after_pass`: the shots seen against helios-base (6..16 m from goal, the ball arriving by a pass a cycle
/// before). The ball is held at a pass origin 8..18 m from the shot point while the goalie settles, passed to the
/// shot point in 5..9 cycles, and shot one cycle after it arrives, at 2.3..3.0 m/cycle, toward the point of the
/// goal mouth (9 candidates, posts 0.4 m inside) whose path passes farthest from the goalie (its true position
/// at the shot): a shooter who picks the open corner, as helios-base's shoot generator does.

#include <cstdint>

#include "fs/agent/decision.h"
#include "fs/common/result.h"

namespace fs::scenario {

/// How the after-pass shooter picks its point of the goal mouth, from the goalie's true state at the shot.
enum class ShotAim {
  OpenCorner,  ///< the path that passes farthest from the goalie's position
  Reach,       ///< the point the goalie is latest for by agent/keeper_reach (body, velocity, dash model), as
               ///< helios-base's shoot generator aims where the goalie cannot get
};

struct GoalieShotOptions {
  std::uint64_t seed = 1;
  int shots = 200;           ///< number of shots (each on a fresh engine)
  int settle_cycles = 20;    ///< cycles the ball is held before the shot (goalie positioning)
  int max_cycles = 60;       ///< cycles after the shot before it is judged
  bool after_pass = false;   ///< the match-like shots above instead of settled ones from 10..30 m
  ShotAim aim = ShotAim::Reach;  ///< after_pass only
  agent::GoalieOptions goalie;  ///< goalie.legacy = the previous goalie
};

struct GoalieShotResult {
  int shots = 0;
  int goals = 0;
  int caught = 0;       ///< the goalie holds the ball (our free kick)
  int back_passes = 0;  ///< must stay 0: nobody of ours kicked before
  int discarded = 0;    ///< after a pass: trials drawn again because the goalie caught the held ball
  double saved_share() const { return shots > 0 ? 1.0 - static_cast<double>(goals) / shots : 0.0; }
};

/// Runs the shots. The after-pass shots play without offside: the goalie is our only defender, so the receiver
/// would always be offside, where in matches our back line keeps him onside. Errors: engine set-up errors.
Result<GoalieShotResult> run_goalie_shots(const GoalieShotOptions& options);

/// Back passes: our defender 4 (scripted on the engine's truth) stands 12..25 m in front of our goal with the
/// ball and kicks it back toward the goalie at 1.2..2.2 m/cycle; the goalie (see-based fs_agent) acts for 40
/// cycles. Counts the referee's back_pass_l calls (a catch or a failed catch after a teammate's kick) and the
/// goals (own goals through the goalie). `options.shots` = number of passes, `options.goalie` as above.
Result<GoalieShotResult> run_back_passes(const GoalieShotOptions& options);

}  // namespace fs::scenario
