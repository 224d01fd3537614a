// Stadium: the sensor messages built from the engine's ground truth (rcssserver src/bodysender.cpp,
// src/fullstatesender.cpp, src/visualsendercoach.cpp). The see message itself comes from the engine's visual
// sensor; until fs_sim provides one, players get no see (reported in docs/modules/server.md).
#include <cmath>

#include "fs/rcss/field.h"
#include "fs/rcss/fullstate.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/server/stadium.h"

namespace fs::server {

using rcss::Side;

namespace {

constexpr double kRadToDeg = 57.29577951308232;

double normalize_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}
double round_to(double v, double step) { return std::round(v / step) * step; }

rcss::ViewWidth wire(sim::ViewWidth w) {
  switch (w) {
    case sim::ViewWidth::Narrow: return rcss::ViewWidth::Narrow;
    case sim::ViewWidth::Wide: return rcss::ViewWidth::Wide;
    default: return rcss::ViewWidth::Normal;
  }
}
rcss::ViewQuality wire(sim::ViewQuality q) {
  return q == sim::ViewQuality::Low ? rcss::ViewQuality::Low : rcss::ViewQuality::High;
}
rcss::Card card_of(int c) { return c == 1 ? rcss::Card::Yellow : c == 2 ? rcss::Card::Red : rcss::Card::None; }

}  // namespace

std::string Stadium::sense_body_message(int s) const {
  const sim::PlayerState* p = engine_.find_player(side_of(s), unum_of(s));
  if (!p) return {};
  rcss::SenseBody m;
  m.time = engine_.time();
  m.view_quality = wire(p->view_quality);
  m.view_width = wire(p->view_width);
  m.stamina = p->stamina;
  m.effort = p->effort;
  m.stamina_capacity = p->capacity;
  // speed: |v| rounded to 0.01, direction relative to the head truncated (bodysender.cpp).
  const double head = p->body + p->neck;
  m.speed_amount = round_to(p->vel.length(), 0.01);
  m.speed_dir = std::trunc(normalize_deg(std::atan2(p->vel.y, p->vel.x) * kRadToDeg - head));
  m.head_angle = std::trunc(p->neck);
  m.kick = p->count.kick;
  m.dash = p->count.dash;
  m.turn = p->count.turn;
  m.say = p->count.say;
  m.turn_neck = p->count.turn_neck;
  m.catch_count = p->count.catch_;
  m.move = p->count.move;
  m.change_view = p->count.change_view;
  m.change_focus = p->count.change_focus;
  rcss::SenseBody::Arm arm;
  arm.movable = p->arm.movable_cycles;
  arm.expires = p->arm.expires_cycles;
  if (p->arm.pointing()) {
    const Vector2D rel = p->arm.target - p->pos;
    arm.target_dist = std::round(rel.length());
    arm.target_dir = std::round(normalize_deg(std::atan2(rel.y, rel.x) * kRadToDeg - p->body));
  }
  arm.count = p->count.pointto;
  m.arm = arm;
  rcss::SenseBody::Focus focus;
  if (p->attention) {
    focus.side = p->attention->first;
    focus.unum = p->attention->second;
  }
  focus.count = p->count.attentionto;
  m.focus = focus;
  m.tackle = rcss::SenseBody::Tackle{p->tackle_cycles, p->count.tackle};
  m.collision = rcss::SenseBody::Collision{p->collided_ball, p->collided_player, p->collided_post};
  m.foul = rcss::SenseBody::Foul{p->foul_cycles, card_of(p->card)};
  m.focus_point_dist = p->focus_dist;
  m.focus_point_dir = p->focus_dir;
  return m.to_string();
}

