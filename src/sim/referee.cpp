// Referee event hooks and the time, ball-stuck, touch (out of play, goals) and catch rules
// (rcssserver src/referee.cpp TimeRef, BallStuckRef, TouchRef, CatchRef).
#include "fs/sim/referee.h"

#include <cmath>
#include <string>

#include "fs/sim/engine.h"

namespace fs::sim {

namespace {
}  // namespace

int Referee::idx(const PlayerState& p) const { return Engine::index(p.side, p.unum); }

void Referee::analyse() {
  time_analyse();
  stuck_analyse();
  offside_analyse();
  free_kick_analyse();
  touch_analyse();
  catch_analyse();
  foul_analyse();
}

void Referee::kick_taken(const PlayerState& p, double accel_r) {
  set_offside_mark(p, accel_r);
  free_kick_kick(p);
  touch_kick(p, accel_r);
  catch_kick(p);
}

void Referee::failed_kick(const PlayerState& p) { check_intentional_action(p); }

void Referee::tackle_taken(const PlayerState& p, double accel_r) { kick_taken(p, accel_r); }

void Referee::failed_tackle(const PlayerState& p) { check_intentional_action(p); }

void Referee::ball_touched(const PlayerState& p) {
  set_offside_mark(p, 0.0);
  free_kick_touch(p);
  // TouchRef::ballTouched: like a kick with zero acceleration
  touch_kick(p, 0.0);
  // CatchRef::ballTouched
  if (p.side == Side::Left) team_l_touched_ = true;
  else team_r_touched_ = true;
  if (team_l_touched_ && team_r_touched_) last_back_passer_ = before_last_back_passer_ = -1;
}

void Referee::play_mode_change(PlayMode pm) {
  // OffsideRef
  if (pm != PlayMode::PlayOn) n_candidates_ = 0;
  // FreeKickRef
  if (pm != PlayMode::PlayOn) kick_taken_ = false;
  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickIn_Left: case PlayMode::FreeKick_Left:
    case PlayMode::IndFreeKick_Left: case PlayMode::CornerKick_Left: case PlayMode::GoalKick_Left:
      clear_players_from_ball(Side::Right);
      break;
    case PlayMode::KickOff_Right: case PlayMode::KickIn_Right: case PlayMode::FreeKick_Right:
    case PlayMode::IndFreeKick_Right: case PlayMode::CornerKick_Right: case PlayMode::GoalKick_Right:
      clear_players_from_ball(Side::Left);
      break;
    case PlayMode::Drop_Ball:
      clear_players_from_ball(Side::Neutral);
      break;
    default:
      break;
  }
  const bool goal_kick = pm == PlayMode::GoalKick_Left || pm == PlayMode::GoalKick_Right;
  const bool cur_goal_kick = e_.pm_ == PlayMode::GoalKick_Left || e_.pm_ == PlayMode::GoalKick_Right;
  const bool free_kick = pm == PlayMode::KickOff_Left || pm == PlayMode::KickOff_Right ||
                         pm == PlayMode::KickIn_Left || pm == PlayMode::KickIn_Right ||
                         pm == PlayMode::FreeKick_Left || pm == PlayMode::FreeKick_Right ||
                         pm == PlayMode::CornerKick_Left || pm == PlayMode::CornerKick_Right ||
                         pm == PlayMode::IndFreeKick_Left || pm == PlayMode::IndFreeKick_Right;
  if (goal_kick) {
    fk_timer_ = e_.sp_.drop_ball_time;
    goal_kick_count_ = cur_goal_kick ? goal_kick_count_ + 1 : 0;
  } else {
    goal_kick_count_ = 0;
  }
  if (free_kick) fk_timer_ = e_.sp_.drop_ball_time;
  if (!free_kick && !goal_kick) fk_timer_ = -1;
  if (pm == PlayMode::Free_Kick_Fault_Left || pm == PlayMode::Free_Kick_Fault_Right) {
    e_.catcher_ = -1;
    after_fk_fault_time_ = 0;
  }
  // TouchRef
  if (pm != PlayMode::PlayOn) last_touched_ = -1;
  if (pm == PlayMode::IndFreeKick_Left || pm == PlayMode::IndFreeKick_Right) {
    last_indirect_kicker_ = -1;
    indirect_mode_ = true;
  } else if (pm != PlayMode::PlayOn && pm != PlayMode::Drop_Ball) {
    last_indirect_kicker_ = -1;
    indirect_mode_ = false;
  }
  // CatchRef
  if (pm != PlayMode::PlayOn) last_back_passer_ = before_last_back_passer_ = -1;
  if (pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right) {
    e_.catcher_ = -1;
    after_back_pass_time_ = 0;
  } else if (pm == PlayMode::CatchFault_Left || pm == PlayMode::CatchFault_Right) {
    e_.catcher_ = -1;
    after_catch_fault_time_ = 0;
  }
}

