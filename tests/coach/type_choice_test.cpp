#include "fs/coach/type_choice.h"

#include <gtest/gtest.h>

#include <set>

namespace {

using fs::coach::choose_types;
using fs::coach::real_speed_max;
using fs::rcss::PlayerType;
using fs::rcss::ServerParam;

PlayerType type(int id, double decay, double dash_power_rate, double stamina_inc = 45.0) {
  PlayerType t = PlayerType::default_type(ServerParam{});
  t.id = id;
  t.player_decay = decay;
  t.dash_power_rate = dash_power_rate;
  t.stamina_inc_max = stamina_inc;
  return t;
}

TEST(TypeChoice, RealSpeedIsCappedByTheTopSpeed) {
  const ServerParam sp;
  EXPECT_NEAR(real_speed_max(type(0, 0.4, 0.006), sp), 1.0, 1e-12);         // 0.6 / 0.6
  EXPECT_NEAR(real_speed_max(type(1, 0.5, 0.006), sp), 1.05, 1e-12);        // 1.2 capped at 1.05
  EXPECT_LT(fs::coach::dashes_to_top_speed(type(2, 0.3, 0.0068), sp),       // accelerates faster...
            fs::coach::dashes_to_top_speed(type(3, 0.5, 0.0048), sp));      // ...than a high-decay type
}

// The forward chooses first and gets the fastest; the goalie keeps 0; no type twice.
TEST(TypeChoice, FastestTypesGoFirstInRoleOrderAndNoTypeTwice) {
  const ServerParam sp;
  std::vector<PlayerType> types = {type(0, 0.4, 0.006)};
  for (int id = 1; id < 18; ++id) types.push_back(type(id, 0.3 + 0.01 * id, 0.0048 + 0.0001 * id));
  const auto chosen = choose_types(types, sp, 1);
  EXPECT_EQ(chosen[1], 0);
  std::set<int> ids;
  for (int u = 1; u <= 11; ++u) ids.insert(chosen[static_cast<std::size_t>(u)]);
  EXPECT_EQ(ids.size(), 11u);
  // Each chooser's type is at least as fast as any later chooser's.
  const auto speed = [&](int u) { return real_speed_max(types[static_cast<std::size_t>(chosen[u])], sp); };
  const auto& order = fs::coach::kDefaultOrder;
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_GE(speed(order[i - 1]) + 0.01, speed(order[i])) << i;
  EXPECT_GT(speed(10), speed(7));
}

// Equal speeds (within 0.01): fewer dashes to top speed, then more stamina recovery decides.
TEST(TypeChoice, TiesGoToAccelerationThenStamina) {
  const ServerParam sp;
  std::vector<PlayerType> types = {type(0, 0.4, 0.006), type(1, 0.5, 0.0055, 45.0), type(2, 0.45, 0.0068, 40.0),
                                   type(3, 0.45, 0.0068, 44.0)};
  const std::array<int, 3> order = {10, 2, 3};
  const auto chosen = choose_types(types, sp, 1, order);
  // All three reach 1.05 m/cycle; types 2 and 3 (stronger dash) in 3 dashes, type 1 in 5.
  EXPECT_EQ(fs::coach::dashes_to_top_speed(types[2], sp), 3);
  EXPECT_EQ(fs::coach::dashes_to_top_speed(types[1], sp), 5);
  EXPECT_EQ(chosen[10], 3);  // same acceleration as 2, more stamina_inc_max
  EXPECT_EQ(chosen[2], 2);
  EXPECT_EQ(chosen[3], 1);
  EXPECT_EQ(chosen[4], 0);   // not in the order: keeps the default
}

TEST(TypeChoice, PtMaxTwoLetsATypeServeTwice) {
  const ServerParam sp;
  std::vector<PlayerType> types = {type(0, 0.4, 0.006), type(1, 0.45, 0.0068)};  // 1.0 and 1.05 m/cycle
  const std::array<int, 3> order = {10, 11, 9};
  const auto chosen = choose_types(types, sp, 2, order);
  EXPECT_EQ(chosen[10], 1);
  EXPECT_EQ(chosen[11], 1);
  EXPECT_EQ(chosen[9], 0);  // type 0: the goalie's plus this one = 2
}

}  // namespace
