#pragma once
/// @file
/// fs::server::Stadium: the protocol side of fs_server (rcssserver's Stadium minus the physics): client
/// handshakes and the client table, command dispatch into fs::sim::Engine, the per-cycle sends (sense_body,
/// fullstate, hear, see, see_global, think), synch-mode `(done)` bookkeeping, auto mode and the result.
///
/// No sockets and no clocks here: datagrams come in through on_datagram(), replies go out through the injected
/// Transport, and the timer loop (GameLoop) calls the cycle functions. Tests drive it with a recording transport.

#include <array>
#include <cstdint>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fs/rcss/player_command.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/player_type.h"
#include "fs/server/handshake.h"
#include "fs/server/server_options.h"
#include "fs/server/transport.h"
#include "fs/rcss/see.h"
#include "fs/sim/engine.h"
#include "fs/sim/sensors.h"

namespace fs::server {

class TextLog;
class GameLog;

/// `(ear ...)` filter of one player: which teams' messages it hears, complete and/or partial.
struct EarState {
  bool left_complete = true, left_partial = true;
  bool right_complete = true, right_partial = true;
};

/// One of the 22 player slots as the protocol sees it (the body lives in the engine).
struct PlayerClient {
  bool joined = false;       ///< an init succeeded once for this slot (rcssserver Team::size counts these)
  bool connected = false;    ///< a client is attached (false after (bye) until a reconnect)
  Endpoint peer;             ///< where replies go
  SocketId socket = -1;      ///< the per-client socket replies come from
  double version = 3.0;      ///< protocol version from init
  bool goalie = false;
  bool done = false;         ///< synch mode: (done) received for the current cycle
  bool synch_see = false;    ///< see once per cycle boundary (v18+ default, or after (synch_see))
  int visual_count = 0;      ///< ticks since the last non-synch see
  EarState ear;
  int clang_min = 0, clang_max = 0;
};

/// An online coach (one per side).
struct CoachClient {
  bool connected = false;
  Endpoint peer;
  SocketId socket = -1;
  double version = 5.0;
  bool eye_on = false;
  bool done = false;
  std::string name;
};

/// A monitor connected with `(dispinit [version N])`.
struct MonitorClient {
  Endpoint peer;
  SocketId socket = -1;
  double version = 1.0;
};

/// Counters for the log and the tests.
struct StadiumStats {
  long datagrams = 0;          ///< received
  long dropped = 0;            ///< ignored (oversize never reaches us; wrong sender on a client socket, ...)
  long errors_sent = 0;        ///< `(error ...)` replies
  long missed_cycles = 0;      ///< synch cycles that ended by the think timeout
  long missed_in_game = 0;     ///< ... of them before time_over (cycles that went on without a client's commands)
};

class Stadium {
 public:
  /// Monitors served at once (further `(dispinit)`s get `(error no_more_monitor)`).
  static constexpr int kMaxMonitors = 16;

  /// `opt.param` must be valid (ServerOptions::validate()). `engine` is driven only through this object.
  Stadium(const ServerOptions& opt, Transport& transport, sim::Engine& engine);
  ~Stadium();
  Stadium(const Stadium&) = delete;
  Stadium& operator=(const Stadium&) = delete;

  // ---- input -------------------------------------------------------------------------------------------
  /// One received datagram (1..kMaxDatagram bytes) on `socket` from `from`. Never throws on any bytes.
  void on_datagram(SocketId socket, const Endpoint& from, std::string_view bytes);

  // ---- the cycle (rcssserver Timeable: newSimulatorStep, sendSenseBody, sendVisuals, ...) ----------------
  /// Engine step, auto-mode checks, game log.
  void simulation_step();
  /// sense_body (+ fullstate when enabled for the side), then the players' hear messages.
  void send_sense_body();
  /// One 37.5 ms tick (send_step/4) of the see grid for players without synch_see.
  void send_visuals();
  /// The once-per-cycle see for synch_see players whose interval is due.
  void send_synch_visuals();
  /// see_global to online coaches with (eye on).
  void send_coach_visuals();
  /// Synch mode: `(think)` to every connected player and eye-on coach; clears their done flags. Until the cycle is
  /// completed or timed out, the datagrams of players and coaches are then kept (a `(done)` or `(bye)` among
  /// them counts at once) and run client by client in an order drawn from the seed, each client's in the order
  /// they came: which process got the CPU first would otherwise decide the noise of turns, kicks, tackles and
  /// catches, who touches the ball first and which say is heard (rcssserver executes commands as they arrive).
  void send_think();
  /// Synch mode: every client sent to think has answered `(done)` (or left).
  bool all_done() const;
  /// Synch mode: the think timeout expired; runs the kept datagrams, counts a missed cycle like rcssserver (more
  /// than 20 in a row after T > 0 end the game).
  void think_timed_out();
  /// Synch mode: every client answered in time; runs the kept datagrams, resets the missed-cycle streak.
  void cycle_completed();

