#pragma once
/// @file
/// The paper's moving-ball experiments and their measures:
///  - fig7   (Fig. 7): a kicked ball (velocity decay 0.94 per cycle, rcssserver's ball_decay), agents step
///    toward their formation targets at most 0.5 m/cycle, the agent closest to the ball runs at it at
///    0.5 m/cycle; four formations (schemes ball, ball_teammates, modular, modular_direct) trained on the same
///    data; a field picture of the traces each (one kick), and numbers over ten kicks: vacant space in defence,
///    cover of the ball-goal line, instability, line spread, distance to the taught shape (coordination);
///  - smooth (Fig. 10): random ball start and velocity, 100 runs, change of movement angle and distance per
///    cycle, without and with ball noise.
/// Features of the schemes that read teammates (`pN`) are the agents' *current* positions (iterated), the
/// modular scheme computes its leaders' estimates itself.

#include <array>
#include <vector>

#include "fs/common/vector2d.h"
#include "fs/eval/experiment_setup.h"
#include "fs/learn/formation_function.h"

namespace fs::eval {

using Positions = std::array<Vector2D, learn::kNumAgents>;

/// Kinematics of one scenario run.
struct MotionOptions {
  double ball_decay = 0.94;     ///< ball velocity factor per cycle (rcssserver ball_decay)
  double max_step_m = 0.5;      ///< agent speed limit, m/cycle
  int cycles = 100;             ///< cycles simulated
  bool chaser = true;           ///< the agent closest to the ball runs at it
  double ball_noise_m = 0.0;    ///< std of Gaussian noise on the ball the formation sees, m
  std::uint64_t noise_seed = 1; ///< seed of that noise
};

/// The frames of one run: ball and agents per cycle (cycle 0 = start, agents on their targets).
struct MotionTrace {
  std::vector<Vector2D> ball;
  std::vector<Positions> agents;
  std::vector<int> chaser;  ///< unum of the chasing agent per cycle (0 = none)
};

/// Runs the scenario: ball from `ball0` with velocity `vel0` (m/cycle), agents from `start`.
MotionTrace simulate(const learn::FormationFunction& f, Vector2D ball0, Vector2D vel0, const Positions& start,
                     const MotionOptions& o);
/// Positions where the formation is at rest for a ball at `ball`: `guess` iterated through the function
/// `iterations` times (teammate features read the previous iterate).
Positions settle(const learn::FormationFunction& f, Vector2D ball, Positions guess, int iterations = 20);

/// Radius of the largest circle centred in our half (x in [-52.5, 0], |y| <= 34) that contains none of
/// `points`, with the field boundary counted as occupied (grid search, `step_m` resolution), metres.
double largest_empty_circle(const std::vector<Vector2D>& points, double step_m = 1.0);
/// Distance from `p` to the segment a-b.
double distance_to_segment(Vector2D p, Vector2D a, Vector2D b);
/// Direction reversals of one agent's path: consecutive moves (each longer than `min_move_m`) whose
/// directions differ by more than 90 degrees.
int direction_reversals(const std::vector<Vector2D>& path, double min_move_m = 0.05);
/// Changes of movement angle (degrees, 0..180) between consecutive moves longer than `min_move_m`, and the
/// distances moved per cycle, of one path (appended).
void movement_stats(const std::vector<Vector2D>& path, double min_move_m, std::vector<double>& angle_changes_deg,
                    std::vector<double>& distances_m);

Result<ExperimentReport> run_fig7(const EvalOptions& o, const ExperimentData& d);
Result<ExperimentReport> run_smooth(const EvalOptions& o, const ExperimentData& d);

}  // namespace fs::eval
