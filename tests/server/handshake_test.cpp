#include "fs/server/handshake.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fs::server {
namespace {

std::string error_of(const PlayerPortRequest& r) {
  auto* e = std::get_if<HandshakeError>(&r);
  return e ? e->reply : std::string("<no error>");
}

PlayerPortRequest player(std::string_view s, bool reconnect_allowed = true) {
  return parse_player_port_handshake(s, reconnect_allowed);
}

TEST(Handshake, LibrcscInitWithVersionAndGoalie) {
  auto r = player(std::string_view("(init HELIOS_base (version 18) (goalie))\0", 43));
  auto* init = std::get_if<PlayerInitRequest>(&r);
  ASSERT_NE(init, nullptr) << error_of(r);
  EXPECT_EQ(init->team, "HELIOS_base");
  EXPECT_DOUBLE_EQ(init->version, 18.0);
  EXPECT_TRUE(init->goalie);
}

TEST(Handshake, VersionDefaultsToThree) {
  auto r = player("(init TestTeam)");
  auto* init = std::get_if<PlayerInitRequest>(&r);
  ASSERT_NE(init, nullptr) << error_of(r);
  EXPECT_DOUBLE_EQ(init->version, 3.0);
  EXPECT_FALSE(init->goalie);
}

// The error replies of captured-messages.txt section 6 (rcssserver 19).
TEST(Handshake, CapturedErrorReplies) {
  EXPECT_EQ(error_of(player("(foo)")), "(error unknown_command)");
  EXPECT_EQ(error_of(player("(init Bad!Name (version 19))")), "(error illegal_teamname_or_too_long_teamname)");
  EXPECT_EQ(error_of(player("(init TestTeam (version 19) (bogus))")), "(error illegal_command_form)");
  EXPECT_EQ(error_of(player("(init ABCDEFGHIJKLMNOPQRSTU (version 19))")),
            "(error illegal_teamname_or_too_long_teamname)");
}

TEST(Handshake, FifteenCharactersAreTheLimit) {
  EXPECT_TRUE(std::holds_alternative<PlayerInitRequest>(player("(init ABCDEFGHIJKLMNO (version 19))")));
  EXPECT_EQ(error_of(player("(init ABCDEFGHIJKLMNOP (version 19))")),
            "(error illegal_teamname_or_too_long_teamname)");
}

TEST(Handshake, NoTeamNameIsIllegalTeamname) {
  EXPECT_EQ(error_of(player("(init (version 19))")), "(error illegal_teamname)");
  EXPECT_EQ(error_of(player("(init \"quoted\")")), "(error illegal_teamname)");
}

TEST(Handshake, MalformedOptionsAreIllegalCommandForm) {
  EXPECT_EQ(error_of(player("(init T (version x))")), "(error illegal_command_form)");
  EXPECT_EQ(error_of(player("(init T (version 19)")), "(error illegal_command_form)");
  EXPECT_EQ(error_of(player("(init T (goalie)x)")), "(error illegal_command_form)");
  EXPECT_EQ(error_of(player("(init T (version19))")), "(error illegal_command_form)");
}

TEST(Handshake, TruncatedAfterTeamNameIsTheTeamNameError) {
  // sscanf stops at the end of the string; the next character is NUL, neither blank nor parenthesis.
  EXPECT_EQ(error_of(player("(init Team")), "(error illegal_teamname_or_too_long_teamname)");
}

TEST(Handshake, TextEndsAtTheFirstNulAndOneNewlineIsChopped) {
  EXPECT_EQ(datagram_text(std::string_view("(init A)\0garbage", 16)), "(init A)");
  EXPECT_EQ(datagram_text("(init A)\n"), "(init A)");
  auto r = player(std::string_view("(init A (version 19))\n", 22));
  EXPECT_TRUE(std::holds_alternative<PlayerInitRequest>(r)) << error_of(r);
}

TEST(Handshake, TeamNameSetIsGlibcScanfRange) {
  EXPECT_TRUE(is_team_name_char('-'));
  EXPECT_TRUE(is_team_name_char('_'));
  EXPECT_TRUE(is_team_name_char('+'));
  EXPECT_TRUE(is_team_name_char('Z'));
  EXPECT_TRUE(is_team_name_char('z'));
  EXPECT_TRUE(is_team_name_char('7'));
  EXPECT_FALSE(is_team_name_char('!'));
  EXPECT_FALSE(is_team_name_char('('));
  EXPECT_FALSE(is_team_name_char(' '));
  EXPECT_FALSE(is_team_name_char('"'));
  EXPECT_FALSE(is_team_name_char('{'));
}

TEST(Handshake, Reconnect) {
  auto r = player("(reconnect TestTeam 2)");
  auto* rc = std::get_if<ReconnectRequest>(&r);
  ASSERT_NE(rc, nullptr) << error_of(r);
  EXPECT_EQ(rc->team, "TestTeam");
  EXPECT_EQ(rc->unum, 2);
  EXPECT_EQ(error_of(player("(reconnect TestTeam 2)", false)), "(error cannot_reconnect_while_playon)");
  EXPECT_EQ(error_of(player("(reconnect TestTeam)")), "(error illegal_command_form)");
}

TEST(Handshake, MonitorInit) {
  auto a = player("(dispinit)");
  ASSERT_TRUE(std::holds_alternative<MonitorInitRequest>(a));
  EXPECT_DOUBLE_EQ(std::get<MonitorInitRequest>(a).version, 1.0);
  auto b = player("(dispinit version 5)");
  ASSERT_TRUE(std::holds_alternative<MonitorInitRequest>(b));
  EXPECT_DOUBLE_EQ(std::get<MonitorInitRequest>(b).version, 5.0);
}

TEST(Handshake, SupportedVersions) {
  EXPECT_TRUE(is_supported_player_version(1));
  EXPECT_TRUE(is_supported_player_version(19));
  EXPECT_TRUE(is_supported_player_version(19.5));
  EXPECT_FALSE(is_supported_player_version(99));
  EXPECT_FALSE(is_supported_player_version(0.5));
  EXPECT_FALSE(is_supported_player_version(std::nan("")));
}

TEST(Handshake, OnlineCoach) {
  auto r = parse_online_coach_handshake("(init TestTeam (version 19))");
  auto* c = std::get_if<OnlineCoachInitRequest>(&r);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->team, "TestTeam");
  EXPECT_DOUBLE_EQ(c->version, 19.0);
  auto named = parse_online_coach_handshake("(init TestTeam Coachy (version 15))");
  ASSERT_TRUE(std::holds_alternative<OnlineCoachInitRequest>(named));
  EXPECT_EQ(std::get<OnlineCoachInitRequest>(named).coach_name, "Coachy");
  auto old = parse_online_coach_handshake("(init TestTeam (version 4))");
  ASSERT_TRUE(std::holds_alternative<HandshakeError>(old));
  EXPECT_EQ(std::get<HandshakeError>(old).reply, "(error illegal_client_version)");
  auto junk = parse_online_coach_handshake("(eye on)");
  ASSERT_TRUE(std::holds_alternative<HandshakeError>(junk));
  EXPECT_EQ(std::get<HandshakeError>(junk).reply, "(error unknown_command)");
}

TEST(Handshake, NeverReadsPastGarbage) {
  std::string bytes;
  for (int i = 1; i < 256; ++i) bytes.push_back(static_cast<char>(i));
  for (std::size_t n = 0; n <= bytes.size(); ++n) {
    (void)player(std::string_view(bytes).substr(0, n));
    (void)player("(init " + bytes.substr(0, n));
    (void)player("(reconnect " + bytes.substr(0, n));
    (void)parse_online_coach_handshake("(init " + bytes.substr(0, n));
  }
  SUCCEED();
}

}  // namespace
}  // namespace fs::server
