// Set plays and offside (rcssserver src/referee.cpp OffsideRef, FreeKickRef, Referee::award*,
// clearPlayersFromBall, placePlayersInTheirField).
#include <algorithm>
#include <cmath>

#include "fs/sim/engine.h"
#include "fs/sim/referee.h"

namespace fs::sim {

namespace {
constexpr double kHalfL = geom::kPitchLength * 0.5;
constexpr double kHalfW = geom::kPitchWidth * 0.5;

bool is_free_kick(PlayMode pm) {
  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right: case PlayMode::KickIn_Left:
    case PlayMode::KickIn_Right: case PlayMode::FreeKick_Left: case PlayMode::FreeKick_Right:
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right: case PlayMode::IndFreeKick_Left:
    case PlayMode::IndFreeKick_Right:
      return true;
    default:
      return false;
  }
}
bool is_goal_kick(PlayMode pm) { return pm == PlayMode::GoalKick_Left || pm == PlayMode::GoalKick_Right; }
/// RArea::nearestEdge of the axis-aligned rectangle [l,r] x [t,b].
Vector2D nearest_edge(const Vector2D& p, double l, double r, double t, double b) {
  if (std::min(std::fabs(p.x - l), std::fabs(p.x - r)) < std::min(std::fabs(p.y - t), std::fabs(p.y - b)))
    return {std::fabs(p.x - l) < std::fabs(p.x - r) ? l : r, std::clamp(p.y, t, b)};
  return {std::clamp(p.x, l, r), std::fabs(p.y - t) < std::fabs(p.y - b) ? t : b};
}
}  // namespace

// ---- placement helpers ------------------------------------------------------------------------------------

Vector2D Referee::truncate_to_pitch(Vector2D p) {
  return {std::clamp(p.x, -kHalfL, kHalfL), std::clamp(p.y, -kHalfW, kHalfW)};
}

Vector2D Referee::move_out_of_penalty(Side side, Vector2D p) {
  const double pa_x = kHalfL - geom::kPenaltyAreaLength, pa_y = geom::kPenaltyAreaWidth * 0.5;
  if (side != Side::Right && p.x <= -pa_x && std::fabs(p.y) <= pa_y) {
    p.x = -pa_x + kEps;
    p.y = p.y > 0 ? pa_y + kEps : -pa_y - kEps;
  }
  if (side != Side::Left && p.x >= pa_x && std::fabs(p.y) <= pa_y) {
    p.x = pa_x - kEps;
    p.y = p.y > 0 ? pa_y + kEps : -pa_y - kEps;
  }
  return p;
}

Vector2D Referee::move_out_of_goal_area(Side side, Vector2D p) {
  const double ga_x = kHalfL - geom::kGoalAreaLength, ga_y = geom::kGoalAreaWidth * 0.5;
  if (side != Side::Right && p.x <= -ga_x && std::fabs(p.y) <= ga_y) p.x = -ga_x + kEps;
  if (side != Side::Left && p.x >= ga_x && std::fabs(p.y) <= ga_y) p.x = ga_x - kEps;
  return p;
}

bool Referee::in_penalty_area(Side side, const Vector2D& p, double ball_size) {
  // FIFA: catchable while at least partly inside, hence the ball size margin.
  const double x0 = kHalfL - geom::kPenaltyAreaLength - ball_size, y0 = geom::kPenaltyAreaWidth * 0.5 + ball_size;
  const double x1 = kHalfL + ball_size;
  if (side != Side::Right && p.x >= -x1 && p.x <= -x0 && std::fabs(p.y) <= y0) return true;
  if (side != Side::Left && p.x >= x0 && p.x <= x1 && std::fabs(p.y) <= y0) return true;
  return false;
}

void Referee::place_players_in_their_field() {
  const bool ko_offside = e_.sp_.forbid_kick_off_offside &&
                          (e_.pm_ == PlayMode::KickOff_Left || e_.pm_ == PlayMode::KickOff_Right);
  for (PlayerState& p : e_.players_) {
    if (!p.enabled) continue;
    const double size = e_.type_of(p).player_size;
    if (p.side == Side::Left && p.pos.x > 0)
      p.pos = ko_offside ? Vector2D{-size, p.pos.y} : Vector2D{e_.drand(-kHalfL, 0.0), e_.drand(-kHalfW, kHalfW)};
    else if (p.side == Side::Right && p.pos.x < 0)
      p.pos = ko_offside ? Vector2D{size, p.pos.y} : Vector2D{e_.drand(0.0, kHalfL), e_.drand(-kHalfW, kHalfW)};
    if (p.side != e_.kick_off_side_) {
      const double r = geom::kKickOffClearDistance + size;
      if (p.pos.length() < r) {
        Vector2D d = p.pos;
        if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
        p.pos = d.with_length(r);
      }
    }
  }
}

