#pragma once
/// @file
/// The goalie (role 1): positioning on the ball-goal line, shot reaction, catching by the server's real
/// catchable area without back-pass offences, and the restart after a catch. Facts from rcssserver 19
/// (src/player.cpp goalieCatch, src/referee.cpp CatchRef) and helios-base's goalie (team-skills-facts.md
/// section 6); the design is this project's.
///
/// Back passes (CatchRef::ballCaught / ballPunched): a catch *attempt* that touches the ball is a back_pass
/// offence (indirect free kick for the opponent) when the last kick or tackle since the last play-mode change
/// was by our team, unless it was the goalie's own kick after an opponent's. `BallTouchTracker` rebuilds who
/// touched the ball last from what this player sees; the goalie catches only when that was an opponent (or
/// nobody since the mode changed) and clears the ball with a kick otherwise.

#include <optional>
#include <string>

#include "fs/agent/body_command.h"
#include "fs/agent/stamina_policy.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Who touched the ball last, from this player's view.
enum class Toucher { Nobody, Self, Teammate, Opponent };
const char* to_string(Toucher t);

/// Last-toucher estimate from the world model: a fresh ball with exactly one side's players within
/// `touch_radius` gives that side; both sides near -> decided by where the ball goes (toward our goal = theirs);
/// own kicks/tackles are noted by the caller; any play mode other than play_on resets it (the server clears its
/// back passer on every mode change). Kicks taken in a set play count (the mode changes to play_on without reset).
class BallTouchTracker {
 public:
  struct Options {
    double touch_radius = 1.35;  ///< kickable area (1.085) + observation noise (m) ...
    /// ... + this x the distance from us to the ball: rcssserver quantises seen distances in log steps of 0.1
    /// (about +-5 %), so a teammate at the ball 20 m away can be seen 1 m off it.
    double touch_radius_per_m = 0.06;
    int max_player_age = 1;      ///< players seen at most this many cycles ago count
  };
  BallTouchTracker() = default;
  explicit BallTouchTracker(Options o) : options_(o) {}

  /// Once per cycle, before the decision.
  void update(const world::WorldModel& wm);
  /// The decision kicked or tackled the ball this cycle.
  void note_own_touch();

  Toucher last() const { return last_; }
  Toucher before_last() const { return before_last_; }
  /// True if a catch now would not be a back pass by this estimate. The server also exempts the goalie's own
  /// kick after an opponent's, but it forgets the opponent when both teams touched the ball in one cycle (then
  /// the goalie's kick and catch are a back pass: seen against helios-base), so the goalie never catches a
  /// ball it played itself.
  bool catch_allowed() const { return last_ == Toucher::Nobody || last_ == Toucher::Opponent; }

 private:
  void set(Toucher t);
  Options options_;
  Toucher last_ = Toucher::Nobody;
  Toucher before_last_ = Toucher::Nobody;
  std::optional<rcss::PlayMode> mode_;
};

/// Where the goalie stands: on the line from the (predicted) ball toward `aim` behind the goal centre, at
/// x = `line_x`, y inside the posts less `post_margin`; near post when the ball is close to the goal line
/// outside the posts. Own frame.
struct GoaliePositionOptions {
  double line_x = -49.5;            ///< m (helios -49.8; -48.5..-50.5 saved within 1 % of each other in
                                    ///< scenario_goalie_test)
  Vector2D aim{-52.5, 0.0};         ///< point the line runs to (goal centre; helios uses 7 m behind it)
  double post_margin = 0.5;         ///< m inside each post
  double near_post_x = -50.5;       ///< ball beyond the posts near the goal line: stand here at the near post
};
Vector2D goalie_position(Vector2D ball, const GoaliePositionOptions& options = {});

