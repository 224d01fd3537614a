// Player commands (rcssserver src/player.cpp: dash, turn, turn_neck, kick, tackle, goalieCatch, move, say,
// change_view, change_focus, pointto, attentionto) and the per-cycle slot rules.
#include <algorithm>
#include <cmath>

#include "fs/common/overloaded.h"
#include "fs/sim/engine.h"
#include "fs/sim/referee.h"

namespace fs::sim {

namespace {
/// Modes in which kicks and successful tackles have no effect on the ball (Player::kick / tackle): before
/// kick-off, time over and the stoppages except a catch fault.
bool kick_forbidden(PlayMode pm) {
  if (pm == PlayMode::CatchFault_Left || pm == PlayMode::CatchFault_Right) return false;
  return pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || is_stoppage(pm);
}
}  // namespace

CommandResult Engine::queue(Side side, int unum, const Command& c) {
  if (!find_player(side, unum)) return CommandResult::NoSuchPlayer;
  PlayerState& p = players_[index(side, unum)];
  const bool body_cmd = std::holds_alternative<cmd::Dash>(c) || std::holds_alternative<cmd::Turn>(c) ||
                        std::holds_alternative<cmd::Kick>(c) || std::holds_alternative<cmd::Tackle>(c) ||
                        std::holds_alternative<cmd::Catch>(c) || std::holds_alternative<cmd::Move>(c);
  if (body_cmd && p.command_done) return CommandResult::SlotTaken;
  return std::visit(
      Overloaded{
          [&](const cmd::Dash& d) { return do_dash(p, d); },
          [&](const cmd::Turn& t) { return do_turn(p, t); },
          [&](const cmd::TurnNeck& t) {
            if (p.turn_neck_done) return CommandResult::SlotTaken;
            p.neck = std::clamp(p.neck + std::clamp(t.moment, sp_.minneckmoment, sp_.maxneckmoment),
                                sp_.minneckang, sp_.maxneckang);
            ++p.count.turn_neck;
            p.turn_neck_done = true;
            return CommandResult::Executed;
          },
          [&](const cmd::Kick& k) { return do_kick(p, k); },
          [&](const cmd::Tackle& t) { return do_tackle(p, t); },
          [&](const cmd::Catch& k) { return do_catch(p, k); },
          [&](const cmd::Move& m) { return do_move(p, m); },
          [&](const cmd::ChangeView& v) {
            if (p.synch_see && v.quality != ViewQuality::High) return CommandResult::NotAllowed;
            p.view_width = v.width;
            p.view_quality = v.quality;
            ++p.count.change_view;
            return CommandResult::Executed;
          },
          [&](const cmd::Say& s) { return do_say(p, s); },
          [&](const cmd::PointTo& pt) { return do_pointto(p, pt); },
          [&](const cmd::AttentionTo& a) { return do_attentionto(p, a); },
          [&](const cmd::ChangeFocus& f) {
            const double half = p.visible_angle(sp_.visible_angle) * 0.5;
            p.focus_dist = std::clamp(p.focus_dist + f.moment_dist, 0.0, 40.0);
            p.focus_dir = std::clamp(normalize_deg(p.focus_dir + f.moment_dir), -half, half);
            ++p.count.change_focus;
            return CommandResult::Executed;
          },
      },
      c);
}

CommandResult Engine::do_dash(PlayerState& p, const cmd::Dash& d) {
  const PlayerType& t = type_of(p);
  double power = std::clamp(d.power, sp_.min_dash_power, sp_.max_dash_power);
  double dir = std::clamp(d.dir, sp_.min_dash_angle, sp_.max_dash_angle);
  if (sp_.dash_angle_step > 1.0e-10) dir = sp_.dash_angle_step * std::rint(dir / sp_.dash_angle_step);
  const bool back = power < 0.0;
  double need = back ? power * -2.0 : power;
  need = std::min(need, p.stamina + t.extra_stamina);
  p.stamina = std::max(0.0, p.stamina - need);
  power = back ? need / -2.0 : need;
  const double ad = std::fabs(dir);
  double dir_rate = ad > 90.0 ? sp_.back_dash_rate - (sp_.back_dash_rate - sp_.side_dash_rate) * (1.0 - (ad - 90.0) / 90.0)
                              : sp_.side_dash_rate + (1.0 - sp_.side_dash_rate) * (1.0 - ad / 90.0);
  dir_rate = std::clamp(dir_rate, 0.0, 1.0);
  double eff = std::fabs(p.effort * power * dir_rate * t.dash_power_rate);
  if (p.pos.y < 0.0)
    eff /= p.side == Side::Left ? sp_.slowness_on_top_for_left_team : sp_.slowness_on_top_for_right_team;
  if (back) dir += 180.0;
  p.accel += Vector2D::polar(eff, p.body + dir);
  p.dash_cycles = 1;
  ++p.count.dash;
  p.command_done = true;
  return CommandResult::Executed;
}

CommandResult Engine::do_turn(PlayerState& p, const cmd::Turn& t) {
  const double randp = sp_.player_rand * (p.side == Side::Left ? sp_.prand_factor_l : sp_.prand_factor_r);
  const double moment = std::clamp(t.moment, sp_.minmoment, sp_.maxmoment);
  const double r = drand(-randp, randp);
  p.body = normalize_deg(p.body + (1.0 + r) * moment / (1.0 + type_of(p).inertia_moment * p.vel.length()));
  ++p.count.turn;
  p.command_done = true;
  return CommandResult::Executed;
}

CommandResult Engine::do_kick(PlayerState& p, const cmd::Kick& k) {
  p.command_done = true;
  p.kick_cycles = 1;
  p.state |= state_bit::kKick;
  const double power = std::clamp(k.power, sp_.minpower, sp_.maxpower);
  const double dir = std::clamp(k.dir, sp_.minmoment, sp_.maxmoment);
  if (kick_forbidden(pm_)) {
    p.state |= state_bit::kKickFault;
    return CommandResult::NotAllowed;
  }
  if (!ball_kickable(p)) {
    p.state |= state_bit::kKickFault;
    referee_->failed_kick(p);
    return CommandResult::Failed;
  }
  const PlayerType& t = type_of(p);
  const Vector2D rel = ball_.pos - p.pos;
  const double dir_diff = std::fabs(normalize_deg(rel.dir_deg() - p.body));
  const double dist_ball = rel.length() - t.player_size - sp_.ball_size;
  const double eff = power * t.kick_power_rate * (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin);
  Vector2D accel = Vector2D::polar(eff, dir + p.body);
  // akiyama 2008 kick noise (player.cpp): pos_rate and speed_rate in [0.5, 1]
  const double pos_rate = 0.5 + 0.25 * (dir_diff / 180.0 + dist_ball / t.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (ball_.vel.length() / (sp_.ball_speed_max * sp_.ball_decay));
  const double krf = p.side == Side::Left ? sp_.kick_rand_factor_l : sp_.kick_rand_factor_r;
  const double max_rand = t.kick_rand * krf * (power / sp_.maxpower) * (pos_rate + speed_rate);
  accel += noise_vector(max_rand);
  catcher_ = -1;  // Stadium::kickTaken
  ball_.accel += accel;
  ++p.count.kick;
  referee_->kick_taken(p, accel.length());
  return CommandResult::Executed;
}

CommandResult Engine::do_tackle(PlayerState& p, const cmd::Tackle& c) {
  p.command_done = true;
  p.tackle_cycles = sp_.tackle_cycles;
  ++p.count.tackle;
  const Vector2D rel = (ball_.pos - p.pos).rotated(-p.body);
  const double tdist = rel.x > 0.0 ? sp_.tackle_dist : sp_.tackle_back_dist;
  if (std::fabs(tdist) <= 1.0e-5) {
    p.state |= state_bit::kTackleFault;
    referee_->failed_tackle(p);
    return CommandResult::Failed;
  }
  double exponent = sp_.tackle_exponent;
  bool foul = false;
  if (c.foul) {  // an intentional foul only counts (and uses foul_exponent) when an opponent controls the ball
    for (const PlayerState& o : players_)
      if (o.enabled && o.side != p.side && ball_kickable(o)) {
        foul = true;
        exponent = sp_.foul_exponent;
        break;
      }
  }
  const double prob = std::pow(std::fabs(rel.x) / tdist, exponent) + std::pow(std::fabs(rel.y) / sp_.tackle_width, exponent);
  if (prob >= 1.0 || drand(0.0, 1.0) >= 1.0 - prob) {
    p.state |= prob < 1.0 ? (state_bit::kTackle | state_bit::kTackleFault) : state_bit::kTackleFault;
    referee_->failed_tackle(p);
    return CommandResult::Failed;
  }
  p.state |= state_bit::kTackle;
  if (kick_forbidden(pm_)) return CommandResult::Executed;
  if (foul) p.tackle_cycles = 0;  // the fouling tackler is not frozen
  const double angle = std::clamp(c.dir, sp_.minmoment, sp_.maxmoment);
  double eff = (sp_.max_back_tackle_power +
                (sp_.max_tackle_power - sp_.max_back_tackle_power) * (1.0 - std::fabs(angle) / 180.0)) *
               sp_.tackle_power_rate;
  eff *= 1.0 - 0.5 * (std::fabs(rel.dir_deg()) / 180.0);
  Vector2D accel = Vector2D::polar(eff, angle + p.body);
  const double pos_rate = 0.5 + 0.5 * (1.0 - prob);
  const double speed_rate = 0.5 + 0.5 * (ball_.vel.length() / (sp_.ball_speed_max * sp_.ball_decay));
  accel += noise_vector(type_of(p).kick_rand * sp_.tackle_rand_factor * (pos_rate + speed_rate));
  catcher_ = -1;  // Stadium::tackleTaken
  ball_.accel += accel;
  referee_->tackle_taken(p, accel.length());
  referee_->foul_check(p, foul);
  return CommandResult::Executed;
}

CommandResult Engine::do_catch(PlayerState& p, const cmd::Catch& k) {
  const double dir = std::clamp(k.dir, sp_.min_catch_angle, sp_.max_catch_angle);
  p.command_done = true;
  p.state |= state_bit::kCatch;
  if (!p.goalie || p.catch_ban > 0 || pm_ != PlayMode::PlayOn) {
    p.state |= state_bit::kCatchFault;
    return CommandResult::NotAllowed;
  }
  p.catch_ban = sp_.catch_ban_cycle;
  const PlayerType& t = type_of(p);
  const double delta = sp_.catchable_area_l * (t.catchable_area_l_stretch - 1.0);
  const double l_max = sp_.catchable_area_l + delta, l_min = sp_.catchable_area_l - delta;
  const double catch_angle = p.body + dir;
  const Vector2D rel = (ball_.pos - p.pos).rotated(-catch_angle);
  const double hw = sp_.catchable_area_w * 0.5;
  const auto in_area = [&](double len) { return rel.x >= 0.0 && rel.x <= len && std::fabs(rel.y) <= hw; };
  if (!in_area(l_max)) {
    p.state |= state_bit::kCatchFault;
    return CommandResult::Failed;
  }
  double prob = sp_.catch_probability;
  if (!in_area(l_min))
    prob = std::clamp(sp_.catch_probability - sp_.catch_probability * ((rel.x - l_min) / (l_max - l_min)), 0.0, 1.0);
  const bool success = drand(0.0, 1.0) < prob;
  ++p.count.catch_;
  p.goalie_moves_since_catch = 0;
  const int pi = player_index(p);
  if (success) {
    Vector2D to_ball = ball_.pos - p.pos;
    to_ball = to_ball.with_length(to_ball.length() - sp_.ball_size - t.player_size);
    p.pos += to_ball;
    p.body = to_ball.dir_deg();
    p.vel = {};
    // Stadium::ballCaught
    announce(p.side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
    collisions();
    referee_->ball_touched(p);
    referee_->ball_caught(p);
    if (pm_ == PlayMode::FreeKick_Left || pm_ == PlayMode::FreeKick_Right) catcher_ = pi;
    return CommandResult::Executed;
  }
  p.state |= state_bit::kCatchFault;
  // Stadium::ballPunched: the ball's velocity is mirrored at the catch direction
  const Vector2D v = ball_.vel.rotated(-catch_angle);
  const Vector2D nv = Vector2D{-v.x, v.y}.rotated(catch_angle);
  ball_.accel += nv - ball_.vel;
  referee_->ball_touched(p);
  referee_->ball_punched(p);
  return CommandResult::Failed;
}

CommandResult Engine::do_move(PlayerState& p, const cmd::Move& m) {
  const double s = p.sign();
  if (pm_ == PlayMode::BeforeKickOff || pm_ == PlayMode::AfterGoal_Left || pm_ == PlayMode::AfterGoal_Right) {
    p.pos = {m.x * s, m.y * s};
    collisions();
  } else if ((pm_ == PlayMode::FreeKick_Left || pm_ == PlayMode::FreeKick_Right) && catcher_ == player_index(p)) {
    if (sp_.goalie_max_moves >= 0 && p.goalie_moves_since_catch >= sp_.goalie_max_moves)
      return CommandResult::NotAllowed;  // rcssserver replies (error too_many_moves)
    p.pos = {m.x * s, m.y * s};
    ++p.goalie_moves_since_catch;
  } else {
    return CommandResult::NotAllowed;
  }
  p.command_done = true;
  ++p.count.move;
  return CommandResult::Executed;
}

CommandResult Engine::do_say(PlayerState& p, const cmd::Say& s) {
  if (static_cast<int>(s.message.size()) > sp_.say_msg_size) return CommandResult::NotAllowed;
  says_now_.push_back(SayMessage{time_, player_index(p), p.pos, s.message});
  ++p.count.say;
  return CommandResult::Executed;
}

CommandResult Engine::do_pointto(PlayerState& p, const cmd::PointTo& c) {
  if (!c.on) {
    p.arm.expires_cycles = 0;
    ++p.count.pointto;
    return CommandResult::Executed;
  }
  if (p.arm.movable_cycles > 0) return CommandResult::NotAllowed;
  p.arm.target = p.pos + Vector2D::polar(c.dist, p.body + p.neck + c.dir);
  p.arm.movable_cycles = sp_.point_to_ban;
  p.arm.expires_cycles = sp_.point_to_duration;
  ++p.count.pointto;
  return CommandResult::Executed;
}

CommandResult Engine::do_attentionto(PlayerState& p, const cmd::AttentionTo& a) {
  if (!a.on) {
    p.attention.reset();
    ++p.count.attentionto;
    return CommandResult::Executed;
  }
  Side s = Side::Left;
  switch (a.team) {
    case TeamRef::Our: s = p.side; break;
    case TeamRef::Opp: s = p.side == Side::Left ? Side::Right : Side::Left; break;
    case TeamRef::Left: s = Side::Left; break;
    case TeamRef::Right: s = Side::Right; break;
  }
  if (!find_player(s, a.unum) || (s == p.side && a.unum == p.unum)) return CommandResult::NotAllowed;
  p.attention = std::make_pair(s, a.unum);
  ++p.count.attentionto;
  return CommandResult::Executed;
}

}  // namespace fs::sim
