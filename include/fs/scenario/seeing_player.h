#pragma once
/// @file
/// fs_agent players on the in-process engine without sockets, perceiving the way an rcssserver client does:
/// each has its own WorldModel fed only by fs_sim's sense_body, see (synch_see timing, the server's quantisation
/// and dropping) and referee hear messages, and its fs_agent Decision's commands are applied to the Engine. No
/// fullstate, so teammates' views (and their assignments) differ as they would in a real match.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fs/agent/decision.h"
#include "fs/sim/engine.h"
#include "fs/sim/sensors.h"
#include "fs/world/world_model.h"

namespace fs::scenario {

/// Applies one cycle of fs_agent commands to the engine (body command and turn_neck).
void apply_commands(sim::Engine& engine, sim::Side side, int unum, const agent::CycleCommands& c);

class SeeingPlayer {
 public:
  SeeingPlayer(const rcss::ServerParam& sp, sim::Side side, int unum, bool goalie, const std::string& team,
               rcss::PlayMode mode, std::unique_ptr<agent::Decision> decision);

  /// This cycle's messages: sense_body (starts the cycle), the see when one is due, the referee messages.
  void perceive(const rcss::SenseBody& body, const rcss::See* see, std::span<const sim::RefereeMessage> referee);
  /// Decides and queues the commands on the engine.
  void act(sim::Engine& engine);

  sim::Side side() const { return side_; }
  int unum() const { return unum_; }
  const world::WorldModel& world() const { return wm_; }
  const agent::Decision& decision() const { return *decision_; }

 private:
  sim::Side side_;
  int unum_;
  world::WorldModel wm_;
  std::unique_ptr<agent::Decision> decision_;
};

/// A set of seeing players sharing one Sensors (one RNG, so the run is deterministic for its seed).
class SeeingTeam {
 public:
  explicit SeeingTeam(std::uint64_t sensor_seed) : sensors_(sensor_seed) {}
  void add(std::unique_ptr<SeeingPlayer> p) { players_.push_back(std::move(p)); }
  /// Builds every player's messages from the engine's current state (call after Engine::step and before act).
  void sense(const sim::Engine& engine, std::span<const sim::RefereeMessage> referee);
  void act(sim::Engine& engine);
  std::span<const std::unique_ptr<SeeingPlayer>> players() const { return players_; }

 private:
  sim::Sensors sensors_;
  rcss::See see_;
  std::vector<std::unique_ptr<SeeingPlayer>> players_;
};

}  // namespace fs::scenario
