// Stadium: construction, datagram routing and the handshakes (rcssserver src/stadium.cpp udp_recv_message,
// parsePlayerInit, initPlayer, reconnectPlayer, initOnlineCoach, parseMonitorInit).
#include "fs/server/stadium.h"

#include <spdlog/spdlog.h>

#include "fs/rcss/simple_messages.h"
#include "fs/server/game_log.h"
#include "fs/server/text_log.h"
#ifdef FS_SERVER_HAVE_RCG
#include "fs/sim/rcg_writer.h"
#endif

namespace fs::server {

using rcss::Side;

Stadium::Stadium(const ServerOptions& opt, Transport& transport, sim::Engine& engine)
    : opt_(opt), sp_(opt_.param), transport_(transport), engine_(engine),
      client_order_rng_(opt.random_seed.value_or(1) ^ 0x0c11e47ULL),
      sensors_(opt.random_seed.value_or(1) ^ 0x5e5e5e5eULL) {
  // Parameter messages: server_param, player_param, then one player_type per engine type (the engine's types
  // are the ones simulated, so the messages are built from them).
  player_param_.player_types = static_cast<int>(engine_.player_types().size());
  if (opt_.player_random_seed) player_param_.random_seed = static_cast<int>(*opt_.player_random_seed & 0x7fffffff);
  player_types_ = engine_.player_types();
  param_messages_.push_back(sp_.to_string());
  param_messages_.push_back(player_param_.to_string());
  for (const auto& t : player_types_) param_messages_.push_back(t.to_string());

  connect_wait_ = std::max(0, sp_.connect_wait);
  kick_off_wait_ = std::max(0, sp_.kick_off_wait);
  game_over_wait_ = sp_.game_over_wait;
  engine_.set_referee_listener([this](const sim::RefereeMessage& m) { on_referee(m); });
  const std::time_t now = std::time(nullptr);
  if (const std::tm* lt = std::localtime(&now)) start_time_ = *lt;
  if (sp_.text_logging) text_log_ = std::make_unique<TextLog>(sp_);
#ifdef FS_SERVER_HAVE_RCG
  if (sp_.game_logging) {
    sim::RcgHeader header;
    header.server_param = param_messages_[0];
    header.player_param = param_messages_[1];
    header.player_types.assign(param_messages_.begin() + 2, param_messages_.end());
    game_log_ = std::make_unique<GameLog>(sp_, engine_, header);
  }
#endif
}

Stadium::~Stadium() = default;

void Stadium::print(const std::string& line) {
  if (out_) out_(line);
}

// ---- output ------------------------------------------------------------------------------------------------

void Stadium::send(SocketId socket, const Endpoint& to, std::string_view text) {
  // Server messages end with a NUL byte on the wire (facts §1).
  out_buffer_.assign(text);
  out_buffer_.push_back('\0');
  transport_.send(socket, to, out_buffer_);
}

void Stadium::send_to_player(int s, std::string_view text) {
  const PlayerClient& p = players_[s];
  if (!p.connected) return;
  send(p.socket, p.peer, text);
}

void Stadium::send_to_coach(int i, std::string_view text) {
  const CoachClient& c = coaches_[i];
  if (!c.connected) return;
  send(c.socket, c.peer, text);
}

void Stadium::reply_error(SocketId socket, const Endpoint& to, std::string_view what) {
  ++stats_.errors_sent;
  send(socket, to, rcss::ErrorMessage{std::string(what)}.to_string());
}

// ---- routing -----------------------------------------------------------------------------------------------

void Stadium::on_datagram(SocketId socket, const Endpoint& from, std::string_view bytes) {
  ++stats_.datagrams;
  if (bytes.empty() || bytes.size() > kMaxDatagram) {
    ++stats_.dropped;
    return;
  }
  if (socket == kPlayerSocket) return on_player_port(from, bytes);
  if (socket == kOnlineCoachSocket) return on_online_coach_port(from, bytes);
  if (socket == kOfflineCoachSocket) {
    // Coach (trainer) mode is refused by ServerOptions::validate(), so every datagram gets the reply
    // rcssserver gives without server::coach (stadium.cpp udp_recv_from_coach).
    return reply_error(kOfflineCoachSocket, from, "connected_offline_coach_without_coach_mode");
  }
  auto it = by_socket_.find(socket);
  if (it == by_socket_.end()) {
    ++stats_.dropped;
    return;
  }
  const ClientRef ref = it->second;
  // A client socket answers only its own client (rcssserver connects the UDP socket to the peer).
  const Endpoint& peer = ref.kind == ClientRef::Kind::Player  ? players_[ref.index].peer
                         : ref.kind == ClientRef::Kind::Coach ? coaches_[ref.index].peer
                                                              : monitors_[ref.index].peer;
  if (peer != from) {
    ++stats_.dropped;
    return;
  }
  if (keeping_ && ref.kind != ClientRef::Kind::Monitor) return keep(ref, bytes);
  switch (ref.kind) {
    case ClientRef::Kind::Player: return on_player_datagram(ref.index, bytes);
    case ClientRef::Kind::Coach: return on_coach_datagram(ref.index, bytes);
    case ClientRef::Kind::Monitor: return on_monitor_datagram(ref.index, bytes);
  }
}

void Stadium::on_player_port(const Endpoint& from, std::string_view bytes) {
  if (auto it = by_peer_.find(from); it != by_peer_.end()) {
    // A known client writing to the init port (RemoteClient::undedicatedRecv): v8+ clients must use their
    // own port; older ones are served here.
    const ClientRef ref = it->second;
    if (ref.kind == ClientRef::Kind::Player) {
      PlayerClient& p = players_[ref.index];
      if (p.connected && p.version >= 8.0) return send_to_player(ref.index, "(error only_init_allowed_on_init_port)");
      if (p.connected) return on_player_datagram(ref.index, bytes);
    } else if (ref.kind == ClientRef::Kind::Monitor) {
      MonitorClient& m = monitors_[ref.index];
      if (m.version >= 2.0) return send(m.socket, m.peer, "(error only_init_allowed_on_init_port)");
      return on_monitor_datagram(ref.index, bytes);
    }
  }
  const bool reconnect_allowed = engine_.play_mode() != rcss::PlayMode::PlayOn;
  PlayerPortRequest req = parse_player_port_handshake(bytes, reconnect_allowed);
  if (auto* e = std::get_if<HandshakeError>(&req)) {
    ++stats_.errors_sent;
    return send(kPlayerSocket, from, e->reply);
  }
  if (auto* r = std::get_if<PlayerInitRequest>(&req)) return init_player(*r, from, datagram_text(bytes));
  if (auto* r = std::get_if<ReconnectRequest>(&req)) return reconnect_player(*r, from, datagram_text(bytes));
  if (auto* r = std::get_if<MonitorInitRequest>(&req)) return init_monitor(*r, from);
}

void Stadium::on_online_coach_port(const Endpoint& from, std::string_view bytes) {
  if (auto it = by_peer_.find(from); it != by_peer_.end() && it->second.kind == ClientRef::Kind::Coach) {
    CoachClient& c = coaches_[it->second.index];
    if (c.connected && c.version >= 8.0) return send_to_coach(it->second.index, "(error only_init_allowed_on_init_port)");
    if (c.connected) return on_coach_datagram(it->second.index, bytes);
  }
  OnlineCoachRequest req = parse_online_coach_handshake(bytes);
  if (auto* e = std::get_if<HandshakeError>(&req)) {
    ++stats_.errors_sent;
    return send(kOnlineCoachSocket, from, e->reply);
  }
  init_coach(std::get<OnlineCoachInitRequest>(req), from);
}

// ---- handshakes --------------------------------------------------------------------------------------------

void Stadium::send_parameters(SocketId socket, const Endpoint& to) {
  for (const std::string& m : param_messages_) send(socket, to, m);
}

void Stadium::init_player(const PlayerInitRequest& req, const Endpoint& from, std::string_view text) {
  if ((!sp_.fixed_teamname_l.empty() && sp_.fixed_teamname_l == req.team) ||
      (!sp_.fixed_teamname_r.empty() && sp_.fixed_teamname_r == req.team))
    return reply_error(kPlayerSocket, from, "conflict_with_fixed_teamname");

  // First name seen is the left team, second the right; a name is claimed even if this player is then refused
  // (rcssserver sets the team name before Team::newPlayer).
  Side side = Side::Left;
  const std::string& left = engine_.team_name(Side::Left);
  const std::string& right = engine_.team_name(Side::Right);
  if (left.empty()) {
    engine_.set_team_name(Side::Left, req.team);
  } else if (left == req.team) {
  } else if (right.empty()) {
    side = Side::Right;
    engine_.set_team_name(Side::Right, req.team);
  } else if (right == req.team) {
    side = Side::Right;
  } else {
    return reply_error(kPlayerSocket, from, "no_more_team");
  }

  const int t = side == Side::Left ? 0 : 1;
  bool goalie_taken = false;
  for (int u = 1; u <= team_size_[t]; ++u) goalie_taken |= players_[slot(side, u)].goalie;
  if (team_size_[t] >= 11 || (req.goalie && goalie_taken) || !is_supported_player_version(req.version))
    return reply_error(kPlayerSocket, from, "no_more_player_or_goalie_or_illegal_client_version");

  const int unum = team_size_[t] + 1;
  const std::optional<SocketId> socket = transport_.open_socket();
  if (!socket) return reply_error(kPlayerSocket, from, "connection_failed");
  auto added = engine_.add_player(side, req.goalie, unum);
  if (!added) {
    transport_.close_socket(*socket);
    spdlog::warn("engine refused player {} {}: {}", req.team, unum, added.error().to_string());
    return reply_error(kPlayerSocket, from, "no_more_player_or_goalie_or_illegal_client_version");
  }
  ++team_size_[t];
  const int s = slot(side, unum);
  PlayerClient& p = players_[s];
  p = PlayerClient{};
  p.joined = true;
  p.connected = true;
  p.peer = from;
  p.socket = *socket;
  p.version = req.version;
  p.goalie = req.goalie;
  // Until the first think a new client counts as done, so a connect in the middle of a synch cycle does not
  // stall it.
  p.done = true;
  by_peer_[from] = ClientRef{ClientRef::Kind::Player, s};
  by_socket_[*socket] = ClientRef{ClientRef::Kind::Player, s};

  send_to_player(s, rcss::InitReply{rcss::InitReply::Kind::Player, side, unum, engine_.play_mode()}.to_string());
  for (const std::string& m : param_messages_) send_to_player(s, m);
  // v18+ players get synch_see at init (rcssserver Player::init); the reply follows the parameter messages.
  if (req.version >= 18.0) {
    p.synch_see = true;
    set_engine_synch_see(side, unum, true);
    send_to_player(s, "(ok synch_see)");
  } else {
    set_engine_synch_see(side, unum, false);
  }
  if (text_log_) text_log_->received(engine_, req.team + "_" + std::to_string(unum), text);
  spdlog::info("A new (v{}) player ({} {}) connected.", static_cast<int>(req.version), req.team, unum);
}

void Stadium::reconnect_player(const ReconnectRequest& req, const Endpoint& from, std::string_view text) {
  for (int s = 0; s < 22; ++s) {
    const Side side = side_of(s);
    const int unum = unum_of(s);
    if (!players_[s].joined || engine_.team_name(side) != req.team || unum != req.unum) continue;
    PlayerClient& p = players_[s];
    if (const sim::PlayerState* ps = engine_.find_player(side, unum); ps && ps->card == 2)
      return reply_error(kPlayerSocket, from, "red_carded_player");
    if (p.connected) disconnect_player(s);
    const std::optional<SocketId> socket = transport_.open_socket();
    if (!socket) return reply_error(kPlayerSocket, from, "socket_open_failed");
    if (!engine_.find_player(side, unum)) {
      auto added = engine_.add_player(side, p.goalie, unum);
      if (!added) {
        transport_.close_socket(*socket);
        return reply_error(kPlayerSocket, from, "connection_failed");
      }
    }
    p.connected = true;
    p.peer = from;
    p.socket = *socket;
    p.done = true;
    by_peer_[from] = ClientRef{ClientRef::Kind::Player, s};
    by_socket_[*socket] = ClientRef{ClientRef::Kind::Player, s};
    send_to_player(s, rcss::ReconnectReply{side, engine_.play_mode()}.to_string());
    for (const std::string& m : param_messages_) send_to_player(s, m);
    if (text_log_) text_log_->received(engine_, req.team + "_" + std::to_string(unum), text);
    spdlog::info("A player ({} {}) reconnected.", req.team, unum);
    return;
  }
  reply_error(kPlayerSocket, from, "no_such_team_or_player");
}

void Stadium::disconnect_player(int s) {
  PlayerClient& p = players_[s];
  if (!p.connected) return;
  by_peer_.erase(p.peer);
  by_socket_.erase(p.socket);
  transport_.close_socket(p.socket);
  p.connected = false;
  p.done = true;
  p.socket = -1;
}

void Stadium::init_monitor(const MonitorInitRequest& req, const Endpoint& from) {
  // rcssserver has no limit by default (max_monitors -1); a cap keeps a (dispinit) flood from using up sockets.
  int open_monitors = 0;
  for (const MonitorClient& m : monitors_) open_monitors += m.socket >= 0 ? 1 : 0;
  if (open_monitors >= kMaxMonitors) return reply_error(kPlayerSocket, from, "no_more_monitor");
  const std::optional<SocketId> socket = transport_.open_socket();
  if (!socket) return reply_error(kPlayerSocket, from, "connection_failed");
  const int index = static_cast<int>(monitors_.size());
  monitors_.push_back(MonitorClient{from, *socket, req.version});
  by_peer_[from] = ClientRef{ClientRef::Kind::Monitor, index};
  by_socket_[*socket] = ClientRef{ClientRef::Kind::Monitor, index};
  send_parameters(*socket, from);
  spdlog::info("A new (v{}) monitor connected.", req.version);
}

void Stadium::init_coach(const OnlineCoachInitRequest& req, const Endpoint& from) {
  int index = -1;
  if (!engine_.team_name(Side::Left).empty() && engine_.team_name(Side::Left) == req.team) index = 0;
  else if (!engine_.team_name(Side::Right).empty() && engine_.team_name(Side::Right) == req.team) index = 1;
  if (index < 0) return reply_error(kOnlineCoachSocket, from, "no_such_team");
  CoachClient& c = coaches_[index];
  if (c.connected) return reply_error(kOnlineCoachSocket, from, "already_have_coach");
  const std::optional<SocketId> socket = transport_.open_socket();
  if (!socket) return reply_error(kOnlineCoachSocket, from, "connection_failed");
  c = CoachClient{};
  c.connected = true;
  c.peer = from;
  c.socket = *socket;
  c.version = req.version;
  c.name = req.coach_name;
  c.done = true;
  by_peer_[from] = ClientRef{ClientRef::Kind::Coach, index};
  by_socket_[*socket] = ClientRef{ClientRef::Kind::Coach, index};
  const Side side = index == 0 ? Side::Left : Side::Right;
  send_to_coach(index, rcss::InitReply{rcss::InitReply::Kind::OnlineCoach, side, 0, engine_.play_mode()}.to_string());
  for (const std::string& m : param_messages_) send_to_coach(index, m);
  spdlog::info("A new (v{}) online coach ({}) connected.", static_cast<int>(req.version), req.team);
}

int Stadium::connected_players() const {
  int n = 0;
  for (const PlayerClient& p : players_) n += p.connected ? 1 : 0;
  return n;
}

bool Stadium::expected_clients_ready() const {
  int settled = 0;
  for (int i = 0; i < 2; ++i) settled += coach_left_[i] || (coaches_[i].connected && coaches_[i].eye_on);
  return connected_players() == 22 && settled >= opt_.expect_coaches;
}

}  // namespace fs::server
