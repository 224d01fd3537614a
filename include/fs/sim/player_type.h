#pragma once
/// @file
/// A (heterogeneous) player type: the physical parameters rcssserver sends as `(player_type ...)`.
/// Type 0 is derived from ServerParam; random types 1..N-1 follow rcssserver's src/heteroplayer.cpp model.

#include <cstdint>
#include <vector>

#include "fs/rcss/server_param.h"

namespace fs::sim {

/// Physical parameters of one player type (all rcssserver names; lengths m, speeds m/cycle).
struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;

  /// Distance within which the ball is kickable (player_size + ball_size + kickable_margin), m.
  double kickable_area(const rcss::ServerParam& sp) const { return player_size + sp.ball_size + kickable_margin; }
};

/// Type 0: the default player, every value taken from `sp`.
PlayerType default_player_type(const rcss::ServerParam& sp);

/// Options of the random type generator (rcssserver's player_param defaults).
struct HeteroOptions {
  int player_types = 18;                        ///< number of types including type 0
  double player_decay_delta_min = -0.1;         ///< per-type decay delta range
  double player_decay_delta_max = 0.1;
  double inertia_moment_delta_factor = 25.0;    ///< inertia += factor * decay delta
  double new_dash_power_rate_delta_min = -0.0012;
  double new_dash_power_rate_delta_max = 0.0008;
  double new_stamina_inc_max_delta_factor = -6000.0;  ///< stamina_inc_max += factor * dpr delta
  double kickable_margin_delta_min = -0.1;
  double kickable_margin_delta_max = 0.1;
  double kick_rand_delta_factor = 1.0;          ///< kick_rand += factor * kickable margin delta
  double extra_stamina_delta_min = 0.0;
  double extra_stamina_delta_max = 50.0;
  double effort_max_delta_factor = -0.004;      ///< effort_max += factor * extra stamina delta
  double effort_min_delta_factor = -0.004;
  double catchable_area_l_stretch_min = 1.0;
  double catchable_area_l_stretch_max = 1.3;
  std::uint64_t seed = 42;                      ///< player::random_seed
};

/// Type 0 followed by `opt.player_types - 1` random types (redrawn until the top speed lies in
/// [player_speed_max_min, player_speed_max], as rcssserver does). Same seed -> same types.
std::vector<PlayerType> make_player_types(const rcss::ServerParam& sp, const HeteroOptions& opt = {});

}  // namespace fs::sim
