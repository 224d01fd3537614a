#pragma once
/// @file
/// Which heterogeneous player type each of our players gets (the online coach's `change_player_type`).
/// rcssserver 19 draws 18 types per game (type 0 the default) and lets each type be used at most pt_max times
/// per team (allow_mult_default_type 0); a team whose coach chooses nothing gets types 0, 1, 2, ... in its
/// players' order at kick-off, whatever they are. Here the goalie keeps type 0 (its catch area is what matters,
/// and a hetero goalie trades reliable catch area for stretch), and the field players, in an order of roles that
/// need pace most, each take the fastest type left: highest real top speed, then fewest dashes to reach it, then
/// the most stamina recovered per cycle.

#include <array>
#include <span>
#include <vector>

#include "fs/rcss/player_type.h"
#include "fs/rcss/server_param.h"

namespace fs::coach {

/// The speed a type reaches under full-power dashes: min(player_speed_max, max_power x dash_power_rate x
/// effort_max / (1 - player_decay)), m/cycle.
double real_speed_max(const rcss::PlayerType& t, const rcss::ServerParam& sp);
/// Full-power dashes from rest until the speed is within 0.01 m/cycle of real_speed_max (at most 50).
int dashes_to_top_speed(const rcss::PlayerType& t, const rcss::ServerParam& sp);

/// Field-player unums in the order they choose: forward 10, the centre backs 2 and 3, forward 11, the wide
/// midfielders 9 and 8, the full backs 4 and 5, the centre midfielders 6 and 7 (the static formation's roles).
inline constexpr std::array<int, 10> kDefaultOrder = {10, 2, 3, 11, 9, 8, 4, 5, 6, 7};

/// Type per unum (index 1..11; index 0 unused): the goalie (unum 1) keeps type 0, the others choose in `order`
/// (unums 2..11, each once), each type used at most `pt_max` times, type 0 included. A player left without a
/// type (fewer types than players) keeps 0.
std::array<int, 12> choose_types(std::span<const rcss::PlayerType> types, const rcss::ServerParam& sp, int pt_max,
                                 std::span<const int> order = kDefaultOrder);

}  // namespace fs::coach