// ---- TimeRef --------------------------------------------------------------------------------------------

void Referee::time_analyse() {
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || pm == PlayMode::AfterGoal_Left ||
      pm == PlayMode::AfterGoal_Right || pm == PlayMode::OffSide_Left || pm == PlayMode::OffSide_Right ||
      pm == PlayMode::Illegal_Defense_Left || pm == PlayMode::Illegal_Defense_Right ||
      pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Left ||
      pm == PlayMode::Foul_Push_Right || pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right ||
      pm == PlayMode::Free_Kick_Fault_Left || pm == PlayMode::Free_Kick_Fault_Right ||
      pm == PlayMode::CatchFault_Left || pm == PlayMode::CatchFault_Right)
    return;
  const auto& sp = e_.sp_;
  const int ht = e_.half_time_cycles();
  if (ht <= 0) return;
  const int eht = sp.simulator_step > 0 ? sp.extra_half_time * 1000 / sp.simulator_step : 0;
  const int normal = ht * sp.nr_normal_halfs;
  const int maximum = normal + eht * sp.nr_extra_halfs;
  const int t = e_.time_;
  if (t >= maximum) {
    // Penalty shoot-outs are not simulated: a draw ends in time_over as well (see docs "Missing").
    e_.announce("time_up");
    e_.change_play_mode(PlayMode::TimeOver);
    return;
  }
  if (t >= normal) {
    const int extra_count = (half_time_count_ + 1) - sp.nr_normal_halfs;
    const auto team_on = [&](int base) {
      for (int i = base; i < base + kMaxPlayers; ++i)
        if (e_.players_[i].enabled) return true;
      return false;
    };
    if (!team_on(0) || !team_on(kMaxPlayers)) {
      e_.announce("time_up_without_a_team");
      e_.change_play_mode(PlayMode::TimeOver);
      return;
    }
    if (sp.golden_goal && e_.score_l_ != e_.score_r_) {
      e_.announce("time_up");
      e_.change_play_mode(PlayMode::TimeOver);
      return;
    }
    if (t >= normal + eht * extra_count) {
      if (extra_count == 0 && e_.score_l_ != e_.score_r_) {
        e_.announce("time_up");
        e_.change_play_mode(PlayMode::TimeOver);
      } else {
        ++half_time_count_;
        e_.announce("time_extended");
        e_.call_half_time(half_time_count_ % 2 == 0 ? Side::Left : Side::Right, half_time_count_);
        place_players_in_their_field();
      }
    }
    return;
  }
  if (t >= ht * (half_time_count_ + 1)) {
    ++half_time_count_;
    e_.announce("half_time");
    e_.call_half_time(half_time_count_ % 2 == 0 ? Side::Left : Side::Right, half_time_count_);
    place_players_in_their_field();
  }
}

// ---- BallStuckRef ---------------------------------------------------------------------------------------

void Referee::stuck_analyse() {
  const auto& sp = e_.sp_;
  if (sp.ball_stuck_area <= 0.0 || sp.drop_ball_time <= 0) return;
  if (e_.pm_ != PlayMode::PlayOn) {
    stuck_pos_ = e_.ball_.pos;
    stuck_counter_ = 0;
    return;
  }
  if ((e_.ball_.pos - stuck_pos_).length_sq() <= sp.ball_stuck_area * sp.ball_stuck_area) {
    if (++stuck_counter_ >= sp.drop_ball_time) {
      stuck_pos_ = e_.ball_.pos;
      stuck_counter_ = 0;
      award_drop_ball(e_.ball_.pos);
    }
  } else {
    stuck_pos_ = e_.ball_.pos;
    stuck_counter_ = 0;
  }
}

// ---- TouchRef -------------------------------------------------------------------------------------------

void Referee::touch_kick(const PlayerState& p, double accel_r) {
  const auto& sp = e_.sp_;
  if (std::fabs(e_.ball_.pos.x) > geom::kPitchLength * 0.5 + sp.ball_size) return;
  const int i = idx(p);
  if (e_.pm_ == PlayMode::PlayOn && last_indirect_kicker_ >= 0 && last_indirect_kicker_ != i) {
    last_indirect_kicker_ = -1;
    indirect_mode_ = false;
  }
  if (indirect_mode_) last_indirect_kicker_ = i;
  if (last_touched_time_ == e_.time_ && last_touched_accel_r_ <= accel_r) {
    last_touched_ = i;
    last_touched_accel_r_ = accel_r;
  } else if (last_touched_time_ < e_.time_) {
    last_touched_ = i;
    last_touched_time_ = e_.time_;
    last_touched_accel_r_ = accel_r;
  }
}

