#pragma once
/// @file
/// Running whole matches in-process: fs::sim::Match couples an Engine, the Sensors, two agent callbacks and the
/// optional logs; run_match() plays one match to time_over. Cycle order (rcssserver synch mode): every agent
/// decides from what it got after the previous step -> its commands are queued -> Engine::step() -> sensors for
/// the new state (sense_body every cycle, see when due, hear) -> logs.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/hear.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/sim/command.h"
#include "fs/sim/engine.h"
#include "fs/sim/rcg_writer.h"
#include "fs/sim/sensors.h"
#include "fs/sim/trace_writer.h"

namespace fs::sim {

/// What one agent gets in one cycle.
struct AgentView {
  const Engine& engine;                 ///< ground truth (an agent in "noisy" mode should use only the messages)
  Side side;
  int unum;
  const rcss::SenseBody* sense_body;    ///< with MatchOptions::sensors: this cycle's sense_body, else nullptr
  const rcss::See* see;                 ///< with sensors and a see due this cycle, else nullptr
  std::span<const rcss::Hear> hear;     ///< with sensors: referee and player messages of this cycle
};

/// Decides one player's commands for this cycle; appends them to `out` (cleared by the caller). Called once per
/// player per cycle, players in order left 1..11, right 1..11.
using Agent = std::function<void(const AgentView& view, std::vector<Command>& out)>;

struct MatchOptions {
  std::uint64_t seed = 1;          ///< engine and sensor seed
  std::string team_l = "Left";     ///< team names (rcssserver rules: 1-15 chars of [-+_a-zA-Z0-9])
  std::string team_r = "Right";
  int players_l = 11;              ///< players per team, unums 1..N
  int players_r = 11;
  bool goalie_l = true;            ///< unum 1 is the goalie
  bool goalie_r = true;
  bool sensors = false;            ///< build sense_body/see/hear for every player each cycle (noisy mode)
  long max_cycles = -1;            ///< stop after this many steps; -1 = play until time_over
  int kick_off_wait = 1;           ///< before_kick_off cycles (for move commands) before each kick-off
  std::vector<PlayerType> player_types;  ///< empty = type 0 only (else e.g. make_player_types(...))
  std::array<int, kMaxPlayers> types_l{};  ///< player type per unum (index into player_types)
  std::array<int, kMaxPlayers> types_r{};
  std::string rcg_path;            ///< write a .rcg game log there (empty = none)
  std::string trace_path;          ///< write the CSV trace there (empty = none)

  /// Error naming the field, value and rule.
  Status validate() const;
};

struct MatchResult {
  int score_l = 0, score_r = 0;
  int time = 0;         ///< final game time
  long cycles = 0;      ///< steps simulated (incl. stoppages)
  PlayMode final_mode = PlayMode::Null;
};

class Match {
 public:
  /// Sets up the engine with the teams (players at their rcssserver start spots, before_kick_off) and opens the
  /// logs. Errors: invalid options, log files that cannot be created.
  static Result<std::unique_ptr<Match>> create(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left,
                                               Agent right);
  /// One cycle (see file comment). Returns false once the match is over (time_over or max_cycles).
  bool step();
  /// Plays until over; closes the logs.
  Result<MatchResult> run();
  /// Flushes and closes the logs (also done by run() and the destructor).
  Status close();
  ~Match();

  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  Sensors& sensors() { return sensors_; }
  MatchResult result() const;

 private:
  Match(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left, Agent right);
  void sense();

  MatchOptions opt_;
  Engine engine_;
  Sensors sensors_;
  Agent agents_[2];
  std::vector<Command> cmds_;
  std::array<rcss::SenseBody, 2 * kMaxPlayers> sense_body_{};
  std::array<rcss::See, 2 * kMaxPlayers> see_{};
  std::array<bool, 2 * kMaxPlayers> see_valid_{};
  std::array<std::vector<rcss::Hear>, 2 * kMaxPlayers> hear_{};
  std::vector<RefereeMessage> referee_;
  std::vector<HeardMessage> heard_;
  std::unique_ptr<RcgWriter> rcg_;
  std::unique_ptr<TraceWriter> trace_;
  bool closed_ = false;
};

/// Plays one match: `left` controls the left team, `right` the right team.
Result<MatchResult> run_match(const rcss::ServerParam& sp, const MatchOptions& opt, Agent left, Agent right);

/// A simple scripted ground-truth agent for tests, benchmarks and baselines: moves to a 4-4-2-like kick-off
/// spot, then the player closest to the ball of its team chases it and kicks toward the opponent goal, the others
/// hold their spot shifted with the ball; the goalie catches when it can.
Agent make_chase_agent();

/// The rcg header (server_param, player_param, player_type lines) for an engine, via the rcss formatters.
RcgHeader rcg_header(const Engine& engine, const rcss::PlayerParam& pp = {});

}  // namespace fs::sim
