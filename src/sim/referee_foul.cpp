// Fouls from tackles and cards (rcssserver src/referee.cpp Referee::checkFoul, FoulRef).
#include <cmath>
#include <string>

#include "fs/sim/engine.h"
#include "fs/sim/referee.h"

namespace fs::sim {

void Referee::foul_check(const PlayerState& tackler, bool intentional) {
  const PlayMode pm = e_.pm_;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver) return;
  const PlayerType& tt = e_.type_of(tackler);
  const Vector2D ball = e_.ball_.pos;
  const double ball_dist2 = (ball - tackler.pos).length_sq();
  const double ball_angle = (ball - tackler.pos).dir_deg();
  bool charge = false, yellow = false, red = false;
  for (PlayerState& p : e_.players_) {
    if (!p.enabled || p.side == tackler.side || !e_.ball_kickable(p)) continue;
    bool pre_check = false;
    if (intentional) {
      // the victim is frozen (Player::setFoulCharged) whether or not the referee sees it
      p.foul_cycles = e_.sp_.foul_cycles;
      p.command_done = true;
      p.state |= state_bit::kFoulCharged;
      if (e_.drand(0.0, 1.0) < tt.foul_detect_probability) pre_check = charge = true;
    }
    if (p.dash_cycles <= 0) continue;  // only a dashing ball holder is charged
    Vector2D rel = p.pos - tackler.pos;
    if (rel.length_sq() > ball_dist2) continue;
    rel = rel.rotated(-ball_angle);
    if (rel.x < 0.0 || std::fabs(rel.y) > e_.type_of(p).player_size + tt.player_size) continue;
    if (std::fabs(normalize_deg(p.body - ball_angle)) > 90.0) continue;
    if (intentional) {
      if (pre_check) {
        yellow = true;
        if (e_.drand(0.0, 1.0) < e_.sp_.red_card_probability) { yellow = false; red = true; }
      }
    } else if (e_.drand(0.0, 1.0) < tt.foul_detect_probability) {
      charge = true;
      if (e_.drand(0.0, 1.0) < e_.sp_.red_card_probability) yellow = true;
    }
  }
  if (!charge && !yellow && !red) return;
  call_foul(tackler);
  PlayerState& t = e_.players_[idx(tackler)];
  const std::string who = std::string(t.side == Side::Left ? "l_" : "r_") + std::to_string(t.unum);
  if (red || (yellow && t.card == 1)) {
    if (yellow) e_.announce("yellow_card_" + who);
    e_.announce("red_card_" + who);
    e_.red_card(t);
  } else if (yellow) {
    e_.announce("yellow_card_" + who);
    t.card = 1;
  }
}

void Referee::call_foul(const PlayerState& tackler) {
  Vector2D pos = move_out_of_goal_area(Side::Neutral, truncate_to_pitch(tackler.pos));
  e_.catcher_ = -1;
  const bool left = tackler.side == Side::Left;
  pos = move_out_of_penalty(left ? Side::Right : Side::Left, pos);
  e_.place_ball_for(left ? PlayMode::Foul_Charge_Left : PlayMode::Foul_Charge_Right, left ? Side::Right : Side::Left,
                    pos);
  ++e_.players_[idx(tackler)].fouls;
  after_foul_time_ = 0;
}

void Referee::foul_analyse() {
  const PlayMode pm = e_.pm_;
  const bool left = pm == PlayMode::Foul_Charge_Left || pm == PlayMode::Foul_Push_Left;
  const bool right = pm == PlayMode::Foul_Charge_Right || pm == PlayMode::Foul_Push_Right;
  if (!left && !right) return;
  const Side offender = left ? Side::Left : Side::Right;
  if (++after_foul_time_ > 30 - 5) clear_players_from_ball(offender);  // AFTER_FOUL_WAIT, CLEAR_PLAYER_TIME
  if (after_foul_time_ > 30) {
    const bool in_area = in_penalty_area(offender, e_.ball_.pos, e_.sp_.ball_size);
    if (left) e_.change_play_mode(in_area ? PlayMode::IndFreeKick_Right : PlayMode::FreeKick_Right);
    else e_.change_play_mode(in_area ? PlayMode::IndFreeKick_Left : PlayMode::FreeKick_Left);
  }
}

}  // namespace fs::sim
