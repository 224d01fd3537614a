#pragma once
/// @file
/// Builds the engine options fs_server runs fs::sim::Engine with from its command line.

#include <cstdint>

#include "fs/rcss/player_param.h"
#include "fs/server/server_options.h"
#include "fs/sim/engine.h"

namespace fs::server {

/// The seeds actually used (printed at start like rcssserver's "Simulator Random Seed").
struct Seeds {
  std::uint64_t simulator = 0;
  std::uint64_t player_types = 0;
};

/// Seeds from the options, or from the clock where unset (rcssserver's behaviour).
Seeds choose_seeds(const ServerOptions& opt);

/// player_param defaults with `random_seed` = the type seed (what `(player_param ...)` reports).
rcss::PlayerParam player_param(const ServerOptions& opt, const Seeds& seeds);

/// Engine options: the simulator seed, the heterogeneous player types (player_param defaults with the type seed),
/// and no engine-side automatic kick-off (fs_server implements auto_mode itself).
sim::EngineOptions make_engine_options(const ServerOptions& opt, const Seeds& seeds);

}  // namespace fs::server
