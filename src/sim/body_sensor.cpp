// sense_body (rcssserver src/bodysender.cpp v19), fullstate (src/fullstatesender.cpp v8+), the online coach's
// see_global (src/visualsendercoach.cpp) and hear messages.
#include <cmath>

#include "fs/sim/sensors.h"

namespace fs::sim {

namespace {
/// rcssserver Rad2IDeg: truncation toward zero.
double trunc_deg(double deg) { return static_cast<double>(static_cast<int>(deg)); }
/// Rounded to an int (so never "-0").
double round_int(double v) { return static_cast<double>(static_cast<int>(std::lrint(v))); }
double quant(double v, double q) { return round_int(v / q) * q; }
}  // namespace

rcss::SenseBody Sensors::sense_body(const Engine& e, Side side, int unum) const {
  rcss::SenseBody s;
  const PlayerState* pp = e.find_player(side, unum);
  s.time = e.time();
  if (!pp) return s;
  const PlayerState& p = *pp;
  s.view_quality = p.view_quality;
  s.view_width = p.view_width;
  s.stamina = p.stamina;
  s.effort = p.effort;
  s.stamina_capacity = p.capacity;
  s.speed_amount = quant(p.vel.length(), 0.01);
  s.speed_dir = trunc_deg(normalize_deg(p.vel.dir_deg() - p.body - p.neck));
  s.head_angle = trunc_deg(p.neck);
  s.kick = p.count.kick;
  s.dash = p.count.dash;
  s.turn = p.count.turn;
  s.say = p.count.say;
  s.turn_neck = p.count.turn_neck;
  s.catch_count = p.count.catch_;
  s.move = p.count.move;
  s.change_view = p.count.change_view;
  s.change_focus = p.count.change_focus;
  rcss::SenseBody::Arm arm;
  arm.movable = p.arm.movable_cycles;
  arm.expires = p.arm.expires_cycles;
  if (p.arm.pointing()) {
    const Vector2D rel = p.arm.target - p.pos;
    arm.target_dist = round_int(rel.length());
    arm.target_dir = round_int(normalize_deg(rel.dir_deg() - p.body - p.neck));
  }
  arm.count = p.count.pointto;
  s.arm = arm;
  rcss::SenseBody::Focus focus;
  if (p.attention) {
    focus.side = p.attention->first;
    focus.unum = p.attention->second;
  }
  focus.count = p.count.attentionto;
  s.focus = focus;
  s.tackle = rcss::SenseBody::Tackle{p.tackle_cycles, p.count.tackle};
  s.collision = rcss::SenseBody::Collision{p.collided_ball, p.collided_player, p.collided_post};
  s.foul = rcss::SenseBody::Foul{p.foul_cycles,
                                  p.card == 2 ? rcss::Card::Red : p.card == 1 ? rcss::Card::Yellow : rcss::Card::None};
  s.focus_point_dist = p.focus_dist;
  s.focus_point_dir = p.focus_dir;
  return s;
}

rcss::FullState Sensors::fullstate(const Engine& e, Side side, int unum) const {
  rcss::FullState f;
  f.time = e.time();
  const PlayerState* me = e.find_player(side, unum);
  const PlayerState* catcher = e.ball_catcher();
  if (catcher && (e.play_mode() == PlayMode::FreeKick_Left || e.play_mode() == PlayMode::FreeKick_Right))
    f.play_mode = catcher->side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r";
  else
    f.play_mode = std::string(rcss::to_string(e.play_mode()));
  if (me) {
    f.view_quality = me->view_quality;
    f.view_width = me->view_width;
    const CommandCounters& c = me->count;
    f.count = rcss::FullState::Counts{c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say,
                                      c.change_focus};
    rcss::FullState::Arm arm;
    arm.movable = me->arm.movable_cycles;
    arm.expires = me->arm.expires_cycles;
    if (me->arm.pointing()) {
      const Vector2D rel = me->arm.target - me->pos;
      arm.target_dist = rel.length();
      arm.target_dir = round_int(normalize_deg(rel.dir_deg() - me->body - me->neck));
    }
    arm.count = c.pointto;
    f.arm = arm;
  }
  const bool left = side == Side::Left;
  f.score_our = e.score(left ? Side::Left : Side::Right);
  f.score_their = e.score(left ? Side::Right : Side::Left);
  f.ball_x = e.ball().pos.x;
  f.ball_y = e.ball().pos.y;
  f.ball_vx = e.ball().vel.x;
  f.ball_vy = e.ball().vel.y;
  for (const PlayerState& p : e.players()) {
    if (!p.enabled) continue;
    rcss::FullState::Player q;
    q.side = p.side;
    q.unum = p.unum;
    q.goalie = p.goalie;
    q.type = p.type;
    q.x = p.pos.x;
    q.y = p.pos.y;
    q.vx = p.vel.x;
    q.vy = p.vel.y;
    q.body = p.body;
    q.neck = p.neck;
    if (p.arm.pointing()) {
      const Vector2D rel = p.arm.target - p.pos;
      q.arm_dist = rel.length();
      q.arm_dir = normalize_deg(rel.dir_deg() - p.body - p.neck) * kDegToRad;  // radians, as the server sends
    }
    q.focus_point_dist = p.focus_dist;
    q.focus_point_dir = p.focus_dir;
    q.stamina = p.stamina;
    q.effort = p.effort;
    q.recovery = p.recovery;
    q.stamina_capacity = p.capacity;
    if (p.tackle_cycles > 0) q.action = rcss::ActionFlag::Tackle;
    else if (p.kicked_this_cycle) q.action = rcss::ActionFlag::Kick;
    else if (p.foul_cycles > 0) q.action = rcss::ActionFlag::Foul;
    q.card = p.card == 2 ? rcss::Card::Red : p.card == 1 ? rcss::Card::Yellow : rcss::Card::None;
    f.players.push_back(q);
  }
  return f;
}

rcss::SeeGlobal Sensors::see_global(const Engine& e) const {
  rcss::SeeGlobal g;
  g.time = e.time();
  auto goal = [](int landmark, double x) {
    rcss::GlobalObject o;
    o.name.type = rcss::ObjectType::Goal;
    o.name.landmark = landmark;
    o.x = x;
    o.y = 0.0;
    return o;
  };
  g.objects.push_back(goal(*rcss::landmark_index("g r"), 52.5));
  g.objects.push_back(goal(*rcss::landmark_index("g l"), -52.5));
  rcss::GlobalObject b;
  b.name.type = rcss::ObjectType::Ball;
  b.x = e.ball().pos.x;
  b.y = e.ball().pos.y;
  b.vx = e.ball().vel.x;
  b.vy = e.ball().vel.y;
  g.objects.push_back(b);
  for (const PlayerState& p : e.players()) {
    if (!p.enabled) continue;
    rcss::GlobalObject o;
    o.name.type = rcss::ObjectType::Player;
    o.name.team = e.team_name(p.side);
    o.name.unum = p.unum;
    o.name.goalie = p.goalie;
    o.x = p.pos.x;
    o.y = p.pos.y;
    o.vx = p.vel.x;
    o.vy = p.vel.y;
    o.body = p.body;
    o.neck = p.neck;
    if (p.arm.pointing()) o.point_dir = normalize_deg((p.arm.target - p.pos).dir_deg() - p.body);
    if (p.tackle_cycles > 0) o.action = rcss::ActionFlag::Tackle;
    else if (p.kicked_this_cycle) o.action = rcss::ActionFlag::Kick;
    g.objects.push_back(std::move(o));
  }
  return g;
}

rcss::Hear Sensors::referee_hear(const RefereeMessage& m) {
  rcss::Hear h;
  h.time = m.time;
  h.sender = rcss::Hear::Sender::Referee;
  h.message = m.text;
  h.form = rcss::Hear::Form::Bare;
  return h;
}

rcss::Hear Sensors::player_hear(const HeardMessage& m) {
  rcss::Hear h;
  h.time = m.time;
  h.message = m.text;
  h.form = rcss::Hear::Form::Quoted;
  if (m.coach) {
    h.sender = *m.coach == CoachId::OnlineLeft    ? rcss::Hear::Sender::OnlineCoachLeft
               : *m.coach == CoachId::OnlineRight ? rcss::Hear::Sender::OnlineCoachRight
                                                  : rcss::Hear::Sender::Trainer;
    h.form = !m.text.empty() && m.text.front() == '(' ? rcss::Hear::Form::List : rcss::Hear::Form::Quoted;
  } else if (m.self) {
    h.sender = rcss::Hear::Sender::Self;
  } else if (m.teammate) {
    h.sender = rcss::Hear::Sender::Our;
    h.dir = trunc_deg(m.dir);
    h.unum = m.unum;
  } else {
    h.sender = rcss::Hear::Sender::Opp;
    h.dir = trunc_deg(m.dir);
  }
  return h;
}

rcss::Hear Sensors::coach_hear(const Engine& e, const SayMessage& m) {
  rcss::Hear h;
  h.time = m.time;
  h.sender = rcss::Hear::Sender::Player;
  const PlayerState& p = e.players()[static_cast<std::size_t>(m.speaker)];
  h.team = e.team_name(p.side);
  h.unum = p.unum;
  h.goalie = p.goalie;
  h.message = m.text;
  h.form = rcss::Hear::Form::Quoted;
  return h;
}

}  // namespace fs::sim
