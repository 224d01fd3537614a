#pragma once
/// @file
/// Engine scenarios for the ball skills (fs_agent's InterceptTable and smart kick) on fs_sim with its noise
/// (ball_rand, player_rand, kick_rand): random ball and player states, the skill run cycle by cycle on a world
/// model fed with the engine's truth (fullstate), and what really happened. The figures of
/// docs/modules/agent.md come from `fs_skills` (src/apps/fs_skills.cpp), which prints these; the tests call the
/// same functions with few trials.

#include <cstdint>
#include <string>

#include "fs/sim/engine.h"
#include "fs/world/world_model.h"

namespace fs::scenario {

/// Feeds the engine's truth for (side, unum) into `wm` as one cycle: a sense_body built from the player's
/// state, then a fullstate (play mode, ball, all players).
void sync_world_from_engine(world::WorldModel& wm, const sim::Engine& engine, sim::Side side, int unum);

/// A world model for (side, unum) of `engine` with its server parameters, initialised for play on.
world::WorldModel make_engine_world(const sim::Engine& engine, sim::Side side, int unum, bool goalie = false);

struct InterceptFigures {
  int trials = 0;          ///< scenarios with a reachable ball (predicted step within the path)
  int skipped = 0;         ///< scenarios where the ball was kickable at once, unreachable, or left the pitch
  int exact = 0;           ///< actual first kickable cycle == predicted self step at the start
  int within_one = 0;      ///< |actual - predicted| <= 1
  int later = 0;           ///< actual > predicted + 1
  int earlier = 0;         ///< actual < predicted - 1
  double mean_abs_error = 0.0;  ///< cycles
  int short_trials = 0;    ///< trials with a predicted step <= 10 (the chases that decide duels)
  int short_exact = 0;
  int short_within_one = 0;
  int mid_trials = 0;      ///< predicted step 11..20
  int mid_exact = 0;
  int mid_within_one = 0;
  std::string summary() const;
};

/// `trials` random scenarios: player anywhere in the middle of the pitch with a random body, speed 0..0.6
/// m/cycle; ball 2..25 m away, speed 0..2.7 m/cycle in any direction. The player follows InterceptTable's
/// plan (its first command, recomputed every cycle) until the ball is kickable (at most 60 cycles).
InterceptFigures run_intercept_scenarios(int trials, std::uint64_t seed);

struct KickFigures {
  int trials = 0;
  double mean_speed = 0.0;       ///< release speed (m/cycle, before the step's decay)
  double share_speed_2_9 = 0.0;  ///< share of releases >= 2.9 m/cycle
  double mean_dir_error = 0.0;   ///< |release direction - wanted| (deg)
  double mean_kicks = 0.0;       ///< touches until the release
  int lost = 0;                  ///< the opponent got the ball (kickable) before or right after the release
  std::string summary() const;
};

/// `trials` random ball states in the kickable area (ball speed 0..1 m/cycle), our body random, one opponent
/// 2..5 m away running at the ball; asked for 3.0 m/cycle in a random direction. `smart`: plan_smart_kick
/// (up to 3 touches, re-planned every cycle); otherwise the one-kick baseline (the fastest one kick along the
/// wanted direction).
KickFigures run_kick_scenarios(int trials, std::uint64_t seed, bool smart);

struct PlannerFigures {
  int trials = 0;
  double mean_us = 0.0;          ///< wall time of one ActionPlanner::plan (microseconds)
  double max_us = 0.0;
  double mean_evaluated = 0.0;   ///< candidates per plan
  int shoot = 0, pass = 0, dribble = 0, hold = 0, clear = 0;  ///< chosen kinds
  std::string summary() const;
};

/// `trials` random 11 vs 11 states (all players seen) with the ball kickable by our player 7: the cost of one
/// plan and what it chose.
PlannerFigures run_planner_scenarios(int trials, std::uint64_t seed);

}  // namespace fs::scenario
