#include "fs/world/world_model.h"

#include <algorithm>
#include <cmath>

#include "fs/world/localization.h"

namespace fs::world {

namespace {

// Relative velocity of an object seen at (dist, global dir) from the server's dist/dir change fields
// (rcssserver visualsenderplayer.cpp: distchg is the radial rate, dirchg the angular rate in deg).
Vector2D relative_velocity(double dist, double dir_deg, double dist_chg, double dir_chg) {
  const Vector2D e = Vector2D::polar(1.0, dir_deg);
  const Vector2D n{-e.y, e.x};
  return e * dist_chg + n * (dir_chg * kDegToRad * dist);
}

}  // namespace

WorldModel::WorldModel(WorldModelOptions options) : options_(options) {
  landmarks_.reserve(64);
  unknown_players_.reserve(22);
}

void WorldModel::on_init(SideId side, int unum, rcss::PlayMode mode, const std::string& team_name, bool goalie) {
  side_ = side;
  if (unum > 0) unum_ = unum;
  team_name_ = team_name;
  goalie_ = goalie;
  game_mode_ = GameMode::from(mode);
  if (unum_ >= 1 && unum_ <= 11) {
    teammates_[unum_].unum = unum_;
    teammates_[unum_].goalie = goalie_;
    teammates_[unum_].teammate = true;
  }
}

void WorldModel::change_self_type(int type_id) {
  for (const auto& t : player_types_)
    if (t.id == type_id) self_type_ = t;
}

void WorldModel::update_body(const BodyPercept& b) {
  ++cycle_;
  time_ = b.time;
  view_width_ = b.view_width;
  self_.stamina = b.stamina;
  self_.effort = b.effort;
  self_.tackle_expires = b.tackle_expires;

  // Turn: rcssserver player.cpp turn(): moment / (1 + inertia_moment * |vel|), with the velocity at the time of
  // the command (the previous cycle's estimate). The random factor is corrected by the next see.
  if (have_body_ && b.turn_count > last_turn_count_ && pending_turn_) {
    self_.body = normalize_deg(self_.body + *pending_turn_ / (1.0 + self_type_.inertia_moment * self_.vel.length()));
  }
  self_.neck = b.neck;
  self_.vel = Vector2D::polar(b.speed, self_.head() + b.speed_dir);

  const bool moved = have_body_ && b.move_count > last_move_count_ && pending_move_;
  if (moved) {
    self_.pos = *pending_move_;
    self_.vel = {};
    self_.pos_count = 0;
  } else {
    // The step moved us by the velocity before decay: vel_now = vel_step * decay (object.cpp _inc).
    if (self_.pos && have_body_) *self_.pos += self_.vel / std::max(self_type_.player_decay, 1e-3);
    ++self_.pos_count;
  }

  if (ball_.pos) {
    if (game_mode_.type == GameType::PlayOn) {
      *ball_.pos += ball_.vel;
      ball_.vel *= sp_.ball_decay;
    } else {
      ball_.vel = {};
    }
  }
  ++ball_.pos_count;
  ++ball_.vel_count;
  age_players();

  pending_turn_.reset();
  pending_move_.reset();
  last_turn_count_ = b.turn_count;
  last_move_count_ = b.move_count;
  have_body_ = true;

  if (unum_ >= 1 && unum_ <= 11) {
    auto& me = teammates_[unum_];
    me.pos = self_.pos;
    me.vel = self_.vel;
    me.body = self_.body;
    me.pos_count = self_.pos_count;
  }
}

void WorldModel::age_players() {
  for (auto* team : {&teammates_, &opponents_}) {
    for (auto& p : *team) {
      if (!p.pos) continue;
      ++p.pos_count;
      *p.pos += p.vel;
      p.vel *= sp_.player_decay;
      if (p.pos_count > options_.forget_player_cycles) p.pos.reset();
    }
  }
}

void WorldModel::update_see(const SeePercept& see) {
  last_see_cycle_ = cycle_;
  if (!using_fullstate()) {
    landmarks_.clear();
    for (const auto& f : see.flags) landmarks_.push_back({to_own(f.global_pos), f.dist, f.dir});
    const std::optional<double> hint =
        self_.pos_count < 1000 ? std::optional<double>(self_.head()) : std::nullopt;
    if (auto pose = localize(landmarks_, hint)) {
      self_.pos = pose->pos;
      self_.body = normalize_deg(pose->head_dir - self_.neck);
      self_.pos_count = 0;
      self_.localization_rms_dir = pose->rms_dir;
      if (unum_ >= 1 && unum_ <= 11) {
        teammates_[unum_].pos = self_.pos;
        teammates_[unum_].body = self_.body;
        teammates_[unum_].pos_count = 0;
      }
    }
  }
  if (!self_.pos) return;
  const double head = self_.head();

  if (see.ball && see.ball->dist && !using_fullstate()) {
    const double gdir = head + see.ball->dir;
    const Vector2D pos = *self_.pos + Vector2D::polar(*see.ball->dist, gdir);
    if (game_mode_.type != GameType::PlayOn) {
      ball_.vel = {};
      ball_.vel_count = 0;
    } else if (see.ball->dist_chg && see.ball->dir_chg) {
      ball_.vel = self_.vel + relative_velocity(*see.ball->dist, gdir, *see.ball->dist_chg, *see.ball->dir_chg);
      ball_.vel_count = 0;
    } else if (ball_.seen_pos && ball_.vel_count > 1) {
      // Differencing two positions: p1 = p0 + v0 (1 - d^k) / (1 - d), v_now = v0 d^k.
      const int k = cycle_ - ball_.seen_pos_cycle;
      if (k >= 1 && k <= 3) {
        const double d = sp_.ball_decay;
        const Vector2D v0 = (pos - *ball_.seen_pos) * ((1.0 - d) / (1.0 - std::pow(d, k)));
        ball_.vel = v0 * std::pow(d, k);
        ball_.vel_count = k;
      }
    }
    ball_.pos = pos;
    ball_.pos_count = 0;
    ball_.seen_pos = pos;
    ball_.seen_pos_cycle = cycle_;
  }
  if (!using_fullstate()) update_players_from_see(see, head);
}

PlayerObject* WorldModel::match_player(std::array<PlayerObject, 12>& team, const Vector2D& pos) {
  PlayerObject* best = nullptr;
  double best_d = 1e9;
  for (int u = 1; u <= 11; ++u) {
    auto& p = team[u];
    if (&team == &teammates_ && u == unum_) continue;
    if (!p.pos || p.pos_count == 0) continue;
    const double d = p.pos->dist(pos);
    const double reach = 1.2 * p.pos_count + 2.0;  // a player runs at most ~1 m per cycle
    if (d < reach && d < best_d) {
      best_d = d;
      best = &p;
    }
  }
  return best;
}

void WorldModel::update_players_from_see(const SeePercept& see, double head) {
  unknown_players_.clear();
  for (const auto& sp : see.players) {
    if (!sp.dist) continue;
    const double gdir = head + sp.dir;
    const Vector2D pos = *self_.pos + Vector2D::polar(*sp.dist, gdir);
    std::optional<bool> mate;
    if (sp.team) {
      mate = (*sp.team == team_name_);
      if (!*mate && !opponent_team_name_) opponent_team_name_ = *sp.team;
    }
    PlayerObject* slot = nullptr;
    if (mate && sp.unum && *sp.unum >= 1 && *sp.unum <= 11) {
      if (*mate && *sp.unum == unum_) continue;
      slot = &(*mate ? teammates_ : opponents_)[*sp.unum];
      slot->unum = sp.unum;
    } else if (mate) {
      slot = match_player(*mate ? teammates_ : opponents_, pos);
    }
    PlayerObject tmp;
    PlayerObject& p = slot ? *slot : tmp;
    p.teammate = mate;
    p.pos = pos;
    p.pos_count = 0;
    p.dist_from_self = *sp.dist;
    if (sp.goalie) p.goalie = true;
    if (sp.body_dir) p.body = normalize_deg(head + *sp.body_dir);
    p.vel = (sp.dist_chg && sp.dir_chg) ? self_.vel + relative_velocity(*sp.dist, gdir, *sp.dist_chg, *sp.dir_chg)
                                        : Vector2D{};
    if (!slot) unknown_players_.push_back(p);
  }
}

void WorldModel::update_fullstate(const FullstatePercept& f) {
  if (options_.ignore_fullstate) return;
  last_fullstate_cycle_ = cycle_;
  time_ = f.time;
  if (f.play_mode) game_mode_ = GameMode::from(*f.play_mode);
  our_score_ = f.our_score;
  their_score_ = f.their_score;
  ball_.pos = to_own(f.ball_pos);
  ball_.vel = to_own(f.ball_vel);
  ball_.pos_count = ball_.vel_count = 0;
  for (const auto& p : f.players) {
    if (p.unum < 1 || p.unum > 11) continue;
    const bool mate = p.side == side_;
    auto& slot = (mate ? teammates_ : opponents_)[p.unum];
    slot.unum = p.unum;
    slot.teammate = mate;
    slot.goalie = p.goalie;
    slot.pos = to_own(p.pos);
    slot.vel = to_own(p.vel);
    slot.body = dir_to_own(p.body);
    slot.pos_count = 0;
    if (mate && p.unum == unum_) {
      self_.pos = slot.pos;
      self_.vel = slot.vel;
      self_.body = *slot.body;
      self_.neck = p.neck;
      self_.pos_count = 0;
      self_.stamina = p.stamina;
    }
    if (!mate && !opponent_team_name_) opponent_team_name_ = std::string("?");
  }
  if (self_.pos) {
    for (auto* team : {&teammates_, &opponents_})
      for (auto& p : *team)
        if (p.pos) p.dist_from_self = p.pos->dist(*self_.pos);
  }
}

void WorldModel::update_referee(int time, const std::string& msg) {
  time_ = std::max(time_, time);
  auto side_of = [](char c) { return c == 'l' ? SideId::Left : SideId::Right; };
  if (msg.rfind("goal_", 0) == 0 && msg.size() > 7 && (msg[5] == 'l' || msg[5] == 'r') && msg[6] == '_') {
    const SideId scorer = side_of(msg[5]);
    const int n = std::atoi(msg.c_str() + 7);
    (scorer == side_ ? our_score_ : their_score_) = n;
    game_mode_ = GameMode::from(scorer == SideId::Left ? rcss::PlayMode::AfterGoal_Left
                                                       : rcss::PlayMode::AfterGoal_Right);
    return;
  }
  if (msg == "time_up" || msg == "time_up_without_a_team") {
    game_mode_ = GameMode::from(rcss::PlayMode::TimeOver);
    return;
  }
  if (msg == "half_time" || msg == "time_extended") {
    game_mode_ = GameMode::from(rcss::PlayMode::BeforeKickOff);
    return;
  }
  if (msg == "goalie_catch_ball_l" || msg == "goalie_catch_ball_r") {
    game_mode_ = GameMode::from(msg.back() == 'l' ? rcss::PlayMode::FreeKick_Left : rcss::PlayMode::FreeKick_Right);
    return;
  }
  const auto pm = rcss::play_mode_from_string(msg);
  if (!pm) return;  // fouls, cards and other announcements do not change the mode by themselves
  game_mode_ = GameMode::from(*pm);
  // The referee places the ball for kick-offs, corners and goal kicks: snap our estimate to the spot.
  auto sign = [](double v) { return v < 0.0 ? -1.0 : 1.0; };
  const Vector2D b = ball_.pos.value_or(Vector2D{});
  switch (game_mode_.type) {
    case GameType::BeforeKickOff:
    case GameType::KickOff:
      ball_.pos = Vector2D{0.0, 0.0};
      ball_.pos_count = 0;
      break;
    case GameType::CornerKick:
      ball_.pos = Vector2D{sign(b.x) * (52.5 - sp_.ckick_margin), sign(b.y) * (34.0 - sp_.ckick_margin)};
      break;
    case GameType::GoalKick:
      ball_.pos = Vector2D{(game_mode_.side == side_ ? -1.0 : 1.0) * 47.0, sign(b.y) * 9.16};
      break;
    default:
      break;
  }
  if (game_mode_.type != GameType::PlayOn) ball_.vel = {};
}

double WorldModel::offsideLineX() const {
  double first = -1e9, second = -1e9;
  int known = 0;
  for (int u = 1; u <= 11; ++u) {
    const auto& p = opponents_[u];
    if (!p.known(options_.forget_player_cycles)) continue;
    ++known;
    const double x = p.pos->x;
    if (x > first) {
      second = first;
      first = x;
    } else if (x > second) {
      second = x;
    }
  }
  double line = 0.0;
  if (known >= 2) line = std::max(line, second);
  if (ball_.pos) line = std::max(line, ball_.pos->x);
  return line;
}

double WorldModel::ball_dist() const {
  if (!ball_.pos || !self_.pos) return 1e9;
  return ball_.pos->dist(*self_.pos);
}

void WorldModel::hear_ball(Vector2D pos, Vector2D vel) {
  if (ball_.pos && ball_.pos_count <= 1) return;
  ball_.pos = pos + vel;
  ball_.vel = game_mode_.type == GameType::PlayOn ? vel * sp_.ball_decay : Vector2D{};
  ball_.pos_count = 1;
  ball_.vel_count = 1;
}

void WorldModel::hear_teammate(int unum, Vector2D pos) {
  if (unum < 1 || unum > 11 || unum == unum_) return;
  auto& p = teammates_[unum];
  if (p.pos && p.pos_count <= 1) return;
  p.pos = pos;
  p.pos_count = 1;
  p.unum = unum;
  p.teammate = true;
}

bool WorldModel::kickable() const {
  return ball_dist() <= self_type_.player_size + sp_.ball_size + self_type_.kickable_margin;
}

}  // namespace fs::world