std::string Stadium::fullstate_message(int s) const {
  const Side side = side_of(s);
  const sim::PlayerState* me = engine_.find_player(side, unum_of(s));
  rcss::FullState m;
  m.time = engine_.time();
  m.play_mode = std::string(rcss::to_string(engine_.play_mode()));
  if (me) {
    m.view_quality = wire(me->view_quality);
    m.view_width = wire(me->view_width);
    m.count = rcss::FullState::Counts{me->count.kick, me->count.dash,      me->count.turn,
                                      me->count.catch_, me->count.move,    me->count.turn_neck,
                                      me->count.change_view, me->count.say, me->count.change_focus};
    rcss::FullState::Arm arm;
    arm.movable = me->arm.movable_cycles;
    arm.expires = me->arm.expires_cycles;
    if (me->arm.pointing()) {
      const Vector2D rel = me->arm.target - me->pos;
      arm.target_dist = rel.length();
      arm.target_dir = normalize_deg(std::atan2(rel.y, rel.x) * kRadToDeg - me->body);
    }
    arm.count = me->count.pointto;
    m.arm = arm;
  }
  const Side other = side == Side::Left ? Side::Right : Side::Left;
  m.score_our = engine_.score(side);
  m.score_their = engine_.score(other);
  const sim::BallState& b = engine_.ball();
  m.ball_x = b.pos.x;
  m.ball_y = b.pos.y;
  m.ball_vx = b.vel.x;
  m.ball_vy = b.vel.y;
  for (const sim::PlayerState& p : engine_.players()) {
    if (!p.enabled) continue;
    rcss::FullState::Player fp;
    fp.side = p.side;
    fp.unum = p.unum;
    fp.goalie = p.goalie;
    fp.type = p.type;
    fp.x = p.pos.x;
    fp.y = p.pos.y;
    fp.vx = p.vel.x;
    fp.vy = p.vel.y;
    fp.body = p.body;
    fp.neck = p.neck;
    if (p.arm.pointing()) {
      const Vector2D rel = p.arm.target - p.pos;
      fp.arm_dist = rel.length();
      fp.arm_dir = std::atan2(rel.y, rel.x);
    }
    fp.focus_point_dist = p.focus_dist;
    fp.focus_point_dir = p.focus_dir;
    fp.stamina = p.stamina;
    fp.effort = p.effort;
    fp.recovery = p.recovery;
    fp.stamina_capacity = p.capacity;
    fp.action = p.tackle_cycles > 0     ? rcss::ActionFlag::Tackle
                : p.kicked_this_cycle   ? rcss::ActionFlag::Kick
                : p.foul_cycles > 0     ? rcss::ActionFlag::Foul
                                        : rcss::ActionFlag::None;
    fp.card = card_of(p.card);
    m.players.push_back(fp);
  }
  return m.to_string();
}

std::optional<std::string> Stadium::see_message(int) { return std::nullopt; }

void Stadium::set_engine_synch_see(Side, int, bool) {
  // fs::sim::Engine has no synch_see setter yet: its players keep the v18+ default (synch_see on), which is what
  // every v18/v19 client gets; the server-side see timing (PlayerClient::synch_see) is already per client.
}

namespace {

rcss::SeeGlobal global_view(const sim::Engine& engine) {
  rcss::SeeGlobal m;
  m.time = engine.time();
  auto goal = [](std::string_view name, double x) {
    rcss::GlobalObject g;
    g.name.type = rcss::ObjectType::Goal;
    g.name.landmark = rcss::landmark_index(name).value_or(-1);
    g.x = x;
    return g;
  };
  m.objects.push_back(goal("g r", 52.5));
  m.objects.push_back(goal("g l", -52.5));
  rcss::GlobalObject ball;
  ball.name.type = rcss::ObjectType::Ball;
  ball.x = engine.ball().pos.x;
  ball.y = engine.ball().pos.y;
  ball.vx = engine.ball().vel.x;
  ball.vy = engine.ball().vel.y;
  m.objects.push_back(ball);
  for (const sim::PlayerState& p : engine.players()) {
    if (!p.enabled) continue;
    rcss::GlobalObject o;
    o.name.type = rcss::ObjectType::Player;
    o.name.team = engine.team_name(p.side);
    o.name.unum = p.unum;
    o.name.goalie = p.goalie;
    o.x = p.pos.x;
    o.y = p.pos.y;
    o.vx = p.vel.x;
    o.vy = p.vel.y;
    o.body = p.body;
    o.neck = p.neck;
    m.objects.push_back(o);
  }
  return m;
}

}  // namespace

std::string Stadium::see_global_message() const { return global_view(engine_).to_string(); }

std::string Stadium::look_message() const {
  // `(ok look T ...)` carries the see_global objects (rcssserver coach.cpp look).
  std::string text = global_view(engine_).to_string();
  const std::string head = "(see_global ";
  if (text.compare(0, head.size(), head) == 0) text.replace(0, head.size(), "(ok look ");
  return text;
}

}  // namespace fs::server
