#include "fs/rcss/player_type.h"

#include <cmath>
#include <random>
#include <utility>

#include "fs/rcss/field.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/server_param.h"
#include "param_codec.h"

namespace fs::rcss {
namespace {

// rcssserver's EPS (src/utility.h) used in the speed acceptance test.
constexpr double kEps = 1.0e-10;

void set_observation_defaults(PlayerType& t) {
  // src/heteroplayer.cpp setDefaultObservationParams: the pitch diagonal bounds every observation.
  const double diag = std::hypot(kPitchLength, kPitchWidth);
  t.unum_far_length = 20.0;
  t.unum_too_far_length = 40.0;
  t.team_far_length = diag;
  t.team_too_far_length = diag;
  t.player_max_observation_length = diag;
  t.ball_vel_far_length = 20.0;
  t.ball_vel_too_far_length = 40.0;
  t.ball_max_observation_length = diag;
  t.flag_chg_far_length = 20.0;
  t.flag_chg_too_far_length = 40.0;
  t.flag_max_observation_length = diag;
}

// HeteroPlayer::delta: no draw at all when the bounds are equal (keeps the engine's sequence identical to the
// server's), otherwise uniform in [min(a,b), max(a,b)).
double delta(std::mt19937& engine, double a, double b) {
  if (a == b) return a;
  if (a > b) std::swap(a, b);
  std::uniform_real_distribution<double> rng(a, b);
  return rng(engine);
}

// One random type as in rcssserver's HeteroPlayer constructor (src/heteroplayer.cpp): independent trade-offs,
// each rejected and redrawn when a value leaves its valid range or the top speed is out of bounds.
PlayerType draw_type(const ServerParam& sp, const PlayerParam& pp, std::mt19937& engine) {
  constexpr int kMaxTrial = 1000;
  PlayerType t = PlayerType::default_type(sp);
  // A trade-off: one draw d in [lo, hi] gives first = base_first + d and second = base_second + d * factor.
  auto trade_off = [&](double lo, double hi, double& first, double base_first, double& second, double base_second,
                       double factor) {
    const double d = delta(engine, lo, hi);
    first = base_first + d;
    second = base_second + d * factor;
  };
  for (int trial = 1; trial <= kMaxTrial; ++trial) {
    trade_off(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max, t.player_speed_max, sp.player_speed_max,
              t.stamina_inc_max, sp.stamina_inc_max, pp.stamina_inc_max_delta_factor);
    if (t.player_speed_max <= 0.0 || t.stamina_inc_max <= 0.0) continue;
    trade_off(pp.player_decay_delta_min, pp.player_decay_delta_max, t.player_decay, sp.player_decay,
              t.inertia_moment, sp.inertia_moment, pp.inertia_moment_delta_factor);
    if (t.player_decay <= 0.0 || t.inertia_moment < 0.0) continue;
    trade_off(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max, t.dash_power_rate, sp.dash_power_rate,
              t.player_size, sp.player_size, pp.player_size_delta_factor);
    if (t.dash_power_rate <= 0.0 || t.player_size <= 0.0) continue;
    trade_off(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max, t.dash_power_rate,
              sp.dash_power_rate, t.stamina_inc_max, sp.stamina_inc_max, pp.new_stamina_inc_max_delta_factor);
    if (t.dash_power_rate <= 0.0 || t.stamina_inc_max <= 0.0) continue;
    trade_off(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max, t.kickable_margin, sp.kickable_margin,
              t.kick_rand, sp.kick_rand, pp.kick_rand_delta_factor);
    if (t.kickable_margin <= 0.0 || t.kick_rand < 0.0) continue;

    const double d = delta(engine, pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
    t.extra_stamina = sp.extra_stamina + d;
    if (t.extra_stamina < 0.0) continue;
    t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
    t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
    if (t.effort_max <= 0.0 || t.effort_min <= 0.0) continue;

    trade_off(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max, t.kick_power_rate, sp.kick_power_rate,
              t.foul_detect_probability, sp.foul_detect_probability, pp.foul_detect_probability_delta_factor);

    t.catchable_area_l_stretch =
        delta(engine, pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

    const double speed = t.real_speed_max(sp);
    if (sp.player_speed_max_min - kEps < speed && speed < t.player_speed_max + kEps) return t;
  }
  return PlayerType::default_type(sp);  // the server falls back to the default type as well
}

}  // namespace

PlayerType PlayerType::default_type(const ServerParam& sp) {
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
  set_observation_defaults(t);
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

double PlayerType::real_speed_max(const ServerParam& sp) const {
  return sp.maxpower * dash_power_rate * effort_max / (1.0 - player_decay);
}

Result<PlayerType> PlayerType::parse(std::string_view text) {
  return detail::parse_params<PlayerType>(text, "player_type");
}

std::string PlayerType::to_string() const { return detail::format_params(*this, "player_type"); }

std::vector<PlayerType> generate_player_types(const ServerParam& sp, const PlayerParam& pp, std::uint32_t seed) {
  std::vector<PlayerType> types;
  const int n = pp.player_types > 0 ? pp.player_types : 1;
  types.reserve(static_cast<std::size_t>(n));
  types.push_back(PlayerType::default_type(sp));
  std::mt19937 engine(seed);  // one engine for all types, seeded once, as the server's static engine
  for (int id = 1; id < n; ++id) {
    PlayerType t = draw_type(sp, pp, engine);
    t.id = id;
    types.push_back(t);
  }
  return types;
}

}  // namespace fs::rcss
