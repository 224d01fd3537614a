// In-process matches: agents -> queue -> step -> sensors -> logs (rcssserver synch-mode cycle).
#include "fs/sim/match.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctime>

#include "fs/rcss/player_param.h"

namespace fs::sim {

namespace {
bool valid_team_name(const std::string& n) {
  if (n.empty() || n.size() > 15) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '+')) return false;
  return true;
}
}  // namespace

Status MatchOptions::validate() const {
  if (!valid_team_name(team_l)) return Error{"MatchOptions.team_l = '" + team_l + "': 1-15 chars of [-+_a-zA-Z0-9]"};
  if (!valid_team_name(team_r)) return Error{"MatchOptions.team_r = '" + team_r + "': 1-15 chars of [-+_a-zA-Z0-9]"};
  if (team_l == team_r) return Error{"MatchOptions.team_r = '" + team_r + "': must differ from team_l"};
  if (players_l < 1 || players_l > kMaxPlayers)
    return Error{"MatchOptions.players_l = " + std::to_string(players_l) + ": must be in 1..11"};
  if (players_r < 1 || players_r > kMaxPlayers)
    return Error{"MatchOptions.players_r = " + std::to_string(players_r) + ": must be in 1..11"};
  if (kick_off_wait < 0) return Error{"MatchOptions.kick_off_wait = " + std::to_string(kick_off_wait) + ": must be >= 0"};
  if (max_cycles < -1) return Error{"MatchOptions.max_cycles = " + std::to_string(max_cycles) + ": must be >= -1"};
  const int ntypes = player_types.empty() ? 1 : static_cast<int>(player_types.size());
  for (int u = 0; u < kMaxPlayers; ++u)
    for (const auto* t : {&types_l, &types_r})
      if ((*t)[u] < 0 || (*t)[u] >= ntypes)
        return Error{std::string("MatchOptions.") + (t == &types_l ? "types_l" : "types_r") + "[" +
                     std::to_string(u) + "] = " + std::to_string((*t)[u]) + ": no such player type"};
  return ok_status();
}

RcgHeader rcg_header(const Engine& e, const rcss::PlayerParam& pp) {
  RcgHeader h;
  h.server_param = e.server_param().to_string();
  h.player_param = pp.to_string();
  for (const PlayerType& t : e.player_types()) h.player_types.push_back(t.to_string());
  return h;
}

namespace {
EngineOptions engine_options(const MatchOptions& o) {
  EngineOptions eo;
  eo.seed = o.seed;
  eo.auto_kick_off_wait = o.kick_off_wait;
  eo.player_types = o.player_types;
  return eo;
}
}  // namespace

Match::Match(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left, Agent right)
    : opt_(opt), engine_(sp, engine_options(opt)), sensors_(opt.seed), agents_{std::move(left), std::move(right)} {
  cmds_.reserve(8);
  referee_.reserve(8);
  heard_.reserve(4);
}

Match::~Match() { static_cast<void>(close()); }

Result<std::unique_ptr<Match>> Match::create(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left,
                                             Agent right) {
  if (Status st = opt.validate(); !st.ok()) return st.error();
  if (!left || !right) return Error{"run_match: both agents must be set"};
  std::unique_ptr<Match> m(new Match(sp, opt, std::move(left), std::move(right)));
  Engine& e = m->engine_;
  e.set_team_name(Side::Left, opt.team_l);
  e.set_team_name(Side::Right, opt.team_r);
  for (int u = 1; u <= opt.players_l; ++u) {
    if (Result<int> r = e.add_player(Side::Left, opt.goalie_l && u == 1, u); !r.ok()) return r.error();
    if (Status st = e.change_player_type(Side::Left, u, opt.types_l[u - 1]); !st.ok()) return st.error();
  }
  for (int u = 1; u <= opt.players_r; ++u) {
    if (Result<int> r = e.add_player(Side::Right, opt.goalie_r && u == 1, u); !r.ok()) return r.error();
    if (Status st = e.change_player_type(Side::Right, u, opt.types_r[u - 1]); !st.ok()) return st.error();
  }
  if (!opt.rcg_path.empty()) {
    Result<RcgWriter> w = RcgWriter::open(opt.rcg_path, rcg_header(e));
    if (!w.ok()) return w.error();
    m->rcg_ = std::make_unique<RcgWriter>(std::move(*w));
  }
  if (!opt.trace_path.empty()) {
    Result<TraceWriter> w = TraceWriter::open(opt.trace_path);
    if (!w.ok()) return w.error();
    m->trace_ = std::make_unique<TraceWriter>(std::move(*w));
  }
  if (opt.sensors) m->sense();  // the time-0 sense_body (and see) before the first decision
  return m;
}

void Match::sense() {
  engine_.take_referee_messages(referee_);
  for (const PlayerState& p : engine_.players()) {
    if (!p.enabled) continue;
    const int i = Engine::index(p.side, p.unum);
    sense_body_[i] = sensors_.sense_body(engine_, p.side, p.unum);
    see_valid_[i] = sensors_.see_due(p);
    if (see_valid_[i]) sensors_.see(engine_, p.side, p.unum, see_[i]);
    std::vector<rcss::Hear>& h = hear_[i];
    h.clear();
    for (const RefereeMessage& m : referee_) h.push_back(Sensors::referee_hear(m));
    engine_.hear(p.side, p.unum, heard_);
    for (const HeardMessage& m : heard_) h.push_back(Sensors::player_hear(m));
  }
}

