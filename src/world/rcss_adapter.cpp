#include "fs/world/rcss_adapter.h"

#include "fs/rcss/field.h"

namespace fs::world {

SideId to_side(rcss::Side s) { return s == rcss::Side::Right ? SideId::Right : SideId::Left; }

SeePercept to_percept(const rcss::See& see) {
  SeePercept p;
  p.time = see.time;
  for (const auto& o : see.objects) {
    switch (o.name.type) {
      case rcss::ObjectType::Flag:
      case rcss::ObjectType::Goal:
        // Close (F)/(G) objects have no identity; direction-only flags cannot localise.
        if (o.name.close || o.name.landmark < 0 || !o.dist) break;
        p.flags.push_back({rcss::kLandmarks[static_cast<std::size_t>(o.name.landmark)].pos, *o.dist, o.dir});
        break;
      case rcss::ObjectType::Line: {
        if (!o.dist) break;
        SeenLine l;
        l.id = static_cast<SeenLine::Id>(static_cast<int>(o.name.line));
        l.dist = *o.dist;
        l.dir = o.dir;
        p.lines.push_back(l);
        break;
      }
      case rcss::ObjectType::Ball: {
        SeenBall b;
        b.dist = o.dist;
        b.dir = o.dir;
        b.dist_chg = o.dist_chg;
        b.dir_chg = o.dir_chg;
        b.behind = o.name.close;
        p.ball = b;
        break;
      }
      case rcss::ObjectType::Player: {
        SeenPlayer sp;
        if (!o.name.team.empty()) sp.team = o.name.team;
        sp.unum = o.name.unum;
        sp.goalie = o.name.goalie;
        sp.dist = o.dist;
        sp.dir = o.dir;
        sp.dist_chg = o.dist_chg;
        sp.dir_chg = o.dir_chg;
        sp.body_dir = o.body_dir;
        sp.head_dir = o.head_dir;
        sp.kicking = o.action == rcss::ActionFlag::Kick;
        sp.tackling = o.action == rcss::ActionFlag::Tackle;
        sp.behind = o.name.close;
        p.players.push_back(std::move(sp));
        break;
      }
    }
  }
  return p;
}

BodyPercept to_percept(const rcss::SenseBody& b) {
  BodyPercept p;
  p.time = b.time;
  p.view_width = static_cast<ViewWidth>(static_cast<int>(b.view_width));
  p.stamina = b.stamina;
  p.effort = b.effort;
  p.stamina_capacity = b.stamina_capacity.value_or(p.stamina_capacity);
  p.speed = b.speed_amount;
  p.speed_dir = b.speed_dir;
  p.neck = b.head_angle;
  p.kick_count = b.kick;
  p.dash_count = b.dash;
  p.turn_count = b.turn;
  p.say_count = b.say;
  p.turn_neck_count = b.turn_neck;
  p.catch_count = b.catch_count;
  p.move_count = b.move;
  p.change_view_count = b.change_view;
  if (b.tackle) p.tackle_expires = b.tackle->expires;
  if (b.foul) p.foul_charged = b.foul->charged;
  return p;
}

FullstatePercept to_percept(const rcss::FullState& f) {
  FullstatePercept p;
  p.time = f.time;
  p.play_mode = rcss::play_mode_from_string(f.play_mode);
  if (!p.play_mode && f.play_mode.rfind("goalie_catch_ball_", 0) == 0)
    p.play_mode = f.play_mode.back() == 'l' ? rcss::PlayMode::FreeKick_Left : rcss::PlayMode::FreeKick_Right;
  p.our_score = f.score_our;
  p.their_score = f.score_their;
  p.ball_pos = {f.ball_x, f.ball_y};
  p.ball_vel = {f.ball_vx, f.ball_vy};
  for (const auto& pl : f.players) {
    FullstatePlayer q;
    q.side = to_side(pl.side);
    q.unum = pl.unum;
    q.goalie = pl.goalie;
    q.type = pl.type;
    q.pos = {pl.x, pl.y};
    q.vel = {pl.vx, pl.vy};
    q.body = pl.body;
    q.neck = pl.neck;
    q.stamina = pl.stamina;
    p.players.push_back(q);
  }
  return p;
}

PlayerTypeParams to_params(const rcss::PlayerType& t) {
  PlayerTypeParams p;
  p.id = t.id;
  p.player_speed_max = t.player_speed_max;
  p.stamina_inc_max = t.stamina_inc_max;
  p.player_decay = t.player_decay;
  p.inertia_moment = t.inertia_moment;
  p.dash_power_rate = t.dash_power_rate;
  p.player_size = t.player_size;
  p.kickable_margin = t.kickable_margin;
  p.kick_rand = t.kick_rand;
  p.extra_stamina = t.extra_stamina;
  p.effort_max = t.effort_max;
  p.effort_min = t.effort_min;
  p.kick_power_rate = t.kick_power_rate;
  p.catchable_area_l_stretch = t.catchable_area_l_stretch;
  return p;
}

}  // namespace fs::world
