#include "fs/server/server_options.h"

#include <gtest/gtest.h>

namespace fs::server {
namespace {

Result<ServerOptions> parse(std::vector<std::string> args) { return parse_server_options(args); }

TEST(ServerOptions, DefaultsAreRcssserverDefaultsWithLoopbackBind) {
  auto o = parse({});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->param.port, 6000);
  EXPECT_EQ(o->param.coach_port, 6001);
  EXPECT_EQ(o->param.olcoach_port, 6002);
  EXPECT_FALSE(o->param.synch_mode);
  EXPECT_EQ(o->bind_address, "127.0.0.1");
  EXPECT_FALSE(o->random_seed.has_value());
  EXPECT_TRUE(o->validate().ok());
}

TEST(ServerOptions, AcceptsTheThreeRcssForms) {
  auto o = parse({"server::port=6100", "-server::synch_mode=true", "--server::half_time", "=", "20",
                  "server::auto_mode", "=on"});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  EXPECT_EQ(o->param.port, 6100);
  EXPECT_TRUE(o->param.synch_mode);
  EXPECT_EQ(o->param.half_time, 20);
  EXPECT_TRUE(o->param.auto_mode);
}

TEST(ServerOptions, BooleansTakeOnOffTrueFalseAndZeroOne) {
  auto o = parse({"server::fullstate_l=1", "server::fullstate_r=TRUE", "server::use_offside=off",
                  "server::game_logging=0"});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  EXPECT_TRUE(o->param.fullstate_l);
  EXPECT_TRUE(o->param.fullstate_r);
  EXPECT_FALSE(o->param.use_offside);
  EXPECT_FALSE(o->param.game_logging);
}

TEST(ServerOptions, StringsMayBeQuoted) {
  auto o = parse({"server::game_log_dir='/tmp/a b'", "server::game_log_fixed_name=\"match\""});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  EXPECT_EQ(o->param.game_log_dir, "/tmp/a b");
  EXPECT_EQ(o->param.game_log_fixed_name, "match");
}

TEST(ServerOptions, ArgumentWithBlanksIsQuotedLikeRcssConf) {
  auto o = parse({"server::game_log_dir=/tmp/x y"});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  EXPECT_EQ(o->param.game_log_dir, "/tmp/x y");
}

TEST(ServerOptions, DoublesAcceptIntegersButIntsRefuseReals) {
  auto o = parse({"server::ball_decay=1", "server::player_rand=0.25"});
  ASSERT_TRUE(o.ok());
  EXPECT_DOUBLE_EQ(o->param.ball_decay, 1.0);
  EXPECT_DOUBLE_EQ(o->param.player_rand, 0.25);
  auto bad = parse({"server::half_time=2.5"});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("server::half_time"), std::string::npos);
  EXPECT_NE(bad.error().message.find("2.5"), std::string::npos);
}

TEST(ServerOptions, UnknownParameterIsAnError) {
  auto o = parse({"server::no_such_thing=3"});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("unknown parameter server::no_such_thing"), std::string::npos);
  EXPECT_FALSE(parse({"--frobnicate"}).ok());
  EXPECT_FALSE(parse({"player::player_types=3"}).ok());
}

TEST(ServerOptions, MissingEqualsIsAnErrorAsInRcssConf) {
  auto o = parse({"server::port", "6000"});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("'=' expected"), std::string::npos);
  EXPECT_FALSE(parse({"server::port="}).ok());
}

TEST(ServerOptions, BadBooleanNamesTheValue) {
  auto o = parse({"server::synch_mode=maybe"});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("maybe"), std::string::npos);
}

TEST(ServerOptions, SeedsHelpVersionBind) {
  auto o = parse({"server::random_seed=42", "player::random_seed=7", "--bind", "127.0.0.2", "-h", "--version",
                  "--pre-kick-off-sleep=0"});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  EXPECT_EQ(o->random_seed, 42u);
  EXPECT_EQ(o->player_random_seed, 7u);
  EXPECT_EQ(o->bind_address, "127.0.0.2");
  EXPECT_TRUE(o->help);
  EXPECT_TRUE(o->version);
  EXPECT_EQ(o->pre_kick_off_sleep_ms, 0);
  EXPECT_FALSE(parse({"server::random_seed=-1"}).ok());
  EXPECT_FALSE(parse({"--bind"}).ok());
}

TEST(ServerOptions, ExpectCoachesIsZeroToTwo) {
  EXPECT_EQ(parse({})->expect_coaches, 0);
  EXPECT_EQ(parse({"--expect-coaches", "2"})->expect_coaches, 2);
  EXPECT_EQ(parse({"--expect-coaches=1"})->expect_coaches, 1);
  auto bad = parse({"--expect-coaches", "3"});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "bad value for --expect-coaches: '3' (expected 0, 1 or 2 online coaches)");
  EXPECT_FALSE(parse({"--expect-coaches"}).ok());
}

TEST(ServerOptions, DefaultsPlayTwoHalvesWithoutExtraHalvesOrPenalties) {
  auto o = parse({});
  ASSERT_TRUE(o.ok()) << o.error().to_string();
  // rcssserver 19 plays two halves by default; its extra halves and penalties (defaults 2 / on) are not
  // implemented, so fs_server's defaults for them are off and the default options are valid.
  EXPECT_EQ(o->param.nr_normal_halfs, 2);
  EXPECT_EQ(o->param.nr_extra_halfs, 0);
  EXPECT_FALSE(o->param.penalty_shoot_outs);
  EXPECT_TRUE(o->validate().ok());
  auto one = parse({"server::nr_normal_halfs=1"});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->param.nr_normal_halfs, 1);
  EXPECT_TRUE(one->validate().ok());
  EXPECT_NE(server_usage().find("nr_extra_halfs=0"), std::string::npos);
}

TEST(ServerOptions, ValidateRefusesWhatIsNotImplemented) {
  for (const char* arg : {"server::penalty_shoot_outs=true", "server::nr_extra_halfs=2", "server::keepaway=true",
                          "server::coach=true", "server::game_log_version=5", "server::game_log_compression=3",
                          "server::team_l_start=./start.sh", "server::half_time=0", "server::port=70000",
                          "server::olcoach_port=6000"}) {
    auto o = parse({arg});
    ASSERT_TRUE(o.ok()) << arg;
    const Status st = o->validate();
    EXPECT_FALSE(st.ok()) << arg;
    if (!st.ok()) {
      const std::string name = std::string(arg).substr(0, std::string(arg).find('='));
      EXPECT_NE(st.error().message.find(name), std::string::npos) << st.error().message;
    }
  }
}

}  // namespace
}  // namespace fs::server