void Referee::clear_players_from_ball(Side side) {
  const PlayMode pm = e_.pm_;
  const Vector2D b = e_.ball_.pos;
  const bool near_goal_foul =
      ((pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Push_Left) &&
       in_penalty_area(Side::Left, b, e_.sp_.ball_size)) ||
      ((pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Right) &&
       in_penalty_area(Side::Right, b, e_.sp_.ball_size));
  const double clear = (pm == PlayMode::Illegal_Defense_Left || pm == PlayMode::Illegal_Defense_Right ||
                        pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right || near_goal_foul)
                           ? geom::kGoalAreaLength
                           : geom::kKickOffClearDistance;
  const bool indirect = pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right ||
                        pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Charge_Right ||
                        pm == PlayMode::Foul_Push_Left || pm == PlayMode::Foul_Push_Right ||
                        pm == PlayMode::IndFreeKick_Left || pm == PlayMode::IndFreeKick_Right;
  const double max_x = kHalfL + geom::kPitchMargin, max_y = kHalfW + geom::kPitchMargin;
  const bool at_corner = std::fabs(b.x) > max_x - clear && std::fabs(b.y) > max_y - clear;
  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (PlayerState& p : e_.players_) {
      if (!p.enabled || (side != Side::Neutral && p.side != side)) continue;
      if (indirect && std::fabs(p.pos.x) >= kHalfL) continue;  // defenders may stand on the goal line
      const double r = clear + e_.type_of(p).player_size;
      if ((p.pos - b).length() >= r) continue;
      Vector2D d = p.pos - b;
      if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
      Vector2D np = b + d.with_length(r + 1.0e-5);
      if (at_corner && std::fabs(np.x) > kHalfL && std::fabs(np.y) > kHalfW) np = b - (np - b);
      if (indirect && std::fabs(np.x) > kHalfL) {
        const double tangent = (np.y - b.y) / (np.x - b.x);
        np.x = np.x > 0.0 ? kHalfL : -kHalfL;
        np.y = b.y + tangent * (np.x - b.x);
      }
      if (std::fabs(np.x) > max_x) {
        const double th = std::acos(std::clamp((max_x - std::fabs(b.x)) / r, -1.0, 1.0));
        const double ty = std::fabs(r * std::sin(th));
        np.x = np.x < 0.0 ? -max_x : max_x;
        np.y = b.y + (np.y < b.y ? -ty - 1.0e-5 : ty + 1.0e-5);
      }
      if (std::fabs(np.y) > max_y) {
        const double th = std::acos(std::clamp((max_y - std::fabs(b.y)) / r, -1.0, 1.0));
        const double tx = std::fabs(r * std::sin(th));
        np.x = b.x + (np.x < b.x ? -tx - 1.0e-5 : tx + 1.0e-5);
        np.y = np.y < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(np.x) > max_x || std::fabs(np.y) > max_y) np = b - (np - b);
      p.pos = np;
      p.vel = {};
      p.accel = {};
      moved = true;
    }
    if (!moved) break;
    e_.collisions();
  }
}

// ---- awards ---------------------------------------------------------------------------------------------

void Referee::award_free_kick(Side side, Vector2D pos) {
  pos = move_out_of_penalty(opposite(side), truncate_to_pitch(pos));
  e_.place_ball_for(side == Side::Left ? PlayMode::FreeKick_Left : PlayMode::FreeKick_Right, side, pos);
}

void Referee::award_goal_kick(Side side, Vector2D pos) {
  pos.y = pos.y > 0 ? geom::kGoalAreaWidth * 0.5 : -geom::kGoalAreaWidth * 0.5;
  e_.catcher_ = -1;
  pos.x = side == Side::Left ? -kHalfL + geom::kGoalAreaLength : kHalfL - geom::kGoalAreaLength;
  e_.place_ball_for(side == Side::Left ? PlayMode::GoalKick_Left : PlayMode::GoalKick_Right, side, pos);
}

