#pragma once
/// @file
/// rcssserver 19's heterogeneous-player parameters (src/playerparam.cpp): the 29 keys of `(player_param ...)` (alphabetical).

#include <string>
#include <string_view>

#include "fs/common/result.h"

namespace fs::rcss {

/// Value type filled from defaults, `player::NAME=VALUE` options or the server's message.
struct PlayerParam {
  int allow_mult_default_type = 0;                    ///< 1: several players may use type 0 beyond pt_max
  double catchable_area_l_stretch_max = 1.3;          ///< upper bound of the catch area stretch
  double catchable_area_l_stretch_min = 1.0;          ///< lower bound of the catch area stretch
  double dash_power_rate_delta_max = 0.0;             ///< (old model) dash power rate delta bounds
  double dash_power_rate_delta_min = 0.0;
  double effort_max_delta_factor = -0.004;            ///< effort_max change per unit of extra stamina
  double effort_min_delta_factor = -0.004;            ///< effort_min change per unit of extra stamina
  double extra_stamina_delta_max = 50.0;              ///< extra stamina delta bounds
  double extra_stamina_delta_min = 0.0;
  double foul_detect_probability_delta_factor = 0.0;  ///< foul detection change per kick_power_rate delta
  double inertia_moment_delta_factor = 25.0;          ///< inertia moment change per decay delta
  double kick_power_rate_delta_max = 0.0;             ///< kick power rate delta bounds
  double kick_power_rate_delta_min = 0.0;
  double kick_rand_delta_factor = 1.0;                ///< kick_rand change per kickable_margin delta
  double kickable_margin_delta_max = 0.1;             ///< kickable margin delta bounds, m
  double kickable_margin_delta_min = -0.1;
  double new_dash_power_rate_delta_max = 0.0008;      ///< dash power rate delta bounds
  double new_dash_power_rate_delta_min = -0.0012;
  double new_stamina_inc_max_delta_factor = -6000.0;  ///< stamina_inc_max change per dash power rate delta
  double player_decay_delta_max = 0.1;                ///< player decay delta bounds
  double player_decay_delta_min = -0.1;
  double player_size_delta_factor = -100.0;           ///< player size change per dash power rate delta (unused in v19)
  double player_speed_max_delta_max = 0.0;            ///< player speed max delta bounds
  double player_speed_max_delta_min = 0.0;
  int player_types = 18;                              ///< number of types incl. the default type 0
  int pt_max = 1;                                     ///< max players of one non-default type per team
  int random_seed = -1;                               ///< seed of the type generator; -1: from the clock
  double stamina_inc_max_delta_factor = 0.0;          ///< (old model) stamina inc delta per speed delta
  int subs_max = 3;                                   ///< substitutions per team (online coach)

  /// Reads `(player_param (name value)...)`; unknown keys are ignored, missing keys keep their defaults.
  static Result<PlayerParam> parse(std::string_view text);
  /// The message in rcssserver's form (alphabetical keys, ostream number format).
  std::string to_string() const;
  bool operator==(const PlayerParam&) const = default;

  /// Calls `v(name, member)` for every key in message order.
  template <class Visitor>
  void visit(Visitor&& v) {
    v("allow_mult_default_type", allow_mult_default_type);
    v("catchable_area_l_stretch_max", catchable_area_l_stretch_max);
    v("catchable_area_l_stretch_min", catchable_area_l_stretch_min);
    v("dash_power_rate_delta_max", dash_power_rate_delta_max);
    v("dash_power_rate_delta_min", dash_power_rate_delta_min);
    v("effort_max_delta_factor", effort_max_delta_factor);
    v("effort_min_delta_factor", effort_min_delta_factor);
    v("extra_stamina_delta_max", extra_stamina_delta_max);
    v("extra_stamina_delta_min", extra_stamina_delta_min);
    v("foul_detect_probability_delta_factor", foul_detect_probability_delta_factor);
    v("inertia_moment_delta_factor", inertia_moment_delta_factor);
    v("kick_power_rate_delta_max", kick_power_rate_delta_max);
    v("kick_power_rate_delta_min", kick_power_rate_delta_min);
    v("kick_rand_delta_factor", kick_rand_delta_factor);
    v("kickable_margin_delta_max", kickable_margin_delta_max);
    v("kickable_margin_delta_min", kickable_margin_delta_min);
    v("new_dash_power_rate_delta_max", new_dash_power_rate_delta_max);
    v("new_dash_power_rate_delta_min", new_dash_power_rate_delta_min);
    v("new_stamina_inc_max_delta_factor", new_stamina_inc_max_delta_factor);
    v("player_decay_delta_max", player_decay_delta_max);
    v("player_decay_delta_min", player_decay_delta_min);
    v("player_size_delta_factor", player_size_delta_factor);
    v("player_speed_max_delta_max", player_speed_max_delta_max);
    v("player_speed_max_delta_min", player_speed_max_delta_min);
    v("player_types", player_types);
    v("pt_max", pt_max);
    v("random_seed", random_seed);
    v("stamina_inc_max_delta_factor", stamina_inc_max_delta_factor);
    v("subs_max", subs_max);
  }
  template <class Visitor>
  void visit(Visitor&& v) const {
    const_cast<PlayerParam*>(this)->visit([&v](const char* name, const auto& value) { v(name, value); });
  }
};

}  // namespace fs::rcss