bool Referee::cross_goal_line(Side side, const Vector2D& prev) const {
  const auto& sp = e_.sp_;
  const Vector2D& b = e_.ball_.pos;
  const double line = geom::kPitchLength * 0.5 + sp.ball_size;
  const double half_goal = sp.goal_width * 0.5 + geom::kGoalPostRadius;
  if (prev.x == b.x) return false;
  if (std::fabs(b.x) <= line) return false;
  if (std::fabs(prev.x) > line) return false;
  const double s = side == Side::Left ? 1.0 : -1.0;
  if (s * b.x >= 0) return false;
  if (std::fabs(prev.y) > half_goal && std::fabs(prev.x) > geom::kPitchLength * 0.5) return false;
  const double grad = (b.y - prev.y) / (b.x - prev.x);
  const double offset = prev.y - grad * prev.x;
  const double y = grad * (line * -s) + offset;
  return std::fabs(y) <= half_goal;
}

bool Referee::check_goal() {
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right || pm == PlayMode::TimeOver) return false;
  if (indirect_mode_) return false;
  const auto& sp = e_.sp_;
  if (std::fabs(e_.ball_.pos.x) <= geom::kPitchLength * 0.5 + sp.ball_size) return false;
  const PlayerState* c = e_.ball_catcher();
  const int normal = e_.half_time_cycles() * sp.nr_normal_halfs;
  for (Side goal_side : {Side::Left, Side::Right}) {
    if ((c && c->side != goal_side) || !cross_goal_line(goal_side, prev_ball_pos_)) continue;
    const Side scorer = opposite(goal_side);
    int& score = scorer == Side::Left ? e_.score_l_ : e_.score_r_;
    ++score;
    e_.announce(std::string(scorer == Side::Left ? "goal_l_" : "goal_r_") + std::to_string(score));
    after_goal_time_ = 0;
    e_.place_ball_side(goal_side, e_.ball_.pos);
    if (sp.half_time >= 0 && sp.golden_goal && e_.time_ >= normal) e_.change_play_mode(PlayMode::TimeOver);
    else e_.change_play_mode(scorer == Side::Left ? PlayMode::AfterGoal_Left : PlayMode::AfterGoal_Right);
    return true;
  }
  return false;
}

void Referee::touch_analyse() {
  const auto& sp = e_.sp_;
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right) {
    if (++after_goal_time_ > 50) {  // TouchRef::AFTER_GOAL_WAIT
      const bool left_scored = pm == PlayMode::AfterGoal_Left;
      e_.place_ball_for(left_scored ? PlayMode::KickOff_Right : PlayMode::KickOff_Left,
                        left_scored ? Side::Right : Side::Left, {0.0, 0.0});
      place_players_in_their_field();
    }
  } else if (!check_goal() && pm != PlayMode::TimeOver) {
    const Vector2D b = e_.ball_.pos;
    const double hx = geom::kPitchLength * 0.5 + sp.ball_size;
    const Side last = last_touched_ >= 0 ? e_.players_[last_touched_].side : Side::Neutral;
    if (b.x > hx) {
      if (last == Side::Right) award_corner_kick(Side::Left, b);
      else if (e_.catcher_ < 0) award_goal_kick(Side::Right, b);
    } else if (b.x < -hx) {
      if (last == Side::Left) award_corner_kick(Side::Right, b);
      else if (e_.catcher_ < 0) award_goal_kick(Side::Left, b);
    } else if (std::fabs(b.y) > geom::kPitchWidth * 0.5 + sp.ball_size) {
      if (last == Side::Neutral) award_drop_ball(b);
      else award_kick_in(opposite(last), b);
    }
  }
  prev_ball_pos_ = e_.ball_.pos;
}

// ---- CatchRef -------------------------------------------------------------------------------------------

void Referee::catch_kick(const PlayerState& p) {
  if (p.side == Side::Left) team_l_touched_ = true;
  else team_r_touched_ = true;
  if (team_l_touched_ && team_r_touched_) {
    last_back_passer_ = before_last_back_passer_ = -1;
    return;
  }
  const int i = idx(p);
  if (last_back_passer_ != i) {
    before_last_back_passer_ = last_back_passer_;
    last_back_passer_ = i;
  }
  last_back_passer_time_ = e_.time_;
}