bool Match::step() {
  if (closed_) return false;
  const PlayMode pm = engine_.play_mode();
  if (pm == PlayMode::TimeOver || (opt_.max_cycles >= 0 && engine_.cycle() >= opt_.max_cycles)) return false;
  for (const PlayerState& p : engine_.players()) {
    if (!p.enabled) continue;
    const int i = Engine::index(p.side, p.unum);
    AgentView v{engine_, p.side, p.unum, opt_.sensors ? &sense_body_[i] : nullptr,
                opt_.sensors && see_valid_[i] ? &see_[i] : nullptr,
                opt_.sensors ? std::span<const rcss::Hear>(hear_[i]) : std::span<const rcss::Hear>()};
    cmds_.clear();
    agents_[p.side == Side::Left ? 0 : 1](v, cmds_);
    for (const Command& c : cmds_) engine_.queue(p.side, p.unum, c);
  }
  engine_.step();
  if (opt_.sensors) {
    sense();
  } else {
    engine_.take_referee_messages(referee_);  // keep the buffer from growing
    for (const PlayerState& p : engine_.players())
      if (p.enabled) engine_.hear(p.side, p.unum, heard_);  // keeps hear capacity semantics identical
  }
  if (rcg_) rcg_->write_cycle(engine_);
  if (trace_) trace_->write(engine_, engine_.cycle());
  return engine_.play_mode() != PlayMode::TimeOver && !(opt_.max_cycles >= 0 && engine_.cycle() >= opt_.max_cycles);
}

MatchResult Match::result() const {
  return MatchResult{engine_.score(Side::Left), engine_.score(Side::Right), engine_.time(), engine_.cycle(),
                     engine_.play_mode()};
}

Status Match::close() {
  if (closed_) return ok_status();
  closed_ = true;
  Status st = ok_status();
  if (rcg_) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    std::strftime(stamp, sizeof stamp, "%Y%m%d%H%M", &tm);
    if (Status s = rcg_->close(&engine_, stamp); !s.ok()) st = s;
  }
  if (trace_)
    if (Status s = trace_->close(); !s.ok()) st = s;
  return st;
}

Result<MatchResult> Match::run() {
  while (step()) {
  }
  if (Status st = close(); !st.ok()) return st.error();
  return result();
}

Result<MatchResult> run_match(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left, Agent right) {
  Result<std::unique_ptr<Match>> m = Match::create(sp, opt, std::move(left), std::move(right));
  if (!m.ok()) return m.error();
  return (*m)->run();
}

// ---- the scripted agent -----------------------------------------------------------------------------------

namespace {
/// Kick-off spots in the team's own frame (x < 0 = own half).
constexpr Vector2D kSpots[kMaxPlayers] = {{-50, 0},   {-35, -20}, {-37, -7}, {-37, 7},  {-35, 20}, {-20, -20},
                                          {-22, -7},  {-22, 7},   {-20, 20}, {-8, -10}, {-8, 10}};

void go_to(const PlayerState& me, const Vector2D& target, double power, std::vector<Command>& out) {
  const Vector2D to = target - me.pos;
  const double rel = normalize_deg(to.dir_deg() - me.body);
  if (std::fabs(rel) > 15.0) out.push_back(cmd::Turn{rel});
  else out.push_back(cmd::Dash{power, 0.0});
}
}  // namespace

Agent make_chase_agent() {
  return [](const AgentView& v, std::vector<Command>& out) {
    const Engine& e = v.engine;
    const PlayerState* mp = e.find_player(v.side, v.unum);
    if (!mp) return;
    const PlayerState& me = *mp;
    const auto& sp = e.server_param();
    const double s = me.sign();
    const Vector2D spot{kSpots[me.unum - 1].x * s, kSpots[me.unum - 1].y * s};  // global
    const PlayMode pm = e.play_mode();
    if (pm == PlayMode::BeforeKickOff || pm == PlayMode::AfterGoal_Left || pm == PlayMode::AfterGoal_Right) {
      if (me.pos.dist(spot) > 0.5) out.push_back(cmd::Move{kSpots[me.unum - 1].x, kSpots[me.unum - 1].y});
      else out.push_back(cmd::Turn{normalize_deg((e.ball().pos - me.pos).dir_deg() - me.body)});
      return;
    }
    const Vector2D ball = e.ball().pos;
    const Vector2D goal{52.5 * s, 0.0};
    // goalie: catch in the own penalty area
    if (me.goalie && pm == PlayMode::PlayOn && me.catch_ban == 0 && ball.dist(me.pos) < sp.catchable_area_l &&
        std::fabs(ball.y) < 20.16 && ball.x * s < -36.0) {
      out.push_back(cmd::Catch{normalize_deg((ball - me.pos).dir_deg() - me.body)});
      return;
    }
    const PlayerState* catcher = e.ball_catcher();
    if (catcher == &me) {  // holding the ball: kick it out
      out.push_back(cmd::Kick{100, normalize_deg((goal - me.pos).dir_deg() - me.body)});
      return;
    }
    if (ball.dist(me.pos) <= kickable_area(e.player_types()[me.type], sp)) {
      out.push_back(cmd::Kick{100, normalize_deg((goal - me.pos).dir_deg() - me.body)});
      return;
    }
    // the team mate closest to the ball chases it
    double best = 1e9;
    int chaser = 0;
    for (const PlayerState& p : e.players())
      if (p.enabled && p.side == me.side && !p.goalie) {
        const double d = p.pos.dist(ball);
        if (d < best) { best = d; chaser = p.unum; }
      }
    if (chaser == me.unum) {
      go_to(me, ball, 100, out);
      return;
    }
    Vector2D target = spot + Vector2D{ball.x * 0.5, ball.y * 0.25};
    if (me.goalie) target = {-49.0 * s, std::clamp(ball.y * 0.2, -6.0, 6.0)};
    if (me.pos.dist(target) > 2.0) go_to(me, target, 60, out);
    else out.push_back(cmd::Turn{normalize_deg((ball - me.pos).dir_deg() - me.body)});
  };
}

}  // namespace fs::sim
