#pragma once
/// @file
/// The engine's referee: rcssserver's TimeRef, BallStuckRef, OffsideRef, FreeKickRef, TouchRef and CatchRef
/// (src/referee.cpp) folded into one class, called in rcssserver's registration order. Internal to the engine
/// (Engine owns one); public only so that the engine's files can share it.

#include <array>

#include "fs/common/vector2d.h"
#include "fs/sim/state.h"

namespace fs::sim {

class Engine;

/// The modes in which rcssserver holds the game (the ball still moves, the clock does not) until the referee
/// awards the restart: after a goal, offside, illegal defense, fouls, back pass, free kick and catch faults
/// (src/stadium.cpp Stadium::step, src/referee.cpp). The engine's step and the set-play rules share this list.
inline bool is_stoppage(PlayMode pm) {
  switch (pm) {
    case PlayMode::AfterGoal_Left: case PlayMode::AfterGoal_Right: case PlayMode::OffSide_Left:
    case PlayMode::OffSide_Right: case PlayMode::Illegal_Defense_Left: case PlayMode::Illegal_Defense_Right:
    case PlayMode::Foul_Charge_Left: case PlayMode::Foul_Charge_Right: case PlayMode::Foul_Push_Left:
    case PlayMode::Foul_Push_Right: case PlayMode::Back_Pass_Left: case PlayMode::Back_Pass_Right:
    case PlayMode::Free_Kick_Fault_Left: case PlayMode::Free_Kick_Fault_Right: case PlayMode::CatchFault_Left:
    case PlayMode::CatchFault_Right:
      return true;
    default:
      return false;
  }
}

class Referee {
 public:
  explicit Referee(Engine& engine) : e_(engine) {}

  /// Once per step after the objects moved (Referee::analyse of every referee).
  void analyse();
  void kick_taken(const PlayerState& p, double accel_r);
  void failed_kick(const PlayerState& p);
  void tackle_taken(const PlayerState& p, double accel_r);
  void failed_tackle(const PlayerState& p);
  void ball_touched(const PlayerState& p);
  void ball_caught(const PlayerState& p);
  void ball_punched(const PlayerState& p);
  void play_mode_change(PlayMode pm);
  /// FoulRef::tackleTaken: charging / intentional fouls by a successful tackle, cards.
  void foul_check(const PlayerState& tackler, bool intentional);

  // Placement rules (src/referee.cpp Referee::*), also used by the engine.
  void clear_players_from_ball(Side side);
  void place_players_in_their_field();
  static Vector2D truncate_to_pitch(Vector2D p);
  static Vector2D move_out_of_penalty(Side side, Vector2D p);
  static Vector2D move_out_of_goal_area(Side side, Vector2D p);
  static bool in_penalty_area(Side side, const Vector2D& p, double ball_size);

  // awards (rcssserver Referee::award*)
  void award_free_kick(Side side, Vector2D pos);
  void award_drop_ball(Vector2D pos);

 private:
  void award_goal_kick(Side side, Vector2D pos);
  void award_kick_in(Side side, Vector2D pos);
  void award_corner_kick(Side side, Vector2D pos);
  // sub-referees
  void time_analyse();
  void stuck_analyse();
  void offside_analyse();
  void free_kick_analyse();
  void touch_analyse();
  void catch_analyse();
  bool check_goal();
  bool cross_goal_line(Side side, const Vector2D& prev) const;
  void set_offside_mark(const PlayerState& p, double accel_r);
  void check_intentional_action(const PlayerState& p);
  void call_offside();
  void check_player_after_offside();
  void free_kick_kick(const PlayerState& p);
  void free_kick_touch(const PlayerState& p);
  void call_free_kick_fault(Side side, Vector2D pos);
  void place_players_for_goal_kick();
  void touch_kick(const PlayerState& p, double accel_r);
  void catch_kick(const PlayerState& p);
  void call_catch_fault(Side side, Vector2D pos);
  void call_back_pass(Side side);
  void call_foul(const PlayerState& tackler);
  void foul_analyse();
  int idx(const PlayerState& p) const;

  Engine& e_;
  // TimeRef
  int half_time_count_ = 0;
  // BallStuckRef
  Vector2D stuck_pos_;
  int stuck_counter_ = 0;
  // OffsideRef
  struct Candidate { int player = -1; Vector2D pos; };
  std::array<Candidate, kMaxPlayers> candidates_{};
  int n_candidates_ = 0;
  int last_kick_time_ = -1, last_kick_stoppage_ = -1;
  Side last_kicker_side_ = Side::Neutral;
  double last_kick_accel_r_ = 0.0;
  Vector2D offside_pos_;
  int after_offside_time_ = 0;
  // FreeKickRef
  bool kick_taken_ = false;
  int kick_taker_ = -1;
  int kick_taker_dashes_ = 0;
  int fk_timer_ = -1;
  int goal_kick_count_ = 0;
  int after_fk_fault_time_ = 0;
  // TouchRef
  int last_touched_ = -1;
  int last_touched_time_ = -1;
  double last_touched_accel_r_ = 0.0;
  Vector2D prev_ball_pos_;
  int after_goal_time_ = 0;
  bool indirect_mode_ = false;
  int last_indirect_kicker_ = -1;
  // CatchRef
  bool team_l_touched_ = false, team_r_touched_ = false;
  int last_back_passer_ = -1, before_last_back_passer_ = -1;
  int last_back_passer_time_ = -1;
  int after_back_pass_time_ = 0, after_catch_fault_time_ = 0;
  // FoulRef
  int after_foul_time_ = 0;
};

}  // namespace fs::sim
