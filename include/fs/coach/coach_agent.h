#pragma once
/// @file
/// The online coach (`fs_coach`, like helios-base's sample_coach on the olcoach port): connects as
/// `(init TEAM (version V))`, learns the game's player types from the server's parameter messages and, before
/// kick-off, gives each player its type (`change_player_type`, choose_types()); it resends changes the server
/// has not confirmed until kick-off (players may still be connecting), answers `(think)` with `(done)` in synch
/// mode, and leaves (`(bye)`) once all types are confirmed or at kick-off: it has nothing to do during the game.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/agent/transport.h"
#include "fs/coach/type_choice.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/server_message.h"

namespace fs::coach {

struct CoachOptions {
  std::string team;
  int version = 19;
  bool change_types = true;   ///< false: connect and stay, choose nothing (the server's default types)
  int init_attempts = 3;
  int init_timeout_ms = 2000;
  int poll_ms = 20;
  int retry_ms = 500;         ///< resend unconfirmed type changes this often, until kick-off
  int server_timeout_ms = 5000;
  bool log_messages = false;  ///< log the start of every datagram received (protocol debugging)
};

struct CoachExit {
  int code = 0;               ///< 0 types given (or asked for), 1 refused, 2 no server / gone before asking
  std::string reason;
};

class CoachAgent {
 public:
  using LogFn = std::function<void(std::string_view)>;
  CoachAgent(CoachOptions options, agent::Transport& transport, agent::Clock& clock, LogFn log = {});

  CoachExit run();

  /// The type chosen per unum (1..11), valid once all player types arrived.
  const std::array<int, 12>& chosen() const { return chosen_; }
  /// Players whose change the server confirmed (`(ok change_player_type UNUM TYPE)`).
  int confirmed() const;

 private:
  void handle(std::string_view datagram);
  void send_changes();
  void log(std::string_view s) const;

  CoachOptions options_;
  agent::Transport& transport_;
  agent::Clock& clock_;
  LogFn log_;
  rcss::ServerMessageParser parser_;
  rcss::ServerParam sp_;
  rcss::PlayerParam pp_;
  std::vector<rcss::PlayerType> types_;
  std::array<int, 12> chosen_{};
  std::array<bool, 12> confirmed_{};
  bool connected_ = false, refused_ = false, kicked_off_ = false, time_over_ = false, chosen_ready_ = false;
  std::string refusal_;
};

}  // namespace fs::coach