void Referee::award_drop_ball(Vector2D pos) {
  e_.catcher_ = -1;
  pos = move_out_of_penalty(Side::Neutral, truncate_to_pitch(pos));
  e_.place_ball_for(PlayMode::Drop_Ball, Side::Neutral, pos);
  e_.place_players_in_field();
  e_.change_play_mode(PlayMode::PlayOn);
}

void Referee::award_kick_in(Side side, Vector2D pos) {
  e_.catcher_ = -1;
  pos = truncate_to_pitch(pos);
  e_.place_ball_for(side == Side::Left ? PlayMode::KickIn_Left : PlayMode::KickIn_Right, side, pos);
}

void Referee::award_corner_kick(Side side, Vector2D pos) {
  e_.catcher_ = -1;
  const double m = e_.sp_.ckick_margin;
  pos.y = pos.y > 0 ? kHalfW - m : -kHalfW + m;
  pos.x = side == Side::Left ? kHalfL - m : -kHalfL + m;
  e_.place_ball_for(side == Side::Left ? PlayMode::CornerKick_Left : PlayMode::CornerKick_Right, side, pos);
}

// ---- OffsideRef -----------------------------------------------------------------------------------------

void Referee::check_intentional_action(const PlayerState& p) {
  if (!e_.sp_.use_offside) return;
  const double r = e_.sp_.offside_active_area_size;
  for (int k = 0; k < n_candidates_; ++k)
    if (candidates_[k].player == idx(p) && (p.pos - e_.ball_.pos).length_sq() < r * r) {
      offside_pos_ = candidates_[k].pos;
      call_offside();
      return;
    }
}

void Referee::set_offside_mark(const PlayerState& kicker, double accel_r) {
  if (!e_.sp_.use_offside) return;
  if (last_kick_time_ == e_.time_ && last_kick_stoppage_ == e_.stoppage_time_) {
    // two touches in one cycle: nobody is responsible
    last_kicker_side_ = Side::Neutral;
    n_candidates_ = 0;
    return;
  }
  if (last_kick_time_ != e_.time_) last_kick_accel_r_ = 0.0;
  last_kick_time_ = e_.time_;
  last_kick_stoppage_ = e_.stoppage_time_;
  if (last_kick_accel_r_ < accel_r) {
    last_kicker_side_ = kicker.side;
    last_kick_accel_r_ = accel_r;
  }
  for (int k = 0; k < n_candidates_; ++k)
    if (candidates_[k].player == idx(kicker)) {
      offside_pos_ = candidates_[k].pos;
      call_offside();
      return;
    }
  n_candidates_ = 0;
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::GoalKick_Left || pm == PlayMode::GoalKick_Right || pm == PlayMode::KickIn_Left ||
      pm == PlayMode::KickIn_Right || pm == PlayMode::CornerKick_Left || pm == PlayMode::CornerKick_Right)
    return;
  // offside line: second-last opponent or the ball, never behind the half-way line
  const double s = kicker.side == Side::Left ? 1.0 : -1.0;
  double first = 0.0, second = 0.0;
  for (const PlayerState& o : e_.players_) {
    if (!o.enabled || o.side == kicker.side) continue;
    const double x = s * o.pos.x;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, s * e_.ball_.pos.x);
  for (const PlayerState& m : e_.players_) {
    if (!m.enabled || m.side != kicker.side || m.unum == kicker.unum) continue;
    if (s * m.pos.x > line && n_candidates_ < kMaxPlayers)
      candidates_[n_candidates_++] = Candidate{idx(m), {s * line, m.pos.y}};
  }
}

void Referee::call_offside() {
  if (last_kicker_side_ == Side::Neutral) return;
  const double m = e_.sp_.ckick_margin;
  const Vector2D o = offside_pos_;
  const bool in_ga_r = o.x >= kHalfL - geom::kGoalAreaLength && o.x <= kHalfL && std::fabs(o.y) <= geom::kGoalAreaWidth * 0.5;
  const bool in_ga_l = o.x <= -kHalfL + geom::kGoalAreaLength && o.x >= -kHalfL && std::fabs(o.y) <= geom::kGoalAreaWidth * 0.5;
  Vector2D pos;
  if (o.x > kHalfL || in_ga_r) {
    pos = {kHalfL - geom::kGoalAreaLength, (o.y > 0 ? 1 : -1) * geom::kGoalAreaWidth * 0.5};
  } else if (o.x < -kHalfL || in_ga_l) {
    pos = {-kHalfL + geom::kGoalAreaLength, (o.y > 0 ? 1 : -1) * geom::kGoalAreaWidth * 0.5};
  } else if (std::fabs(o.x) > kHalfL - m || std::fabs(o.y) > kHalfW - m) {
    pos = nearest_edge(o, -kHalfL + m, kHalfL - m, -kHalfW + m, kHalfW - m);
  } else {
    pos = o;
  }
  const bool left = last_kicker_side_ == Side::Left;
  e_.place_ball_for(left ? PlayMode::OffSide_Left : PlayMode::OffSide_Right, left ? Side::Right : Side::Left, pos);
  e_.catcher_ = -1;
  n_candidates_ = 0;
  e_.place_players_in_field();
  after_offside_time_ = 0;
}

