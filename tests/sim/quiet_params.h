#pragma once
// Test helper: server parameters without the random noise of movement and kicks, so outcomes are exact.

#include "fs/rcss/server_param.h"

namespace fs::sim::testing {

inline rcss::ServerParam quiet_params() {
  rcss::ServerParam sp;
  sp.player_rand = 0.0;
  sp.ball_rand = 0.0;
  sp.kick_rand = 0.0;
  return sp;
}

}  // namespace fs::sim::testing
