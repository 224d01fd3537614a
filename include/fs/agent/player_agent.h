#pragma once
/// @file
/// `PlayerAgent`: the client loop (librcsc PlayerAgent). Connects with `(init TEAM (version V) [(goalie)])`,
/// feeds every datagram through fs_rcss into the world model, and once per cycle runs the decision and sends one
/// composed command string: in synch mode on `(think)` (followed by `(done)`), in real-time mode after the
/// cycle's sense_body as soon as the see arrived or `see_wait_ms` passed. Unknown or malformed messages are
/// logged and skipped. When the server stays silent it tries `(reconnect)` and finally gives up.

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "fs/agent/decision.h"
#include "fs/agent/transport.h"
#include "fs/rcss/server_message.h"
#include "fs/world/world_model.h"

namespace fs::agent {

struct AgentOptions {
  std::string team = "FormationStr";  ///< team name: 1-15 characters of [-+_a-zA-Z0-9]
  bool goalie = false;                ///< connect as the goalie
  int version = 19;                   ///< protocol version sent in init
  bool ignore_fullstate = false;      ///< localise from see even when fullstate arrives
  int init_timeout_ms = 2000;         ///< wait this long for the init reply before re-sending init
  int init_attempts = 3;              ///< give up after this many inits without reply
  int reconnect_after_ms = 3000;      ///< silence after which `(reconnect TEAM UNUM)` is tried
  int server_timeout_ms = 10000;      ///< silence after which the agent exits (server gone)
  int see_wait_ms = 40;               ///< real-time mode: act this long after sense_body without a see
  int poll_ms = 10;                   ///< receive granularity
  DecisionOptions decision;           ///< decision options (assignment on/off, marking context, ...)
  std::optional<assign::MarkWeights> mark_weights;  ///< marking weights; nullopt = no marking
  bool say = true;                    ///< tell teammates the ball (team_voice.h) and merge what they say

  /// Empty when valid, else "field=value: rule".
  std::string validate() const;
};

/// How run() ended.
struct AgentExit {
  int code = 0;        ///< 0 = game over (time_over seen), 1 = refused by the server, 2 = server gone
  std::string reason;  ///< one line
  int cycles = 0;      ///< cycles acted
};

class PlayerAgent {
 public:
  using LogFn = std::function<void(std::string_view)>;

  PlayerAgent(AgentOptions options, Transport& transport, Clock& clock, std::unique_ptr<Formation> formation,
              LogFn log = {}, std::ostream* trace = nullptr, ContextSource contexts = {});

  /// Runs until time_over plus a short grace period, refusal, or the server disappears.
  AgentExit run();

  /// Processes one datagram (public for tests).
  void handle(std::string_view datagram);
  const world::WorldModel& world() const { return wm_; }
  int acted_cycles() const { return acted_; }
  int errors_received() const { return errors_; }
  int malformed_received() const { return malformed_; }
  /// With `ignore_fullstate` and a server sending fullstate anyway: the see-based self position compared with
  /// the fullstate truth each cycle (the agent's measured localisation error).
  struct LocalizationStats {
    int samples = 0;
    double sum_error = 0.0;   ///< m
    double max_error = 0.0;   ///< m
    double max_dir_error = 0.0;  ///< deg (body direction)
  };
  const LocalizationStats& localization_stats() const { return loc_stats_; }
  /// Play-on decisions, and those made with a ball estimate younger than 3 cycles (seen or heard).
  struct BallAgeStats {
    int decisions = 0;
    int fresh = 0;
    int heard = 0;  ///< teammates' ball messages taken into the world model
  };
  const BallAgeStats& ball_age_stats() const { return ball_stats_; }

 private:
  AgentExit connect();
  void act(bool synch_done);
  void log(std::string_view s) const;

  AgentOptions options_;
  Transport& transport_;
  Clock& clock_;
  world::WorldModel wm_;
  Decision decision_;
  LogFn log_;
  std::ostream* trace_;
  rcss::ServerMessageParser parser_;
  std::vector<world::PlayerTypeParams> types_;

  enum class InitState { None, Accepted, Refused } init_state_ = InitState::None;
  std::string refusal_;
  bool sense_pending_ = false;
  bool see_this_cycle_ = false;
  bool think_pending_ = false;
  std::int64_t sense_time_ms_ = 0;
  int acted_cycle_ = -1;
  int acted_ = 0;
  int errors_ = 0;
  int malformed_ = 0;
  bool time_over_ = false;
  LocalizationStats loc_stats_;
  BallAgeStats ball_stats_;
  bool bye_ = false;
};

}  // namespace fs::agent
