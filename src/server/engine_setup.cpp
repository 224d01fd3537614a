#include "fs/server/engine_setup.h"

#include <chrono>

namespace fs::server {

Seeds choose_seeds(const ServerOptions& opt) {
  const auto now = static_cast<std::uint64_t>(
      std::chrono::system_clock::now().time_since_epoch() / std::chrono::microseconds(1));
  Seeds s;
  s.simulator = opt.random_seed.value_or(now);
  s.player_types = opt.player_random_seed.value_or(now / 1000000);
  return s;
}

sim::EngineOptions make_engine_options(const ServerOptions& opt, const Seeds& seeds) {
  sim::EngineOptions e;
  e.seed = seeds.simulator;
  e.auto_kick_off_wait = -1;
  sim::HeteroOptions h;
  h.seed = seeds.player_types;
  e.player_types = sim::make_player_types(opt.param, h);
  return e;
}

}  // namespace fs::server
