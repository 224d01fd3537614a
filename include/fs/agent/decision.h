#pragma once
/// @file
/// The per-cycle decision (librcsc's actionImpl): play mode -> context -> formation targets; the teammate with
/// the earliest interception (by this player's own estimate for everybody) goes for the ball, the others go to
/// their targets (kept onside and on the pitch); kickable ball -> ball handler; set plays are restarted by the
/// nearest player within drop_ball_time; kick-off positions by `(move)`; the goalie catches.

#include <memory>
#include <optional>
#include <string>

#include "fs/agent/action_planner.h"
#include "fs/agent/attack_line.h"
#include "fs/agent/body_command.h"
#include "fs/agent/context_blend.h"
#include "fs/agent/context_source.h"
#include "fs/agent/defence.h"
#include "fs/agent/formation.h"
#include "fs/agent/goalie.h"
#include "fs/agent/intercept_table.h"
#include "fs/agent/stamina_policy.h"
#include "fs/agent/tackle.h"
#include "fs/agent/team_assignment.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// One row of the overlay trace (`--trace`): targets in rcssserver's global frame.
struct TraceRow {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  std::string context;
  Vector2D target;            ///< global
  std::optional<char> mark_side;
  std::optional<int> mark_unum;
  std::optional<int> leader;
  /// What the body did this cycle (`to_string(Intent)`): position/wait = on the way to or at the target,
  /// intercept/kick/catch = at the ball, move = kick-off (move), search = ball or self unknown.
  const char* intent = "none";

  static const char* header() {
    return "cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader,intent";
  }
  std::string to_csv() const;
};

struct DecisionOptions {
  int set_play_wait = 12;        ///< cycles the set-play kicker waits for teammates before kicking
  int set_play_max_wait = 45;    ///< kick at the latest this long after the mode started (< drop_ball_time 100)
  int kicker_cooldown = 80;      ///< after a set-play kick, leave the ball to others until one of them was at
                                 ///< the ball, at most this long (cycles)
  /// Positioning dash power from the stamina policy by role and situation (defence.h positioning_need);
  /// false = the fixed powers below (the previous behaviour).
  bool stamina_policy = true;
  StaminaPolicyOptions stamina;
  DefenceOptions defence;
  double positioning_power = 80.0;  ///< without stamina_policy: dash power when moving to a formation target
  double tired_stamina = 3200.0;    ///< without stamina_policy: below this stamina, positioning dashes are weak
  double tired_power = 35.0;
  /// The goalie (goalie.h); `goalie.legacy` = the previous two-line catch rule and field-player moves.
  GoalieOptions goalie;
  /// Tackle before chasing when tackle.h's choose_tackle says so (false: never tackle).
  bool tackles = true;
  TackleOptions tackle;
  /// In play on, a context switch does not make the targets jump: the difference between the targets used
  /// last cycle and the new context's is carried over and shrinks linearly to 0 in this many cycles (0 = off).
  int context_blend_cycles = 10;
  /// Dynamic position assignment and marking (`assignment = false`: each player keeps its unum's role).
  TeamAssignmentOptions team;
  /// Name of the context in which field players other than the chaser mark (needs mark weights).
  std::string mark_context = "mark";
  /// With an opponent this close to the ball, the with-ball kick uses one touch (no preparing kicks) (m).
  double pressed_dist = 2.5;
  /// The fastest teammate chases even when an opponent is 3+ cycles faster (he presses the holder). false =
  /// helios-base's full rule, which leaves such balls to defensive behaviours this team does not have yet.
  /// fs_player turns it on (`--chaser-presses on`, its default): against helios-base the team won the ball
  /// more often and conceded fewer goals with it (docs/modules/agent.md). Off by default here: with both teams
  /// pressing, the symmetric engine games of agent_sim_match_test stall in duels at the forwards.
  bool chaser_presses = false;
  /// In the attack context the most advanced roles stand on the offside line (attack_line.h); false = the
  /// formation's targets as they are.
  bool attack_line = true;
  AttackLineOptions attack;
  /// The with-ball planner's candidates and margins (action_planner.h).
  ActionPlannerOptions planner;
  /// In play on, the formation's ball input is the focus point (formation_focus): where the ball will be when
  /// the first player of either team reaches it (helios-base's Strategy focus point), so targets jump once per
  /// pass to where it will be received rather than trailing the ball's flight. false: the ball as seen now.
  bool focus_point = false;
};

