#pragma once
/// @file
/// Snapshot data "observing the SBSP team": ball positions drawn uniformly over the pitch (seeded), each with
/// the 11 SBSP targets, in the project's CSV `ball_x,ball_y,p1_x,p1_y,...,p11_x,p11_y` (own frame = left side,
/// which is rcssserver's global frame). Used by `fs_player --dump-sbsp N --seed S`.

#include <cstdint>
#include <ostream>

namespace fs::agent {

/// Writes the header and `rows` rows; returns the number written.
int dump_sbsp(std::ostream& out, int rows, std::uint64_t seed);

}  // namespace fs::agent