void Referee::ball_caught(const PlayerState& p) {
  const PlayMode pm = e_.pm_;
  const bool live = pm != PlayMode::AfterGoal_Left && pm != PlayMode::AfterGoal_Right && pm != PlayMode::TimeOver;
  if (live && !in_penalty_area(p.side, e_.ball_.pos, e_.sp_.ball_size)) {
    call_catch_fault(p.side, e_.ball_.pos);
    return;
  }
  const int i = idx(p);
  if (e_.sp_.back_passes && live && last_back_passer_ >= 0 && e_.players_[last_back_passer_].side == p.side) {
    const bool before_opp = before_last_back_passer_ >= 0 && e_.players_[before_last_back_passer_].side != p.side;
    if (last_back_passer_ == i && before_opp) {
      // the goalie's own kick after an opponent's: no back pass
    } else if (e_.time_ == last_back_passer_time_ && (before_last_back_passer_ < 0 || before_opp)) {
      // kick and catch in the same cycle: no back pass
    } else {
      e_.players_[last_back_passer_].state |= state_bit::kBackPass;
      call_back_pass(p.side);
      return;
    }
  }
  last_back_passer_ = before_last_back_passer_ = -1;
  award_free_kick(p.side, e_.ball_.pos);
}

void Referee::ball_punched(const PlayerState& p) {
  const PlayMode pm = e_.pm_;
  const bool live = pm != PlayMode::AfterGoal_Left && pm != PlayMode::AfterGoal_Right && pm != PlayMode::TimeOver;
  if (live && !in_penalty_area(p.side, e_.ball_.pos, e_.sp_.ball_size)) {
    call_catch_fault(p.side, e_.ball_.pos);
    return;
  }
  const int i = idx(p);
  if (live && e_.time_ != last_back_passer_time_ && last_back_passer_ >= 0 &&
      e_.players_[last_back_passer_].side == p.side && e_.sp_.back_passes) {
    const bool before_opp = before_last_back_passer_ >= 0 && e_.players_[before_last_back_passer_].side != p.side;
    if (!(last_back_passer_ == i && before_opp)) {
      e_.players_[last_back_passer_].state |= state_bit::kBackPass;
      call_back_pass(p.side);
    }
    return;
  }
  last_back_passer_ = before_last_back_passer_ = -1;
}

void Referee::catch_analyse() {
  const PlayMode pm = e_.pm_;
  team_l_touched_ = team_r_touched_ = false;
  auto wait = [&](int& counter, Side offender, PlayMode next) {
    if (++counter > 30 - 5) clear_players_from_ball(offender);  // AFTER_*_WAIT 30, CLEAR_PLAYER_TIME 5
    if (counter > 30) e_.change_play_mode(next);
  };
  if (pm == PlayMode::Back_Pass_Left) return wait(after_back_pass_time_, Side::Left, PlayMode::IndFreeKick_Right);
  if (pm == PlayMode::Back_Pass_Right) return wait(after_back_pass_time_, Side::Right, PlayMode::IndFreeKick_Left);
  if (pm == PlayMode::CatchFault_Left) return wait(after_catch_fault_time_, Side::Left, PlayMode::FreeKick_Right);
  if (pm == PlayMode::CatchFault_Right) return wait(after_catch_fault_time_, Side::Right, PlayMode::FreeKick_Left);
  const PlayerState* c = e_.ball_catcher();
  if (c && pm != PlayMode::AfterGoal_Left && pm != PlayMode::AfterGoal_Right && pm != PlayMode::TimeOver &&
      !in_penalty_area(c->side, e_.ball_.pos, e_.sp_.ball_size))
    call_catch_fault(c->side, e_.ball_.pos);
}

void Referee::call_back_pass(Side side) {
  Vector2D pos = move_out_of_goal_area(side, truncate_to_pitch(e_.ball_.pos));
  e_.catcher_ = -1;
  e_.place_ball_for(side == Side::Left ? PlayMode::Back_Pass_Left : PlayMode::Back_Pass_Right, opposite(side), pos);
  last_back_passer_ = -1;
  after_back_pass_time_ = 0;
}

void Referee::call_catch_fault(Side side, Vector2D pos) {
  pos = move_out_of_penalty(side, truncate_to_pitch(pos));
  e_.catcher_ = -1;
  e_.place_ball_for(side == Side::Left ? PlayMode::CatchFault_Left : PlayMode::CatchFault_Right, opposite(side), pos);
  after_catch_fault_time_ = 0;
}

}  // namespace fs::sim
