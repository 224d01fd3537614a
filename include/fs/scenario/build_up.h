#pragma once
/// @file
/// Build-up under pressure on the in-process engine (fs_sim, rcssserver 19 physics and referee): the situation
/// most goals against helios-base start from (in 20 full matches, 60 % of its goals followed a ball it won in
/// our third). One of our defenders has the ball in our third; our goalie and 7 field players are fs_agent
/// players (Decision on the static formation, perceiving through their own see/sense_body, seeing_player.h);
/// 5 scripted opponents (scripted_attack.h) stand 4..15 m from the ball on its upfield side, the nearest
/// presses the ball and, once they win it, they attack our goal. A trial ends when the ball first crosses
/// x = -17.5 (out of our third) without an opponent's touch in our third (escaped), when an opponent touches it
/// in our third (lost; the attack then runs on for up to `attack_cycles` to see whether it scores), when play
/// stops (out), or after `cycles`.

#include <cstdint>
#include <string>

#include "fs/agent/decision.h"
#include "fs/common/result.h"

namespace fs::scenario {

struct BuildUpOptions {
  std::uint64_t seed = 1;
  int trials = 200;
  int cycles = 60;          ///< longest build-up (cycles)
  int attack_cycles = 60;   ///< after a loss, cycles the opponents' attack may take to score
  int opponents = 5;        ///< scripted (1..10)
  agent::DecisionOptions decision;  ///< our players' decision options (the goalie also sets goalie = true)
};

struct BuildUpResult {
  int trials = 0;
  int escaped = 0;        ///< the ball out of our third, no opponent touch in it
  int lost = 0;           ///< an opponent touched the ball in our third...
  int lost_at_feet = 0;   ///< ...of which with the ball within 2 m of one of our players the cycle before (a
                          ///< tackle or a contest at the ball), the rest in flight (a pass or clearance cut out)
  int out = 0;            ///< play stopped first (kick-in, corner, ...)
  int undecided = 0;      ///< none of these within `cycles`
  int goals_after_loss = 0;
  double mean_cycles_to_escape = 0.0;
  double share(int n) const { return trials > 0 ? static_cast<double>(n) / trials : 0.0; }
  std::string summary() const;
};

/// Runs the trials (each on a fresh engine seeded from `seed`). Errors: engine set-up, opponents not in 1..10.
Result<BuildUpResult> run_build_up(const BuildUpOptions& options);

}  // namespace fs::scenario