  // ---- state -------------------------------------------------------------------------------------------
  /// False once the game is over (auto mode) or the server must shut down.
  bool alive() const { return alive_; }
  /// Ends the game now (SIGINT/SIGTERM): closes the logs, prints the result.
  void finish(std::string_view why);
  /// Called with each line fs_server prints on stdout (the loop prints them; tests collect them).
  void set_output(std::function<void(const std::string&)> out) { out_ = std::move(out); }
  int connected_players() const;
  /// All 22 players are connected and `expect_coaches` online coaches are settled: gone again after joining, or
  /// with (eye on), whose (think)/(done) ties their commands to the cycles. (A coach without it acts whenever
  /// its process gets to it, like fs_coach's type changes, which it retries until the players are there.)
  bool expected_clients_ready() const;
  /// Auto mode: the connect wait is over (GameLoop held cycle 0 for it): kick off at the next step.
  void end_connect_wait() { connect_wait_ = 0; }
  int cycle() const { return engine_.time(); }
  const PlayerClient& player(rcss::Side side, int unum) const { return players_[slot(side, unum)]; }
  const CoachClient& coach(rcss::Side side) const { return coaches_[side == rcss::Side::Left ? 0 : 1]; }
  const StadiumStats& stats() const { return stats_; }
  const sim::Engine& engine() const { return engine_; }
  /// `TEAM_L G_L - G_R TEAM_R` (unconnected teams as `null`).
  std::string result_line() const;
  /// The messages every client gets after init: server_param, player_param, the player types.
  const std::vector<std::string>& parameter_messages() const { return param_messages_; }

 private:
  struct ClientRef {
    enum class Kind { Player, Coach, Monitor } kind = Kind::Player;
    int index = 0;
  };
  static int slot(rcss::Side side, int unum) { return (side == rcss::Side::Left ? 0 : 11) + unum - 1; }
  static rcss::Side side_of(int slot) { return slot < 11 ? rcss::Side::Left : rcss::Side::Right; }
  static int unum_of(int slot) { return slot % 11 + 1; }

  // handshakes (stadium.cpp)
  void on_player_port(const Endpoint& from, std::string_view bytes);
  void on_online_coach_port(const Endpoint& from, std::string_view bytes);
  void init_player(const PlayerInitRequest& req, const Endpoint& from, std::string_view text);
  void reconnect_player(const ReconnectRequest& req, const Endpoint& from, std::string_view text);
  void init_monitor(const MonitorInitRequest& req, const Endpoint& from);
  void init_coach(const OnlineCoachInitRequest& req, const Endpoint& from);
  void send_parameters(SocketId socket, const Endpoint& to);
  void disconnect_player(int slot);
  void set_engine_synch_see(rcss::Side side, int unum, bool on);

  // commands (stadium_commands.cpp)
  void on_player_datagram(int slot, std::string_view bytes);
  void on_coach_datagram(int index, std::string_view bytes);
  void on_monitor_datagram(int index, std::string_view bytes);
  void execute(int slot, const rcss::PlayerCommand& command);
  void send_sense_body_to(int slot);

  // synch mode's kept datagrams (stadium_kept.cpp)
  void keep(const ClientRef& ref, std::string_view bytes);
  void run_kept();

  // cycle helpers (stadium_cycle.cpp)
  void check_auto_mode();
  void on_referee(const sim::RefereeMessage& m);
  void deliver_hear(int slot);
  void write_game_log();
  void close_logs();

  // sensor messages (stadium_sensors.cpp): the wire text of what the engine's sensors produce
  std::string sense_body_message(int slot) const;
  std::string fullstate_message(int slot) const;
  std::optional<std::string> see_message(int slot);
  std::string see_global_message() const;
  std::string look_message() const;

  // output
  void send(SocketId socket, const Endpoint& to, std::string_view text);
  void send_to_player(int slot, std::string_view text);
  void send_to_coach(int index, std::string_view text);
  void reply_error(SocketId socket, const Endpoint& to, std::string_view what);
  void print(const std::string& line);

  ServerOptions opt_;
  const rcss::ServerParam& sp_;
  Transport& transport_;
  sim::Engine& engine_;
  rcss::PlayerParam player_param_;
  std::vector<rcss::PlayerType> player_types_;
  std::vector<std::string> param_messages_;

  std::array<PlayerClient, 22> players_{};
  std::array<int, 2> team_size_{0, 0};  // joined players per side (rcssserver Team::size)
  std::array<CoachClient, 2> coaches_{};
  std::vector<MonitorClient> monitors_;
  std::unordered_map<Endpoint, ClientRef, EndpointHash> by_peer_;      // datagrams on the listening ports
  std::unordered_map<SocketId, ClientRef> by_socket_;                  // datagrams on client sockets

  int connect_wait_ = 0, kick_off_wait_ = 0, game_over_wait_ = 0;
  int missed_in_a_row_ = 0;
  std::array<bool, 2> coach_left_{false, false};  // an online coach joined and said (bye)
  struct KeptDatagram {
    ClientRef ref;
    std::string bytes;
  };
  bool keeping_ = false;                // synch mode, between send_think() and the end of the cycle
  std::vector<KeptDatagram> kept_;
  std::mt19937_64 client_order_rng_;    // the order the kept datagrams run in
  bool alive_ = true;
  bool finished_ = false;
  std::unique_ptr<TextLog> text_log_;
  std::unique_ptr<GameLog> game_log_;
  std::tm start_time_{};                        // local time at start, for the dated log names
  StadiumStats stats_;
  std::string out_buffer_;                      // reused for NUL-terminated sends
  std::string show_buffer_;                     // reused (show ...) line for monitors
  std::vector<sim::HeardMessage> heard_;        // reused per player per cycle
  mutable sim::Sensors sensors_;                // the engine's sensor model (own RNG)
  rcss::See see_;                               // reused see message
  std::string see_text_;                        // ... and its text
  std::function<void(const std::string&)> out_;
};

}  // namespace fs::server
