// Engine: construction, players, the simulation step and object motion (rcssserver src/stadium.cpp Stadium::step,
// incMovableObjects, collisions; src/object.cpp MPObject::_inc; src/player.cpp updateStamina).
#include "fs/sim/engine.h"

#include <algorithm>
#include <cmath>

#include "fs/sim/referee.h"

namespace fs::sim {

void Engine::red_card(PlayerState& p) {
  // rcssserver Player::redCard / discard: the player leaves the field
  p.card = 2;
  p.enabled = false;
  p.pos = {-3.0 * p.unum * p.sign(), -37.0};
  p.vel = {};
  p.accel = {};
  if (catcher_ == player_index(p)) catcher_ = -1;
}

double PlayerState::visible_angle(double base) const {
  // rcssserver Player::change_view / synch_see: synch_see widths are 2/3, 4/3 and 2 times visible_angle.
  switch (view_width) {
    case ViewWidth::Narrow: return synch_see ? base * 2.0 / 3.0 : base / 2.0;
    case ViewWidth::Normal: return synch_see ? base * 4.0 / 3.0 : base;
    case ViewWidth::Wide: return base * 2.0;
  }
  return base;
}

Status EngineOptions::validate() const {
  if (auto_kick_off_wait < -1)
    return Error{"EngineOptions.auto_kick_off_wait = " + std::to_string(auto_kick_off_wait) + ": must be >= -1"};
  for (std::size_t i = 0; i < player_types.size(); ++i) {
    const PlayerType& t = player_types[i];
    if (t.id != static_cast<int>(i))
      return Error{"EngineOptions.player_types[" + std::to_string(i) + "].id = " + std::to_string(t.id) +
                   ": ids must equal their index"};
    if (!(t.player_decay >= 0.0 && t.player_decay < 1.0) || !(t.player_size > 0.0))
      return Error{"EngineOptions.player_types[" + std::to_string(i) + "]: player_decay must be in [0,1) and "
                   "player_size > 0"};
  }
  return ok_status();
}

Engine::Engine(const rcss::ServerParam& sp, EngineOptions opt)
    : sp_(sp), opt_(std::move(opt)), rng_(opt_.seed) {
  const Status st = opt_.validate();
  FS_DEMAND(st.ok());
  types_ = opt_.player_types.empty() ? std::vector<PlayerType>{default_player_type(sp_)} : opt_.player_types;
  for (int i = 0; i < 2 * kMaxPlayers; ++i) {
    players_[i].side = i < kMaxPlayers ? Side::Left : Side::Right;
    players_[i].unum = i % kMaxPlayers + 1;
    players_[i].pos = {-3.0 * players_[i].unum * players_[i].sign(), -37.0};  // where rcssserver parks them
    players_[i].synch_see = false;  // shown as (v h 90) while not connected
  }
  for (int i = 0; i <= kBallIndex; ++i) order_[i] = i;
  referee_ = std::make_unique<Referee>(*this);
  kick_off_wait_ = opt_.auto_kick_off_wait;
  referee_msgs_.reserve(16);
  says_now_.reserve(2 * kMaxPlayers);
  says_deliver_.reserve(2 * kMaxPlayers);
}

Engine::~Engine() = default;

int Engine::half_time_cycles() const {
  return sp_.simulator_step > 0 ? sp_.half_time * 1000 / sp_.simulator_step : sp_.half_time * 10;
}

void Engine::set_team_name(Side side, std::string name) { (side == Side::Left ? team_l_ : team_r_) = std::move(name); }

Result<int> Engine::add_player(Side side, bool goalie, int unum) {
  if (side == Side::Neutral) return Error{"add_player: side must be left or right"};
  const int base = side == Side::Left ? 0 : kMaxPlayers;
  if (unum == 0) {
    for (int u = 1; u <= kMaxPlayers; ++u)
      if (!players_[base + u - 1].enabled) { unum = u; break; }
    if (unum == 0) return Error{"add_player: team is full (11 players)"};
  }
  if (unum < 1 || unum > kMaxPlayers) return Error{"add_player: unum " + std::to_string(unum) + " not in 1..11"};
  PlayerState& p = players_[base + unum - 1];
  if (p.enabled) return Error{"add_player: unum " + std::to_string(unum) + " already on the field"};
  if (goalie)
    for (int i = base; i < base + kMaxPlayers; ++i)
      if (players_[i].enabled && players_[i].goalie) return Error{"add_player: the team already has a goalie"};
  p = PlayerState{};
  p.enabled = true;
  p.side = side;
  p.unum = unum;
  p.goalie = goalie;
  p.type = 0;
  p.pos = {-3.0 * unum * p.sign(), -37.0};
  p.stamina = sp_.stamina_max;
  p.effort = types_[0].effort_max;
  p.recovery = sp_.recover_init;
  p.capacity = sp_.stamina_capacity;
  p.hear_capacity_mate = p.hear_capacity_opp = sp_.hear_max;
  p.kick_cycles = -1;
  p.last_state = state_bit::kStand | (goalie ? state_bit::kGoalie : 0u);
  return unum;
}

void Engine::remove_player(Side side, int unum) {
  if (unum < 1 || unum > kMaxPlayers || side == Side::Neutral) return;
  const int i = index(side, unum);
  players_[i].enabled = false;
  players_[i].last_state = 0;
  if (catcher_ == i) catcher_ = -1;
}

Status Engine::change_player_type(Side side, int unum, int type) {
  if (type < 0 || type >= static_cast<int>(types_.size()))
    return Error{"change_player_type: type " + std::to_string(type) + " out of range"};
  const PlayerState* cp = find_player(side, unum);
  if (!cp) return Error{"change_player_type: no such player"};
  PlayerState& p = players_[index(side, unum)];
  // a substitute enters fresh (rcssserver Player::substitute)
  p.type = type;
  p.stamina = sp_.stamina_max;
  p.recovery = 1.0;
  p.effort = types_[type].effort_max;
  p.capacity = sp_.stamina_capacity;
  return ok_status();
}

const PlayerState* Engine::find_player(Side side, int unum) const {
  if (side == Side::Neutral || unum < 1 || unum > kMaxPlayers) return nullptr;
  const PlayerState& p = players_[index(side, unum)];
  return p.enabled ? &p : nullptr;
}

void Engine::place_ball(Vector2D pos, Vector2D vel) {
  ball_.pos = pos;
  ball_.vel = vel;
  ball_.accel = {};
}

Status Engine::place_player(Side side, int unum, Vector2D pos, std::optional<double> body, Vector2D vel) {
  if (!find_player(side, unum)) return Error{"place_player: no such player"};
  PlayerState& p = players_[index(side, unum)];
  p.pos = pos;
  p.vel = vel;
  p.accel = {};
  if (body) p.body = normalize_deg(*body);
  return ok_status();
}

Status Engine::set_stamina(Side side, int unum, double stamina, double effort, double recovery, double capacity) {
  if (!find_player(side, unum)) return Error{"set_stamina: no such player"};
  PlayerState& p = players_[index(side, unum)];
  p.stamina = stamina;
  p.effort = effort;
  p.recovery = recovery;
  p.capacity = capacity;
  return ok_status();
}

double Engine::drand(double lo, double hi) {
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

Vector2D Engine::noise_vector(double max_len) {
  const double r = drand(0.0, max_len);
  const double th = drand(-180.0, 180.0);
  return Vector2D::polar(r, th);
}

bool Engine::ball_kickable(const PlayerState& p) const {
  const double ka = kickable_area(type_of(p), sp_);
  return (ball_.pos - p.pos).length_sq() <= ka * ka;
}

void Engine::announce(std::string_view text) {
  RefereeMessage m{time_, std::string(text)};
  if (referee_listener_) referee_listener_(m);
  referee_msgs_.push_back(std::move(m));
}

void Engine::coach_say(CoachId from, std::string text) { coach_now_.emplace_back(from, std::move(text)); }

Status Engine::set_synch_see(Side side, int unum, bool on) {
  if (!find_player(side, unum)) return Error{"set_synch_see: no such player"};
  PlayerState& p = players_[index(side, unum)];
  p.synch_see = on;
  if (on) p.view_quality = ViewQuality::High;
  return ok_status();
}

void Engine::take_referee_messages(std::vector<RefereeMessage>& out) {
  out.clear();
  out.swap(referee_msgs_);
}

void Engine::change_play_mode(PlayMode pm) {
  // rcssserver Stadium::changePlayMode: referees react, kick-off side follows the mode, announce.
  pm_ = pm;
  referee_->play_mode_change(pm);
  switch (pm) {
    case PlayMode::KickOff_Left: case PlayMode::KickIn_Left: case PlayMode::FreeKick_Left:
    case PlayMode::IndFreeKick_Left: case PlayMode::CornerKick_Left: case PlayMode::GoalKick_Left:
    case PlayMode::Illegal_Defense_Right:
      kick_off_side_ = Side::Left;
      break;
    case PlayMode::KickOff_Right: case PlayMode::KickIn_Right: case PlayMode::FreeKick_Right:
    case PlayMode::IndFreeKick_Right: case PlayMode::CornerKick_Right: case PlayMode::GoalKick_Right:
    case PlayMode::Illegal_Defense_Left:
      kick_off_side_ = Side::Right;
      break;
    case PlayMode::Drop_Ball:
      kick_off_side_ = Side::Neutral;
      break;
    default:
      break;
  }
  if (pm == PlayMode::PlayOn) last_playon_start_ = time_;
  if (pm != PlayMode::AfterGoal_Left && pm != PlayMode::AfterGoal_Right) announce(rcss::to_string(pm));
}

void Engine::place_ball_side(Side side, Vector2D pos) {
  ball_.pos = pos;
  ball_.vel = {};
  ball_.accel = {};
  kick_off_side_ = side;
}

void Engine::place_ball_for(PlayMode pm, Side side, Vector2D pos) {
  place_ball_side(side, pos);
  change_play_mode(pm);
}

void Engine::recover_all() {
  for (PlayerState& p : players_) {
    if (!p.enabled) continue;
    p.stamina = sp_.stamina_max;
    p.recovery = 1.0;
    p.effort = type_of(p).effort_max;
    p.capacity = sp_.stamina_capacity;
    p.hear_capacity_mate = p.hear_capacity_opp = sp_.hear_max;
  }
}

void Engine::drop_ball(Vector2D pos) { referee_->award_drop_ball(pos); }

void Engine::award_free_kick(Side side, Vector2D pos) {
  catcher_ = -1;
  referee_->award_free_kick(side, pos);
}

void Engine::kick_off() {
  // rcssserver Stadium::kickOff
  if (pm_ != PlayMode::BeforeKickOff) return;
  const int ht = half_time_cycles();
  const int normal = ht * sp_.nr_normal_halfs;
  const int eht = sp_.simulator_step > 0 ? sp_.extra_half_time * 1000 / sp_.simulator_step : 0;
  if (!(ht <= 0 || (time_ <= normal && time_ % ht == 0) || (time_ > normal && eht > 0 && (time_ - normal) % eht == 0)))
    return;
  int cur = time_, half = ht;
  if (cur > normal) { cur -= normal; half = eht; }
  const bool left = half <= 0 || (cur / half) % 2 == 0;
  if (sp_.nr_normal_halfs >= 0 && time_ < normal) recover_all();
  place_ball_side(left ? Side::Left : Side::Right, {0.0, 0.0});
  change_play_mode(left ? PlayMode::KickOff_Left : PlayMode::KickOff_Right);
}

void Engine::call_half_time(Side side, int count) {
  // rcssserver Stadium::callHalfTime
  catcher_ = -1;
  place_ball_side(side, {0.0, 0.0});
  change_play_mode(PlayMode::BeforeKickOff);
  const int ht = half_time_cycles();
  const int eht = sp_.simulator_step > 0 ? sp_.extra_half_time * 1000 / sp_.simulator_step : 0;
  if (count < sp_.nr_normal_halfs) time_ = ht * count;
  else time_ = ht * sp_.nr_normal_halfs + eht * (count - sp_.nr_normal_halfs);
  if (count == sp_.nr_normal_halfs)
    for (PlayerState& p : players_)
      if (p.enabled) p.capacity = sp_.stamina_capacity;
}

void Engine::place_players_in_field() {
  const double mx = geom::kPitchLength * 0.5 + geom::kPitchMargin;
  const double my = geom::kPitchWidth * 0.5 + geom::kPitchMargin;
  for (PlayerState& p : players_) {
    if (!p.enabled) continue;
    if (std::fabs(p.pos.x) <= mx && std::fabs(p.pos.y) <= my) continue;
    // rcssserver RArea::nearestEdge on the pitch + margin rectangle
    if (std::min(std::fabs(p.pos.x + mx), std::fabs(p.pos.x - mx)) <
        std::min(std::fabs(p.pos.y + my), std::fabs(p.pos.y - my)))
      p.pos = {std::fabs(p.pos.x + mx) < std::fabs(p.pos.x - mx) ? -mx : mx, std::clamp(p.pos.y, -my, my)};
    else
      p.pos = {std::clamp(p.pos.x, -mx, mx), std::fabs(p.pos.y + my) < std::fabs(p.pos.y - my) ? -my : my};
    p.vel = {};
    p.accel = {};
  }
}

void Engine::step() {
  // rcssserver Player::resetCommandFlags / incArmAge
  for (PlayerState& p : players_) {
    if (p.kick_cycles >= 0) --p.kick_cycles;
    if (p.dash_cycles > 0) --p.dash_cycles;
    p.kicked_this_cycle = p.kick_cycles == 0;
    if (p.tackle_cycles > 0) --p.tackle_cycles;
    if (p.foul_cycles > 0) --p.foul_cycles;
    p.command_done = p.kick_cycles > 0 || p.tackle_cycles > 0 || p.foul_cycles > 0;
    p.turn_neck_done = false;
    if (p.arm.movable_cycles > 0) --p.arm.movable_cycles;
    if (p.arm.expires_cycles > 0) --p.arm.expires_cycles;
    p.collided_ball = p.collided_player = p.collided_post = false;
  }

  if (pm_ == PlayMode::BeforeKickOff) {
    for (PlayerState& p : players_) { p.vel = {}; p.accel = {}; }  // Player::turnImpl
    ++stoppage_time_;
    referee_->analyse();
  } else if (is_stoppage(pm_)) {
    const PlayMode before = pm_;
    catcher_ = -1;
    inc_movable_objects();
    ++stoppage_time_;
    referee_->analyse();
    if (before != pm_) { ++time_; stoppage_time_ = 0; }
  } else if (pm_ != PlayMode::TimeOver) {
    inc_movable_objects();
    ++time_;
    stoppage_time_ = 0;
    referee_->analyse();
  } else {
    ++stoppage_time_;
  }

  for (PlayerState& p : players_) {
    if (!p.enabled) continue;
    update_stamina(p);
    p.hear_capacity_mate = std::min(p.hear_capacity_mate + sp_.hear_inc, sp_.hear_max);
    p.hear_capacity_opp = std::min(p.hear_capacity_opp + sp_.hear_inc, sp_.hear_max);
    if (p.catch_ban > 0) --p.catch_ban;
  }

  for (PlayerState& p : players_) {
    p.last_state = p.enabled ? (state_bit::kStand | (p.goalie ? state_bit::kGoalie : 0u) | p.state |
                                (p.card == 1 ? state_bit::kYellowCard : 0u) | (p.card == 2 ? state_bit::kRedCard : 0u))
                             : 0u;
    p.state = 0;
  }
  ++cycle_;

  says_deliver_.swap(says_now_);
  says_now_.clear();
  coach_deliver_.swap(coach_now_);
  coach_now_.clear();

  // rcssserver Stadium::checkAutoMode (kick-off part)
  if (opt_.auto_kick_off_wait >= 0) {
    if (pm_ == PlayMode::BeforeKickOff) {
      if (kick_off_wait_ > 0) --kick_off_wait_;
      if (kick_off_wait_ <= 0) kick_off();
    } else {
      kick_off_wait_ = opt_.auto_kick_off_wait;
    }
  }
}

void Engine::inc_movable_objects() {
  for (int i = kBallIndex; i > 0; --i) std::swap(order_[i], order_[static_cast<int>(rng_() % (i + 1))]);
  for (int k = 0; k <= kBallIndex; ++k) {
    const int i = order_[k];
    if (i == kBallIndex || players_[i].enabled) move_object(i);
  }
  collisions();
  if (catcher_ >= 0) {
    const PlayerState& c = players_[catcher_];
    ball_.pos = c.pos + Vector2D::polar(type_of(c).player_size + sp_.ball_size, c.body);
  }
}

void Engine::update_stamina(PlayerState& p) {
  // rcssserver Player::updateStamina
  const PlayerType& t = type_of(p);
  if (p.stamina <= sp_.recover_dec_thr * sp_.stamina_max) {
    if (p.recovery > sp_.recover_min) p.recovery -= sp_.recover_dec;
    if (p.recovery < sp_.recover_min) p.recovery = sp_.recover_min;
  }
  if (p.stamina <= sp_.effort_dec_thr * sp_.stamina_max) {
    if (p.effort > t.effort_min) p.effort -= sp_.effort_dec;
    if (p.effort < t.effort_min) p.effort = t.effort_min;
  }
  if (p.stamina >= sp_.effort_inc_thr * sp_.stamina_max && p.effort < t.effort_max)
    p.effort = std::min(p.effort + sp_.effort_inc, t.effort_max);
  double inc = std::min(p.recovery * t.stamina_inc_max, sp_.stamina_max - p.stamina);
  if (sp_.stamina_capacity >= 0.0 && inc > p.capacity) inc = p.capacity;
  p.stamina = std::min(p.stamina + inc, sp_.stamina_max);
  if (sp_.stamina_capacity >= 0.0) p.capacity = std::max(0.0, p.capacity - inc);
}

}  // namespace fs::sim