void Referee::check_player_after_offside() {
  // offending team: out of 2.5 m around the offside position and behind it (+ offside_kick_margin)
  const bool right = e_.pm_ == PlayMode::OffSide_Right;
  const Side offender = right ? Side::Right : Side::Left;
  const double ox = offside_pos_.x;
  const double l = right ? ox : -kHalfL, r = right ? kHalfL : ox;
  for (PlayerState& p : e_.players_) {
    if (!p.enabled || p.side != offender) continue;
    Vector2D d = p.pos - offside_pos_;
    if (d.length() < 2.5) p.pos = offside_pos_ + (d.length() > 0 ? d.with_length(2.5) : Vector2D{2.5, 0.0});
    if (p.pos.x < l || p.pos.x > r || std::fabs(p.pos.y) > kHalfW) {
      Vector2D e = {std::fabs(p.pos.x - l) < std::fabs(p.pos.x - r) ? l : r, std::clamp(p.pos.y, -kHalfW, kHalfW)};
      e.x += right ? e_.sp_.offside_kick_margin : -e_.sp_.offside_kick_margin;
      p.pos = e;
    }
  }
}

void Referee::offside_analyse() {
  if (!e_.sp_.use_offside) return;
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::KickOff_Left || pm == PlayMode::KickOff_Right) {
    if (e_.sp_.forbid_kick_off_offside) place_players_in_their_field();
    return;
  }
  if (pm == PlayMode::OffSide_Left || pm == PlayMode::OffSide_Right) {
    const Side offender = pm == PlayMode::OffSide_Left ? Side::Left : Side::Right;
    if (++after_offside_time_ > 30 - 5) clear_players_from_ball(offender);
    check_player_after_offside();
    if (after_offside_time_ > 30)
      e_.change_play_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }
  if (pm != PlayMode::PlayOn) n_candidates_ = 0;
}

// ---- FreeKickRef ----------------------------------------------------------------------------------------

void Referee::call_free_kick_fault(Side side, Vector2D pos) {
  pos = move_out_of_penalty(side, truncate_to_pitch(pos));
  e_.catcher_ = -1;
  e_.place_ball_for(side == Side::Left ? PlayMode::Free_Kick_Fault_Left : PlayMode::Free_Kick_Fault_Right,
                    opposite(side), pos);
  after_fk_fault_time_ = 0;
}

void Referee::free_kick_kick(const PlayerState& p) {
  const PlayMode pm = e_.pm_;
  const int i = idx(p);
  if (is_goal_kick(pm)) {
    const Side owner = pm == PlayMode::GoalKick_Left ? Side::Left : Side::Right;
    if (p.side != owner) {
      award_goal_kick(opposite(p.side), e_.ball_.pos);
      goal_kick_count_ = -1;
      kick_taken_ = false;
      return;
    }
    if (kick_taken_ && i == kick_taker_ && kick_taker_dashes_ != e_.players_[kick_taker_].count.dash &&
        e_.sp_.free_kick_faults) {
      e_.players_[kick_taker_].state |= state_bit::kFreeKickFault;
      call_free_kick_fault(p.side, e_.ball_.pos);
    }
    kick_taken_ = true;
    kick_taker_ = i;
    kick_taker_dashes_ = p.count.dash;
  } else if (pm == PlayMode::OffSide_Left || pm == PlayMode::OffSide_Right) {
    // nothing
  } else if (pm != PlayMode::PlayOn) {
    kick_taken_ = true;
    kick_taker_ = i;
    kick_taker_dashes_ = p.count.dash;
    e_.change_play_mode(PlayMode::PlayOn);
  } else if (kick_taken_) {
    if (kick_taker_ == i && e_.sp_.free_kick_faults) {
      if (p.count.dash > kick_taker_dashes_) {
        e_.players_[i].state |= state_bit::kFreeKickFault;
        call_free_kick_fault(p.side, e_.ball_.pos);
      }
    } else {
      kick_taken_ = false;
    }
  }
}

