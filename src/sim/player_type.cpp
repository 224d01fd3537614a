// Player types (rcssserver src/heteroplayer.cpp: one random delta per trade-off, redrawn until the top speed is
// within [player_speed_max_min, player_speed_max]).
#include "fs/sim/player_type.h"

#include <random>

namespace fs::sim {

PlayerType default_player_type(const rcss::ServerParam& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  return t;
}

std::vector<PlayerType> make_player_types(const rcss::ServerParam& sp, const HeteroOptions& o) {
  std::vector<PlayerType> types;
  types.reserve(static_cast<std::size_t>(std::max(1, o.player_types)));
  types.push_back(default_player_type(sp));
  std::mt19937_64 rng(o.seed);
  auto delta = [&](double lo, double hi) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  };
  constexpr double kEps = 1.0e-10;
  for (int id = 1; id < o.player_types; ++id) {
    PlayerType t = types[0];
    t.id = id;
    for (int attempt = 0; attempt < 10000; ++attempt) {
      double d = delta(o.player_decay_delta_min, o.player_decay_delta_max);
      t.player_decay = sp.player_decay + d;
      t.inertia_moment = sp.inertia_moment + d * o.inertia_moment_delta_factor;
      d = delta(o.new_dash_power_rate_delta_min, o.new_dash_power_rate_delta_max);
      t.dash_power_rate = sp.dash_power_rate + d;
      t.stamina_inc_max = sp.stamina_inc_max + d * o.new_stamina_inc_max_delta_factor;
      d = delta(o.kickable_margin_delta_min, o.kickable_margin_delta_max);
      t.kickable_margin = sp.kickable_margin + d;
      t.kick_rand = sp.kick_rand + d * o.kick_rand_delta_factor;
      d = delta(o.extra_stamina_delta_min, o.extra_stamina_delta_max);
      t.extra_stamina = sp.extra_stamina + d;
      t.effort_max = sp.effort_init + d * o.effort_max_delta_factor;
      t.effort_min = sp.effort_min + d * o.effort_min_delta_factor;
      t.catchable_area_l_stretch = delta(o.catchable_area_l_stretch_min, o.catchable_area_l_stretch_max);
      const double top = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
      if (sp.player_speed_max_min - kEps < top && top < sp.player_speed_max + kEps) break;
    }
    types.push_back(t);
  }
  return types;
}

}  // namespace fs::sim
