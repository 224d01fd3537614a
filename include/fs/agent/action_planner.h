#pragma once
/// @file
/// What to do with a kickable ball (the idea of helios-base's pass/dribble/shoot generators, one step deep, own
/// design): candidate passes (to the receiver, to leading points around him, through balls ahead of him),
/// short dribbles (kick ahead and run after it) and shots along the goal line. Each is checked against every
/// known opponent: the ball's travel cycles to each point of its path against the opponent's reach there
/// (turn + full-power dashes, his observation delay, his position age; their goalie with his catch area
/// inside his penalty area). Safe candidates are scored by a field evaluator (ball x and closeness to their
/// goal); shots that beat every opponent win outright. Bounded work per cycle, no allocation.

#include "fs/agent/intercept_table.h"
#include "fs/world/world_model.h"

namespace fs::agent {

enum class ActionKind { None, Shoot, Pass, Dribble, Hold, Clear };
const char* to_string(ActionKind k);

struct ActionPlannerOptions {
  int max_candidates = 250;        ///< candidates evaluated per cycle (each against every opponent)
  double pass_min_dist = 3.0;      ///< m
  double pass_max_dist = 38.0;     ///< m
  int mate_max_age = 8;            ///< receivers seen longer ago are skipped (cycles)
  int opp_max_age = 15;            ///< opponents seen longer ago are ignored (cycles)
  int opp_react_delay = 1;         ///< cycles an opponent needs to notice a kick (observation delay)
  int safety_margin = 1;           ///< the opponent must need at least this many cycles more than the ball
  double own_third_x = -17.5;      ///< passes from behind this x (our third)...
  int own_third_extra_margin = 1;  ///< ...need this many cycles more margin
  double shoot_max_dist = 28.0;    ///< shots are tried from closer than this to the goal centre (m)
  double close_shot_dist = 20.0;   ///< closer than this, the best shot is taken with a margin of only...
  int close_shot_margin = 0;       ///< ...this many cycles over the fastest opponent (goalie included)
  double hold_opp_dist = 4.0;      ///< holding is only considered with no opponent this close (m)
  double clear_opp_dist = 3.0;     ///< nothing safe and an opponent this close: clear forward hard (m)
};

struct PlannedAction {
  ActionKind kind = ActionKind::None;
  Vector2D target;          ///< where the ball goes (own frame)
  double first_speed = 0.0; ///< release speed (m/cycle)
  double min_speed = 0.0;   ///< acceptable release speed for the kick (m/cycle)
  int receiver = 0;         ///< pass receiver unum
  int ball_steps = 0;       ///< ball travel cycles to `target`
  int opp_margin = 0;       ///< fastest opponent's cycles minus the ball's, over the path (>= safety margin)
  double value = -1e9;      ///< field evaluation
};

/// Field evaluator: ball x plus closeness to their goal (helios-base's sample evaluator in spirit).
double field_value(Vector2D p);

/// Cycles the ball needs from `speed` to cover `dist` with ball_decay (1000 when it stops before).
int ball_cycles_for(double dist, double speed, double decay);

/// Release speed that lets the ball cover `dist` and arrive at `end_speed` (capped at ball_speed_max).
double first_speed_for_dist(const rcss::ServerParam& sp, double dist, double end_speed);

class ActionPlanner {
 public:
  explicit ActionPlanner(ActionPlannerOptions options = {}) : options_(options) { dashes_.build({}); }

  /// The best action for a kickable ball (kind None when the ball is not kickable or unknown).
  PlannedAction plan(const world::WorldModel& wm);
  /// Candidates evaluated in the last plan().
  int evaluated() const { return evaluated_; }

  /// The fastest opponent's cycles minus the ball's along the straight path from `from` (release speed
  /// `speed`, `kick_delay` extra cycles before the release) up to `steps` cycles; large when nobody gets there.
  int opponent_margin(const world::WorldModel& wm, Vector2D from, Vector2D dir_unit, double speed, int steps,
                      int kick_delay) const;

 private:
  ActionPlannerOptions options_;
  DashDistanceTable dashes_;
  int evaluated_ = 0;
};

}  // namespace fs::agent