/// Catch direction (deg relative to the body) that puts the ball inside the server's catchable rectangle
/// (length catchable_area_l x stretch, width catchable_area_w, along body + dir, dir in [-90, 90]); nullopt when
/// no direction does (with `margin` m kept from the rectangle's edges). `ball_rel`: ball - goalie, own frame.
std::optional<double> catch_direction(Vector2D ball_rel, double body, const rcss::ServerParam& sp,
                                      const world::PlayerTypeParams& type, double margin = 0.05);

/// True if `p` (own frame) is inside our penalty area shrunk by `margin` m.
bool in_our_penalty_area(Vector2D p, double margin = 0.0);

struct GoalieOptions {
  GoaliePositionOptions position;
  double catch_margin = 0.05;     ///< kept from the catchable rectangle's edges (m; noise of the estimates)
  double area_margin = 0.6;       ///< catch only this far inside our penalty area (ball estimate noise)
  double shot_min_speed = 0.5;    ///< a ball slower than this is not a shot (m/cycle)
  double shot_post_margin = 1.5;  ///< a shot: ball line crossing the goal line within the posts + this (m)
  int restart_first_move = 2;     ///< cycles after a catch before the (move) to the restart spot
  int restart_kick_after = 25;    ///< cycles after the catch before the restart kick (< drop_ball_time 100)
  int restart_kick_latest = 80;   ///< kick at the latest this many cycles after the catch
  double rush_dist = 13.0;         ///< an opponent on the ball this close to the goal centre: come out (m; 0 = off)
  double rush_keep = 3.0;          ///< ... to this far in front of the ball on its line to the goal centre (m)
  double narrow_view_dist = 35.0;  ///< narrow view while the ball is this close in our third (m; 0 = never)
  bool legacy = false;            ///< the previous goalie (catch if close and vel.x <= 0.05; field-player moves)
};

/// What the goalie did (for the decision's intent).
enum class GoalieAction { None, Catch, Clear, Position, Intercept, Move, Wait, RestartKick };

class Goalie {
 public:
  explicit Goalie(GoalieOptions options = {}) : options_(options) {}

  /// The goalie's body command for this cycle, or nullopt to let the decision's generic branches act
  /// (no self/ball localisation, play modes the goalie has nothing special to do in). `formation_target`: the
  /// formation's role-1 target (used outside the area-related rules).
  std::optional<BodyCommand> decide(const world::WorldModel& wm, StaminaPolicy& stamina, Vector2D formation_target);

  /// View width change for this cycle, nullopt when the current one is right: narrow (a see every cycle in
  /// synch_see, so a shot's velocity is known one cycle earlier) while the ball is in play within
  /// `narrow_view_dist` in our third, normal otherwise.
  std::optional<std::string> view_change(const world::WorldModel& wm) const;

  /// The goalie kicked or tackled the ball this cycle (the decision's ball handler): back-pass bookkeeping.
  void note_own_touch() { touches_.note_own_touch(); }

  GoalieAction action() const { return action_; }
  const BallTouchTracker& touches() const { return touches_; }
  /// The point the goalie is heading for this cycle (own frame).
  Vector2D target() const { return target_; }

 private:
  std::optional<BodyCommand> restart(const world::WorldModel& wm);
  BodyCommand move_to(const world::WorldModel& wm, Vector2D target, double power, double tolerance,
                      bool allow_turn = true);
  BodyCommand face_for_lateral_moves(const world::WorldModel& wm, Vector2D ball);

  GoalieOptions options_;
  BallTouchTracker touches_;
  GoalieAction action_ = GoalieAction::None;
  Vector2D target_;
  int last_catch_try_ = -1000;
  int caught_cycle_ = -1000;  ///< cycle of our successful catch (free kick started)
  int restart_moves_ = 0;
  bool holding_ = false;
  int restart_done_cycle_ = -1000;
  int last_turn_cycle_ = -1000;  ///< move_to's last turn  ///< cycle of the restart kick (the goalie then leaves the ball alone)
};

}  // namespace fs::agent
