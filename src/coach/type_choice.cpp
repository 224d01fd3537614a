#include "fs/coach/type_choice.h"

#include <algorithm>
#include <cmath>

namespace fs::coach {

double real_speed_max(const rcss::PlayerType& t, const rcss::ServerParam& sp) {
  const double accel = sp.maxpower * t.dash_power_rate * t.effort_max;
  return std::min(t.player_speed_max, accel / (1.0 - t.player_decay));
}

int dashes_to_top_speed(const rcss::PlayerType& t, const rcss::ServerParam& sp) {
  const double top = real_speed_max(t, sp);
  const double accel = sp.maxpower * t.dash_power_rate * t.effort_max;
  double v = 0.0;
  for (int n = 1; n <= 50; ++n) {
    v = std::min(v + accel, t.player_speed_max);
    if (v >= top - 0.01) return n;
    v *= t.player_decay;
  }
  return 50;
}

std::array<int, 12> choose_types(std::span<const rcss::PlayerType> types, const rcss::ServerParam& sp, int pt_max,
                                 std::span<const int> order) {
  std::array<int, 12> chosen{};
  std::vector<int> used(types.size(), 0);
  auto index_of = [&](int id) -> int {
    for (std::size_t i = 0; i < types.size(); ++i)
      if (types[i].id == id) return static_cast<int>(i);
    return -1;
  };
  if (int g = index_of(0); g >= 0) ++used[static_cast<std::size_t>(g)];  // the goalie's default type
  // Faster is better; speeds within 0.01 m/cycle are equal, then fewer dashes, then more recovery.
  auto better = [&](const rcss::PlayerType& a, const rcss::PlayerType& b) {
    const double va = real_speed_max(a, sp), vb = real_speed_max(b, sp);
    if (std::abs(va - vb) > 0.01) return va > vb;
    const int da = dashes_to_top_speed(a, sp), db = dashes_to_top_speed(b, sp);
    if (da != db) return da < db;
    return a.stamina_inc_max > b.stamina_inc_max;
  };
  for (int unum : order) {
    if (unum < 2 || unum > 11) continue;
    int best = -1;
    for (std::size_t i = 0; i < types.size(); ++i) {
      if (used[i] >= pt_max) continue;
      if (best < 0 || better(types[i], types[static_cast<std::size_t>(best)])) best = static_cast<int>(i);
    }
    if (best < 0) continue;
    ++used[static_cast<std::size_t>(best)];
    chosen[static_cast<std::size_t>(unum)] = types[static_cast<std::size_t>(best)].id;
  }
  return chosen;
}

}  // namespace fs::coach