void Referee::free_kick_touch(const PlayerState& p) {
  const PlayMode pm = e_.pm_;
  if ((pm == PlayMode::GoalKick_Left && p.side != Side::Left) || (pm == PlayMode::GoalKick_Right && p.side != Side::Right)) {
    award_goal_kick(opposite(p.side), e_.ball_.pos);
    goal_kick_count_ = -1;
    kick_taken_ = false;
    return;
  }
  if (!kick_taken_) return;
  if (kick_taker_ == idx(p) && e_.sp_.free_kick_faults) {
    if (p.count.dash > kick_taker_dashes_) {
      e_.players_[kick_taker_].state |= state_bit::kFreeKickFault;
      call_free_kick_fault(p.side, e_.ball_.pos);
    }
  } else {
    kick_taken_ = false;
  }
}

void Referee::place_players_for_goal_kick() {
  const bool left = e_.pm_ == PlayMode::GoalKick_Left;
  const Side opp = left ? Side::Right : Side::Left;
  const double x0 = left ? -kHalfL : kHalfL - geom::kPenaltyAreaLength;
  const double x1 = left ? -kHalfL + geom::kPenaltyAreaLength : kHalfL;
  const double hy = geom::kPenaltyAreaWidth * 0.5;
  for (PlayerState& p : e_.players_) {
    if (!p.enabled || p.side != opp) continue;
    const double s = e_.type_of(p).player_size;
    const double l = x0 - s, r = x1 + s, t = -hy - s, b = hy + s;
    if (p.pos.x < l || p.pos.x > r || p.pos.y < t || p.pos.y > b) continue;
    Vector2D np = nearest_edge(p.pos, l, r, t, b);
    const double os = opp == Side::Left ? 1.0 : -1.0;
    if (np.x * os >= kHalfL) np.x = (kHalfL - geom::kPenaltyAreaLength - s) * os;
    p.pos = np;
  }
}

void Referee::free_kick_analyse() {
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::Free_Kick_Fault_Left || pm == PlayMode::Free_Kick_Fault_Right) {
    const Side offender = pm == PlayMode::Free_Kick_Fault_Left ? Side::Left : Side::Right;
    if (++after_fk_fault_time_ > 30 - 5) clear_players_from_ball(offender);
    if (after_fk_fault_time_ > 30)
      e_.change_play_mode(offender == Side::Left ? PlayMode::FreeKick_Right : PlayMode::FreeKick_Left);
    return;
  }
  if (pm == PlayMode::Back_Pass_Left || pm == PlayMode::Back_Pass_Right || pm == PlayMode::CatchFault_Left ||
      pm == PlayMode::CatchFault_Right)
    return;
  if (is_goal_kick(pm)) {
    place_players_for_goal_kick();
    e_.place_players_in_field();
    if (!in_penalty_area(Side::Neutral, e_.ball_.pos, e_.sp_.ball_size)) {
      e_.change_play_mode(PlayMode::PlayOn);
    } else if (!(kick_taken_ && e_.sp_.proper_goal_kicks)) {
      if (fk_timer_ > -1) --fk_timer_;
      if (fk_timer_ == 0) award_drop_ball(e_.ball_.pos);
    }
    return;
  }
  if (pm != PlayMode::PlayOn && pm != PlayMode::BeforeKickOff && pm != PlayMode::TimeOver && !is_stoppage(pm) &&
      (e_.ball_.vel.x != 0.0 || e_.ball_.vel.y != 0.0))
    e_.change_play_mode(PlayMode::PlayOn);
  e_.place_players_in_field();
  const bool after_goal = pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right;
  if (pm != PlayMode::PlayOn && pm != PlayMode::TimeOver && !is_goal_kick(pm) && (!is_stoppage(pm) || after_goal))
    clear_players_from_ball(opposite(e_.kick_off_side_));
  if (is_free_kick(pm)) {
    if (fk_timer_ > -1) --fk_timer_;
    if (fk_timer_ == 0) award_drop_ball(e_.ball_.pos);
  }
}

}  // namespace fs::sim
