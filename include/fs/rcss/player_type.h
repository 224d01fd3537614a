#pragma once
/// @file
/// One heterogeneous player type, the `(player_type (id N)...)` message (rcssserver src/heteroplayer.cpp), and the
/// generator of the 18 types the server sends.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"

namespace fs::rcss {

struct ServerParam;
struct PlayerParam;

/// Type 0 values are the server_param defaults. Fields in message order.
struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;           ///< m/cycle
  double stamina_inc_max = 45.0;            ///< stamina recovered per cycle at recovery 1
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;                 ///< m
  double kickable_margin = 0.7;             ///< m
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;
  double unum_far_length = 20.0;            ///< m
  double unum_too_far_length = 40.0;        ///< m
  double team_far_length = 125.096;         ///< m (pitch diagonal incl. margins, as the server prints it)
  double team_too_far_length = 125.096;
  double player_max_observation_length = 125.096;
  double ball_vel_far_length = 20.0;
  double ball_vel_too_far_length = 40.0;
  double ball_max_observation_length = 125.096;
  double flag_chg_far_length = 20.0;
  double flag_chg_too_far_length = 40.0;
  double flag_max_observation_length = 125.096;
  double dist_noise_rate = 0.0125;
  double focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125;
  double land_focus_dist_noise_rate = 0.00125;

  /// The default type (id 0) built from the server parameters.
  static PlayerType default_type(const ServerParam& sp);
  /// Reads `(player_type (id N)(name value)...)`; unknown keys are ignored, missing keys keep defaults.
  static Result<PlayerType> parse(std::string_view text);
  /// The message in rcssserver's form.
  std::string to_string() const;
  bool operator==(const PlayerType&) const = default;

  /// Top speed reachable by dashing at max_dash_power (rcssserver's acceptance test for random types).
  double real_speed_max(const ServerParam& sp) const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("id", id);
    v("player_speed_max", player_speed_max);
    v("stamina_inc_max", stamina_inc_max);
    v("player_decay", player_decay);
    v("inertia_moment", inertia_moment);
    v("dash_power_rate", dash_power_rate);
    v("player_size", player_size);
    v("kickable_margin", kickable_margin);
    v("kick_rand", kick_rand);
    v("extra_stamina", extra_stamina);
    v("effort_max", effort_max);
    v("effort_min", effort_min);
    v("kick_power_rate", kick_power_rate);
    v("foul_detect_probability", foul_detect_probability);
    v("catchable_area_l_stretch", catchable_area_l_stretch);
    v("unum_far_length", unum_far_length);
    v("unum_too_far_length", unum_too_far_length);
    v("team_far_length", team_far_length);
    v("team_too_far_length", team_too_far_length);
    v("player_max_observation_length", player_max_observation_length);
    v("ball_vel_far_length", ball_vel_far_length);
    v("ball_vel_too_far_length", ball_vel_too_far_length);
    v("ball_max_observation_length", ball_max_observation_length);
    v("flag_chg_far_length", flag_chg_far_length);
    v("flag_chg_too_far_length", flag_chg_too_far_length);
    v("flag_max_observation_length", flag_max_observation_length);
    v("dist_noise_rate", dist_noise_rate);
    v("focus_dist_noise_rate", focus_dist_noise_rate);
    v("land_dist_noise_rate", land_dist_noise_rate);
    v("land_focus_dist_noise_rate", land_focus_dist_noise_rate);
  }
  template <class Visitor>
  void visit(Visitor&& v) const {
    const_cast<PlayerType*>(this)->visit([&v](const char* name, const auto& value) { v(name, value); });
  }
};

/// The `player_types` types rcssserver generates: id 0 = default_type(sp), ids 1.. drawn as in
/// rcssserver's HeteroPlayer constructor from a generator seeded with `seed` (pass player::random_seed; the
/// server uses the clock when that is -1, the caller decides).
std::vector<PlayerType> generate_player_types(const ServerParam& sp, const PlayerParam& pp, std::uint32_t seed);

}  // namespace fs::rcss
