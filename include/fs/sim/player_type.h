#pragma once
/// @file
/// Player types for the engine: rcss::PlayerType (the `(player_type ...)` message, one definition for the wire and
/// the simulation) and helpers.

#include <cstdint>
#include <vector>

#include "fs/rcss/player_param.h"
#include "fs/rcss/player_type.h"
#include "fs/rcss/server_param.h"

namespace fs::sim {

using PlayerType = rcss::PlayerType;

/// Distance within which the ball is kickable: player_size + ball_size + kickable_margin, m.
inline double kickable_area(const PlayerType& t, const rcss::ServerParam& sp) {
  return t.player_size + sp.ball_size + t.kickable_margin;
}

/// Type 0: the default player, every value taken from `sp`.
inline PlayerType default_player_type(const rcss::ServerParam& sp) { return PlayerType::default_type(sp); }

/// The `pp.player_types` types rcssserver would generate (type 0 + random types, rcss::generate_player_types).
inline std::vector<PlayerType> make_player_types(const rcss::ServerParam& sp, const rcss::PlayerParam& pp,
                                                 std::uint32_t seed) {
  return rcss::generate_player_types(sp, pp, seed);
}

}  // namespace fs::sim
