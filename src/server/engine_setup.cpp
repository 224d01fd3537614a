#include "fs/server/engine_setup.h"

#include <chrono>

namespace fs::server {

Seeds choose_seeds(const ServerOptions& opt) {
  const auto now = static_cast<std::uint64_t>(
      std::chrono::system_clock::now().time_since_epoch() / std::chrono::microseconds(1));
  Seeds s;
  s.simulator = opt.random_seed.value_or(now);
  // player::random_seed is an int in (player_param ...): keep it in range so the message tells the truth.
  s.player_types = opt.player_random_seed.value_or(now / 1000000) & 0x7fffffff;
  return s;
}

rcss::PlayerParam player_param(const ServerOptions&, const Seeds& seeds) {
  rcss::PlayerParam pp;
  pp.random_seed = static_cast<int>(seeds.player_types & 0x7fffffff);
  return pp;
}

sim::EngineOptions make_engine_options(const ServerOptions& opt, const Seeds& seeds) {
  sim::EngineOptions e;
  e.seed = seeds.simulator;
  e.auto_kick_off_wait = -1;
  e.player_types = sim::make_player_types(opt.param, player_param(opt, seeds),
                                          static_cast<std::uint32_t>(seeds.player_types));
  return e;
}

}  // namespace fs::server
