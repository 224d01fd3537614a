#include <gtest/gtest.h>

#include <set>
#include <string>

#include "capture_util.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/player_type.h"
#include "fs/rcss/server_param.h"

namespace fs::rcss {
namespace {

using testing::data_file;

// The first captured line whose message starts with `prefix`.
std::string captured(const std::string& prefix) {
  auto lines = testing::read_message_lines(data_file("captured_subset.txt"));
  if (!lines) return {};
  for (const auto& l : *lines)
    if (l.message.rfind(prefix, 0) == 0) return l.message;
  return {};
}

TEST(ServerParam, ParsesTheCapturedMessageAndFormatsItByteForByte) {
  const std::string text = captured("(server_param ");
  ASSERT_FALSE(text.empty());
  auto sp = ServerParam::parse(text);
  ASSERT_TRUE(sp.ok()) << sp.error().to_string();
  EXPECT_EQ(sp->half_time, 5);            // the capture's server ran with half_time 5
  EXPECT_TRUE(sp->auto_mode);
  EXPECT_EQ(sp->game_log_dir, "logs/probe");
  EXPECT_EQ(sp->fixed_teamname_l, "");
  EXPECT_DOUBLE_EQ(sp->dash_power_rate, 0.006);
  EXPECT_DOUBLE_EQ(sp->goal_width, 14.02);
  EXPECT_EQ(sp->stamina_capacity, 130600);
  EXPECT_EQ(sp->to_string(), text);
}

TEST(ServerParam, DefaultsRoundTripAndHave200Keys) {
  const ServerParam defaults;
  int keys = 0;
  defaults.visit([&](const char*, const auto&) { ++keys; });
  EXPECT_EQ(keys, 200);
  auto back = ServerParam::parse(defaults.to_string());
  ASSERT_TRUE(back.ok()) << back.error().to_string();
  EXPECT_EQ(*back, defaults);
}

TEST(ServerParam, UnknownKeysIgnoredMissingKeysDefault) {
  auto sp = ServerParam::parse("(server_param (half_time 10)(some_future_key 3)(another \"x\")(ball_decay 0.9))");
  ASSERT_TRUE(sp.ok()) << sp.error().to_string();
  EXPECT_EQ(sp->half_time, 10);
  EXPECT_DOUBLE_EQ(sp->ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(sp->player_decay, ServerParam{}.player_decay);
}

TEST(ServerParam, BadValuesNameTheKey) {
  auto a = ServerParam::parse("(server_param (half_time 1.5))");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("half_time"), std::string::npos);
  auto b = ServerParam::parse("(server_param (synch_mode yes))");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("synch_mode"), std::string::npos);
  auto c = ServerParam::parse("(server_param (ball_decay))");
  ASSERT_FALSE(c.ok());
  EXPECT_FALSE(ServerParam::parse("(player_param (ball_decay 1))").ok());
  EXPECT_FALSE(ServerParam::parse("(server_param (ball_decay 1)").ok());
}

TEST(PlayerParam, ParsesAndFormatsTheCapture) {
  const std::string text = captured("(player_param ");
  ASSERT_FALSE(text.empty());
  auto pp = PlayerParam::parse(text);
  ASSERT_TRUE(pp.ok()) << pp.error().to_string();
  EXPECT_EQ(pp->random_seed, 42);
  EXPECT_EQ(pp->player_types, 18);
  EXPECT_DOUBLE_EQ(pp->new_dash_power_rate_delta_min, -0.0012);
  EXPECT_EQ(pp->to_string(), text);
  int keys = 0;
  pp->visit([&](const char*, const auto&) { ++keys; });
  EXPECT_EQ(keys, 29);  // the 19.0.0 message has 29 entries
}

TEST(PlayerType, ParsesAndFormatsTheCapture) {
  const std::string text = captured("(player_type (id 1)");
  ASSERT_FALSE(text.empty());
  auto pt = PlayerType::parse(text);
  ASSERT_TRUE(pt.ok()) << pt.error().to_string();
  EXPECT_EQ(pt->id, 1);
  EXPECT_DOUBLE_EQ(pt->player_decay, 0.459309);
  EXPECT_EQ(pt->to_string(), text);
}

TEST(PlayerType, DefaultTypeMatchesTheCapturedTypeZero) {
  const std::string text = captured("(player_type (id 0)");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(PlayerType::default_type(ServerParam{}).to_string(), text);
}

TEST(HeteroPlayers, SeedReproducesTheServersTypes) {
  // The capture's server ran with player::random_seed 42 and sent types 1 and 17 (among 18).
  const auto types = generate_player_types(ServerParam{}, PlayerParam{}, 42);
  ASSERT_EQ(types.size(), 18u);
  EXPECT_EQ(types[1].to_string(), captured("(player_type (id 1)"));
  EXPECT_EQ(types[17].to_string(), captured("(player_type (id 17)"));
  for (int i = 0; i < 18; ++i) EXPECT_EQ(types[i].id, i);
}

TEST(HeteroPlayers, TypesRespectTheServersBounds) {
  const ServerParam sp;
  const PlayerParam pp;
  for (std::uint32_t seed : {1u, 2u, 99u, 123456u}) {
    const auto types = generate_player_types(sp, pp, seed);
    ASSERT_EQ(types.size(), 18u);
    std::set<double> decays;
    for (std::size_t i = 1; i < types.size(); ++i) {
      const PlayerType& t = types[i];
      const double speed = t.real_speed_max(sp);
      EXPECT_GT(speed, sp.player_speed_max_min - 1e-9);
      EXPECT_LT(speed, t.player_speed_max + 1e-9);
      EXPECT_GE(t.player_decay, sp.player_decay + pp.player_decay_delta_min);
      EXPECT_LE(t.player_decay, sp.player_decay + pp.player_decay_delta_max);
      EXPECT_NEAR(t.inertia_moment - sp.inertia_moment, (t.player_decay - sp.player_decay) * 25.0, 1e-9);
      EXPECT_NEAR(t.stamina_inc_max - sp.stamina_inc_max, (t.dash_power_rate - sp.dash_power_rate) * -6000.0, 1e-9);
      EXPECT_NEAR(t.kick_rand - sp.kick_rand, t.kickable_margin - sp.kickable_margin, 1e-12);
      EXPECT_NEAR(t.effort_max - 1.0, (t.extra_stamina - sp.extra_stamina) * -0.004, 1e-12);
      EXPECT_GE(t.catchable_area_l_stretch, 1.0);
      EXPECT_LE(t.catchable_area_l_stretch, 1.3);
      decays.insert(t.player_decay);
    }
    EXPECT_EQ(decays.size(), 17u);  // all distinct random draws
    EXPECT_EQ(generate_player_types(sp, pp, seed)[5], types[5]);  // deterministic
  }
}

}  // namespace
}  // namespace fs::rcss