/// The formation's ball input: in play on with `use_reach`, the ball's predicted position at the earliest reach
/// step of the interception table (self, teammates, opponents; the ball as seen when nobody reaches it within
/// the table's horizon); otherwise the ball as seen (the field centre when unknown). Own frame.
Vector2D formation_focus(const world::WorldModel& wm, const InterceptTable& table, bool use_reach);

/// What the decision did this cycle (for logs and tests).
enum class Intent { None, Move, Position, Intercept, Kick, Catch, Wait, Search, Tackle };
const char* to_string(Intent i);

class Decision {
 public:
  /// `contexts`: the context source (built-in play-mode mapping by default).
  Decision(std::unique_ptr<Formation> formation, DecisionOptions options = {}, ContextSource contexts = {});

  /// Commands for this cycle. Call once per cycle after the world model was updated.
  CycleCommands decide(const world::WorldModel& wm);

  const TraceRow& trace() const { return trace_; }
  Intent intent() const { return intent_; }
  const Formation& formation() const { return *formation_; }
  const Goalie& goalie() const { return goalie_; }
  const StaminaPolicy& stamina() const { return stamina_; }

  /// Kick-off position of `unum` (own frame): formation targets for a centred ball, in our half, outside the
  /// centre circle unless this player takes our kick-off.
  Vector2D kickoff_position(const world::WorldModel& wm, int unum, bool our_kickoff) const;
  /// True if, by this player's estimates, it reaches the ball first among the teammates.
  bool is_fastest_to_ball(const world::WorldModel& wm, int* my_cycle = nullptr) const;
  /// The teammate (unum) that, by this player's estimates, reaches the ball first (ties -> lower unum; the
  /// goalie of the others only inside its area); 0 when the ball is unknown. `my_cycle`: own intercept cycle.
  int ball_chaser(const world::WorldModel& wm, int* my_cycle = nullptr) const;

  /// Marking weights (fs_assign MarkWeights); without them the mark context uses the formation targets.
  void set_mark_weights(std::optional<assign::MarkWeights> w) { team_.set_mark_weights(w); }
  const TeamAssignment& team() const { return team_; }
  /// The last error of the assignment (empty when fine); the formation targets were used that cycle.
  const std::string& assignment_error() const { return assignment_error_; }
  /// This cycle's interception table (updated in play on before the body decision).
  const InterceptTable& intercept_table() const { return table_; }
  /// The with-ball action chosen in the last cycle that had a kickable ball in play on.
  const PlannedAction& last_action() const { return last_action_; }

 private:
  BodyCommand decide_body(const world::WorldModel& wm, Vector2D target);
  bool our_kickoff_expected(const world::WorldModel& wm) const;
  /// Kickable ball in play on: continue a multi-kick sequence or plan (shoot / pass / dribble / hold / clear).
  BodyCommand play_with_ball(const world::WorldModel& wm);

  std::unique_ptr<Formation> formation_;
  DecisionOptions options_;
  ContextSource contexts_;
  TraceRow trace_;
  TeamAssignment team_;
  std::string assignment_error_;
  Intent intent_ = Intent::None;
  world::GameType last_mode_type_ = world::GameType::BeforeKickOff;
  rcss::PlayMode last_play_mode_ = rcss::PlayMode::BeforeKickOff;
  int mode_start_cycle_ = 0;
  ContextBlend blend_;
  int cooldown_until_ = -1;
  int last_catch_cycle_ = -1000;
  InterceptTable table_;
  ActionPlanner planner_;
  PlannedAction last_action_;
  int last_action_cycle_ = -1000;
  /// A kick sequence under way (the previous touch prepared the ball): continued next cycle.
  struct KickCommit {
    int cycle = -1000;  ///< world cycle of the preparing touch
    Vector2D target;
    double speed = 0.0, min_speed = 0.0;
  } commit_;
  Goalie goalie_;
  StaminaPolicy stamina_;
  double last_dash_cost_ = 0.0;
};

}  // namespace fs::agent
