#pragma once
/// @file
/// Marking scenarios on the in-process engine (fs_sim, headless, no UDP): random opponent attacks. Attackers
/// start in a random attacking shape (x in -30..0, facing our goal) and play a scripted attack (scripted_attack.h) toward our goal;
/// our goalie and defenders are fs_agent players (Decision + TeamAssignment, the code path fs_player runs, with
/// the given MarkWeights), each perceiving only through its own see/sense_body (seeing_player.h) under server
/// physics, stamina and dash limits. The attack runs until a goal, the ball leaving play (or caught), or
/// `cycles`; when one of ours wins the ball the attackers press to win it back. Frames of true positions feed
/// fs_assign's marking metrics.


#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "fs/assign/mark_weights.h"
#include "fs/assign/marking_metrics.h"
#include "fs/assign/marking_scenario.h"
#include "fs/common/result.h"

namespace fs::scenario {

/// One attack; all randomness (shape, engine noise, vision) comes from `seed`.
struct EngineMarkingScenario {
  std::uint64_t seed = 1;
  int defenders = 5;                ///< our field players (unums 2..defenders+1) besides the goalie (1..10)
  int attackers = 5;                ///< their players (1..10); one starts with the ball
  int cycles = 150;                 ///< longest attack (cycles, >= 1)
  double attacker_dash_power = 80;  ///< attackers' running power (0..100)
  double pass_probability = 0.05;   ///< per cycle on the ball (0..1)
  double defender_stamina = 8000;   ///< our field players' stamina at the start (0..stamina_max)

  Status validate() const;
};

/// `count` scenarios from `seed`: 4..6 defenders, defenders-1..defenders+1 attackers, attacker power 60..100,
/// pass probability 0.02..0.10, defender stamina 4000..8000 (some defenders start tired).
std::vector<EngineMarkingScenario> make_engine_marking_scenarios(int count, std::uint64_t seed);

struct EngineScenarioRun {
  assign::MarkingMetrics metrics;
  bool goal_conceded = false;
  int shots = 0;
  bool ball_won = false;          ///< one of ours kicked the ball (or the goalie caught it)
  int cycles = 0;                 ///< cycles the attack lasted
  int plan_cycles = 0;            ///< cycles in which at least one defender marks
  int plan_agreed = 0;            ///< ... of them, in which all our field players computed the same marks
  std::vector<assign::MarkingFrame> frames;  ///< with keep_frames
};

/// Runs one attack. `policy`: our players' marking (Assignment with `weights`, or GreedyNearest). Errors:
/// invalid scenario, weights or metric options.
Result<EngineScenarioRun> run_engine_marking_scenario(const EngineMarkingScenario& scenario,
                                                      assign::MarkingPolicy policy,
                                                      const assign::MarkWeights& weights,
                                                      const assign::MarkingMetricOptions& metric_options,
                                                      bool keep_frames = false);

/// Objective = the kinematic one (fs_assign MarkingObjectiveOptions: time to mark the most dangerous as a
/// fraction of the attack, unmarked dangerous per cycle, double marked per cycle) + goal_weight * goals per
/// attack.
struct EngineObjectiveOptions {
  assign::MarkingObjectiveOptions base;  ///< weights of the kinematic terms; base.threads = parallel scenarios
  double goal_weight = 1.0;              ///< per goal conceded (>= 0)
  /// Called after each finished scenario with (done, total) from the evaluating threads (may be empty).
  std::function<void(int, int)> progress;

  Status validate() const;
};

struct EngineMarkingEvaluation {
  double objective = 0.0;
  double mean_time_to_mark = 0.0;        ///< cycles
  double mean_unmarked_dangerous = 0.0;  ///< per cycle
  double mean_double_marked = 0.0;       ///< per cycle
  double all_marked_fraction = 0.0;      ///< of cycles
  double all_marked_at_end = 0.0;        ///< fraction of attacks
  double goals_per_attack = 0.0;
  double shots_per_attack = 0.0;
  double ball_won_fraction = 0.0;
  double mean_cycles = 0.0;
  double mark_agreement = 0.0;           ///< fraction of marking cycles in which all our players' plans agree
  int scenarios = 0;
};

/// Runs every scenario (parallel over scenarios with options.base.threads std::threads; the result does not
/// depend on the thread count) and combines them.
Result<EngineMarkingEvaluation> evaluate_engine(const assign::MarkWeights& weights,
                                                std::span<const EngineMarkingScenario> scenarios,
                                                const EngineObjectiveOptions& options,
                                                assign::MarkingPolicy policy = assign::MarkingPolicy::Assignment);

}  // namespace fs::scenario
