// Handshakes and sessions of fs::server::Stadium without sockets: a recording transport stands in for UDP.
#include "fs/server/stadium.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fake_transport.h"
#include "fs/server/engine_setup.h"

namespace fs::server {
namespace {

using rcss::Side;
using testing::FakeTransport;

ServerOptions test_options() {
  ServerOptions opt;
  opt.param.game_logging = false;
  opt.param.text_logging = false;
  opt.random_seed = 7;
  opt.player_random_seed = 11;
  return opt;
}

struct StadiumFixture : ::testing::Test {
  explicit StadiumFixture(ServerOptions o = test_options())
      : opt(std::move(o)), engine(opt.param, make_engine_options(opt, choose_seeds(opt))), stadium(opt, net, engine) {
    stadium.set_output([this](const std::string& l) { output.push_back(l); });
  }

  static Endpoint client(int i) { return Endpoint{0x7F000001u, static_cast<std::uint16_t>(40000 + i)}; }
  /// A datagram from client i to `socket` (NUL-terminated like librcsc sends).
  void send(int i, std::string text, SocketId socket = kPlayerSocket) {
    text.push_back('\0');
    stadium.on_datagram(socket, client(i), text);
  }
  /// A datagram from client i to its own reply socket.
  void command(int i, const std::string& text) { send(i, text, socket_of(i)); }
  SocketId socket_of(int i) { return sockets.at(i); }
  /// init and remember the reply socket; returns the replies.
  std::vector<std::string> init(int i, const std::string& team, int version = 19, bool goalie = false) {
    send(i, "(init " + team + " (version " + std::to_string(version) + ")" + (goalie ? " (goalie)" : "") + ")");
    const SocketId s = net.last_socket_to(client(i));
    if (s > kOnlineCoachSocket) sockets[i] = s;
    return net.take(client(i));
  }
  std::string first(int i) {
    auto m = net.take(client(i));
    return m.empty() ? std::string("<nothing>") : m.front();
  }
  const sim::PlayerState& body(Side side, int unum) {
    const sim::PlayerState* p = engine.find_player(side, unum);
    EXPECT_NE(p, nullptr);
    static sim::PlayerState none;
    return p ? *p : none;
  }

  ServerOptions opt;
  sim::Engine engine;
  FakeTransport net;
  Stadium stadium;
  std::map<int, SocketId> sockets;
  std::vector<std::string> output;
};

TEST_F(StadiumFixture, InitIsAnsweredFromANewSocketWithTheCapturedSequence) {
  auto replies = init(1, "TestTeam", 19);
  ASSERT_EQ(replies.size(), 1u + 1u + 1u + 18u + 1u);
  EXPECT_EQ(replies[0], "(init l 1 before_kick_off)");
  EXPECT_EQ(replies[1].rfind("(server_param (audio_cut_dist 50)", 0), 0u) << replies[1];
  EXPECT_EQ(replies[2].rfind("(player_param (allow_mult_default_type 0)", 0), 0u) << replies[2];
  for (int t = 0; t < 18; ++t)
    EXPECT_EQ(replies[3 + t].rfind("(player_type (id " + std::to_string(t) + ")", 0), 0u) << replies[3 + t];
  EXPECT_EQ(replies.back(), "(ok synch_see)");
  EXPECT_GT(socket_of(1), kOnlineCoachSocket);
  EXPECT_EQ(net.open.count(socket_of(1)), 1u);
  EXPECT_TRUE(stadium.player(Side::Left, 1).connected);
}

TEST_F(StadiumFixture, SidesUnumsAndTeamLimits) {
  init(1, "TestTeam", 19, true);
  EXPECT_EQ(init(2, "TestTeam").front(), "(init l 2 before_kick_off)");
  EXPECT_EQ(init(3, "OtherTeam").front(), "(init r 1 before_kick_off)");
  EXPECT_EQ(init(4, "ThirdTeam").front(), "(error no_more_team)");
  EXPECT_EQ(init(5, "TestTeam", 19, true).front(), "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_EQ(init(6, "TestTeam", 99).front(), "(error no_more_player_or_goalie_or_illegal_client_version)");
  // Errors come from the init port, not from a new socket.
  send(7, "(init Bad!Name (version 19))");
  EXPECT_EQ(net.last_socket_to(client(7)), kPlayerSocket);
  EXPECT_EQ(first(7), "(error illegal_teamname_or_too_long_teamname)");
  for (int u = 3; u <= 11; ++u) EXPECT_EQ(init(10 + u, "TestTeam").front(), "(init l " + std::to_string(u) + " before_kick_off)");
  EXPECT_EQ(init(30, "TestTeam").front(), "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_TRUE(body(Side::Left, 1).goalie);
  EXPECT_EQ(stadium.connected_players(), 12);
}

TEST_F(StadiumFixture, UnknownFirstDatagramAndOfflineCoach) {
  send(1, "(foo)");
  EXPECT_EQ(first(1), "(error unknown_command)");
  send(2, "(init (version 19))", kOfflineCoachSocket);
  EXPECT_EQ(first(2), "(error connected_offline_coach_without_coach_mode)");
  send(3, "(dash 100)");  // a command from an address that never sent init
  EXPECT_EQ(first(3), "(error unknown_command)");
}

TEST_F(StadiumFixture, OldVersionsGetNoSynchSeeUntilAsked) {
  auto replies = init(1, "Old", 15);
  EXPECT_EQ(replies.size(), 21u);
  EXPECT_NE(replies.back(), "(ok synch_see)");
  EXPECT_FALSE(stadium.player(Side::Left, 1).synch_see);
  command(1, "(synch_see)");
  EXPECT_EQ(first(1), "(ok synch_see)");
  EXPECT_TRUE(stadium.player(Side::Left, 1).synch_see);
}

TEST_F(StadiumFixture, ReplyPortIsEnforcedFromVersion8) {
  init(1, "New", 19);
  send(1, "(score)");  // to the init port
  EXPECT_EQ(first(1), "(error only_init_allowed_on_init_port)");
  init(2, "New", 7);
  send(2, "(score)");
  EXPECT_EQ(first(2), "(score 0 0 0)");
  // A second init from a connected address on the init port.
  send(1, "(init New (version 19))");
  EXPECT_EQ(first(1), "(error only_init_allowed_on_init_port)");
  // ... and on its own socket it is no command.
  command(1, "(init New (version 19))");
  EXPECT_EQ(first(1), "(error illegal_command_form)");
}

TEST_F(StadiumFixture, OnlyTheOwnerOfASocketCommandsItsPlayer) {
  init(1, "TestTeam");
  init(2, "TestTeam");
  // Client 2 writes to client 1's socket: dropped, player 1 does not move.
  std::string text = "(move -20 10)";
  text.push_back('\0');
  stadium.on_datagram(socket_of(1), client(2), text);
  EXPECT_NE(body(Side::Left, 1).pos.x, -20.0);
  command(1, "(move -20 10)");
  EXPECT_DOUBLE_EQ(body(Side::Left, 1).pos.x, -20.0);
  EXPECT_DOUBLE_EQ(body(Side::Left, 1).pos.y, 10.0);
  EXPECT_GE(stadium.stats().dropped, 1);
}

TEST_F(StadiumFixture, OneBodyCommandPerCycle) {
  init(1, "TestTeam");
  command(1, "(move -10 0)");
  engine.kick_off();
  stadium.simulation_step();
  command(1, "(dash 100)(dash 100)");
  stadium.simulation_step();
  EXPECT_EQ(body(Side::Left, 1).count.dash, 1);
  command(1, "(turn 10)(dash 100)");
  stadium.simulation_step();
  EXPECT_EQ(body(Side::Left, 1).count.turn, 1);
  EXPECT_EQ(body(Side::Left, 1).count.dash, 1);
  command(1, "(turn_neck 30)(turn_neck 30)(say hi)");
  EXPECT_EQ(body(Side::Left, 1).count.turn_neck, 1);
  EXPECT_EQ(body(Side::Left, 1).count.say, 1);
}

TEST_F(StadiumFixture, BadCommandsAreIllegalCommandFormAndEarlierOnesStay) {
  init(1, "TestTeam");
  net.take(client(1));
  command(1, "(fly 3)");
  EXPECT_EQ(first(1), "(error illegal_command_form)");
  command(1, "(dash 100");
  EXPECT_EQ(first(1), "(error illegal_command_form)");
  command(1, "(turn_neck 20)(bogus)(move -5 0)");
  auto r = net.take(client(1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0], "(error illegal_command_form)");
  EXPECT_EQ(body(Side::Left, 1).count.turn_neck, 1);
  EXPECT_EQ(body(Side::Left, 1).count.move, 0);
}

TEST_F(StadiumFixture, MissingNulGetsAWarningAndStillRuns) {
  init(1, "TestTeam");
  stadium.on_datagram(socket_of(1), client(1), "(move -30 5)");
  EXPECT_EQ(first(1), "(warning message_not_null_terminated)");
  EXPECT_DOUBLE_EQ(body(Side::Left, 1).pos.x, -30.0);
}

TEST_F(StadiumFixture, OkRepliesScoreAndCompression) {
  init(1, "TestTeam");
  init(2, "Other");
  command(1, "(clang (ver 8 8))");
  EXPECT_EQ(first(1), "(ok clang (ver 8 8))");
  command(1, "(gaussian_see)");
  EXPECT_EQ(first(1), "(ok gaussian_see)");
  command(1, "(compression 3)");
  EXPECT_EQ(first(1), "(warning compression_unsupported)");
  command(1, "(ear (off opp))");
  EXPECT_TRUE(net.take(client(1)).empty());
  EXPECT_FALSE(stadium.player(Side::Left, 1).ear.right_complete);
  EXPECT_TRUE(stadium.player(Side::Left, 1).ear.left_complete);
  command(2, "(score)");
  EXPECT_EQ(first(2), "(score 0 0 0)");
  command(1, "(sense_body)");
  EXPECT_EQ(first(1).rfind("(sense_body 0 (view_mode high normal)", 0), 0u);
}

TEST_F(StadiumFixture, ByeAndReconnect) {
  init(1, "TestTeam", 19, true);
  init(2, "TestTeam");
  command(2, "(bye)");
  EXPECT_FALSE(stadium.player(Side::Left, 2).connected);
  EXPECT_EQ(engine.find_player(Side::Left, 2), nullptr);
  EXPECT_EQ(net.open.count(sockets[2]), 0u);
  send(3, "(reconnect TestTeam 2)");
  auto r = net.take(client(3));
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r[0], "(reconnect l before_kick_off)");
  EXPECT_EQ(r.size(), 1u + 1u + 1u + 18u);
  EXPECT_TRUE(stadium.player(Side::Left, 2).connected);
  EXPECT_NE(engine.find_player(Side::Left, 2), nullptr);
  send(4, "(reconnect TestTeam 9)");
  EXPECT_EQ(first(4), "(error no_such_team_or_player)");
  // A new player after a bye still gets the next number (rcssserver counts joined players).
  EXPECT_EQ(init(5, "TestTeam").front(), "(init l 3 before_kick_off)");
}

TEST_F(StadiumFixture, NoReconnectDuringPlayOn) {
  init(1, "TestTeam");
  init(2, "Other");
  command(1, "(bye)");
  engine.change_play_mode(rcss::PlayMode::PlayOn);
  send(3, "(reconnect TestTeam 1)");
  EXPECT_EQ(first(3), "(error cannot_reconnect_while_playon)");
}

TEST_F(StadiumFixture, SynchModeWaitsForDoneOfEveryClient) {
  init(1, "A");
  init(2, "B");
  EXPECT_TRUE(stadium.all_done());
  stadium.send_think();
  EXPECT_EQ(net.take(client(1)).back(), "(think)");
  EXPECT_FALSE(stadium.all_done());
  command(1, "(turn 0)(done)");
  EXPECT_FALSE(stadium.all_done());
  command(2, "(done)");
  EXPECT_TRUE(stadium.all_done());
  // A player that leaves is not waited for.
  stadium.send_think();
  command(1, "(bye)");
  command(2, "(done)");
  EXPECT_TRUE(stadium.all_done());
}

TEST_F(StadiumFixture, OnlineCoach) {
  send(1, "(init TestTeam (version 19))", kOnlineCoachSocket);
  EXPECT_EQ(first(1), "(error no_such_team)");
  init(2, "TestTeam");
  send(1, "(init TestTeam (version 19))", kOnlineCoachSocket);
  auto r = net.take(client(1));
  ASSERT_EQ(r.size(), 1u + 1u + 1u + 18u);
  EXPECT_EQ(r[0], "(init l ok)");
  send(3, "(init TestTeam (version 19))", kOnlineCoachSocket);
  EXPECT_EQ(first(3), "(error already_have_coach)");
  // (eye on) on the coach's own socket.
  SocketId coach_socket = -1;
  for (SocketId s : net.open) coach_socket = std::max(coach_socket, s);
  send(1, "(eye on)", coach_socket);
  EXPECT_EQ(first(1), "(ok eye on)");
  stadium.send_coach_visuals();
  const std::string g = first(1);
  EXPECT_EQ(g.rfind("(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"TestTeam\" 1)", 0), 0u) << g;
  // Eye-on coaches take part in synch mode.
  stadium.send_think();
  command(2, "(done)");
  EXPECT_FALSE(stadium.all_done());
  send(1, "(done)", coach_socket);
  EXPECT_TRUE(stadium.all_done());
  // A player's say reaches the coach at once.
  net.sent.clear();
  command(2, "(say hello)");
  EXPECT_EQ(first(1), "(hear 0 (p \"TestTeam\" 1) \"hello\")");
}

TEST_F(StadiumFixture, SayIsHeardNextCycle) {
  init(1, "TestTeam");
  init(2, "TestTeam");
  command(1, "(move -10 0)");
  command(2, "(move -12 0)");
  command(1, "(say pass)");
  net.sent.clear();
  stadium.simulation_step();
  stadium.send_sense_body();
  auto r1 = net.take(client(1));
  auto r2 = net.take(client(2));
  EXPECT_NE(std::find(r1.begin(), r1.end(), "(hear 0 self \"pass\")"), r1.end());
  bool heard = false;
  for (const auto& m : r2) heard |= m.rfind("(hear 0 ", 0) == 0 && m.find("our 1 \"pass\")") != std::string::npos;
  EXPECT_TRUE(heard);
}

TEST_F(StadiumFixture, GarbageNeverCrashesAndKeepsTheServerServing) {
  init(1, "TestTeam");
  std::mt19937 rng(123);
  for (int k = 0; k < 2000; ++k) {
    std::string bytes(1 + rng() % 300, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    if (k % 3 == 0) bytes[0] = '(';
    const SocketId socks[] = {kPlayerSocket, kOfflineCoachSocket, kOnlineCoachSocket, socket_of(1), 99};
    stadium.on_datagram(socks[k % 5], client(k % 7), bytes);
  }
  stadium.on_datagram(socket_of(1), client(1), std::string(kMaxDatagram + 1, '('));
  net.sent.clear();
  command(1, "(score)");
  EXPECT_EQ(first(1), "(score 0 0 0)");
}

TEST_F(StadiumFixture, MonitorsGetParametersAndShowsAndAreCapped) {
  send(1, "(dispinit version 5)");
  auto r = net.take(client(1));
  ASSERT_EQ(r.size(), 1u + 1u + 18u);
  EXPECT_EQ(r[0].rfind("(server_param ", 0), 0u);
  init(2, "TestTeam");
  engine.kick_off();
  stadium.simulation_step();
  auto shows = net.take(client(1));
  ASSERT_EQ(shows.size(), 1u);
  EXPECT_EQ(shows[0].rfind("(show 1 ((b) 0 0 0 0) ((l 1)", 0), 0u) << shows[0];
  for (int i = 0; i < Stadium::kMaxMonitors + 3; ++i) send(100 + i, "(dispinit)");
  EXPECT_EQ(first(100 + Stadium::kMaxMonitors + 2), "(error no_more_monitor)");
}

TEST_F(StadiumFixture, SocketShortageIsConnectionFailed) {
  net.refuse_sockets = true;
  send(1, "(init TestTeam (version 19))");
  EXPECT_EQ(first(1), "(error connection_failed)");
}

struct AutoModeFixture : StadiumFixture {
  static ServerOptions options() {
    ServerOptions o = test_options();
    o.param.auto_mode = true;
    o.param.half_time = 3;  // 30 cycles
    o.param.kick_off_wait = 5;
    o.param.connect_wait = 8;
    o.param.game_over_wait = 4;
    return o;
  }
  AutoModeFixture() : StadiumFixture(options()) {}
};

TEST_F(AutoModeFixture, KicksOffAfterConnectWaitThenEndsAfterGameOverWait) {
  init(1, "Lefties");
  init(2, "Righties");
  int steps = 0;
  while (engine.play_mode() == rcss::PlayMode::BeforeKickOff && steps < 100) {
    stadium.simulation_step();
    ++steps;
  }
  // Not all 22 players are there, so connect_wait (8 cycles) decides.
  EXPECT_EQ(steps, 8);
  EXPECT_EQ(engine.play_mode(), rcss::PlayMode::KickOff_Left);
  while (stadium.alive() && steps < 1000) {
    stadium.simulation_step();
    ++steps;
  }
  EXPECT_FALSE(stadium.alive());
  EXPECT_EQ(engine.play_mode(), rcss::PlayMode::TimeOver);
  ASSERT_GE(output.size(), 2u);
  EXPECT_NE(std::find(output.begin(), output.end(), "Game Over. Exiting..."), output.end());
  EXPECT_EQ(output.back(), "Lefties 0 - 0 Righties");
}

struct SynchFixture : StadiumFixture {
  static ServerOptions options() {
    ServerOptions o = test_options();
    o.param.synch_mode = true;
    return o;
  }
  SynchFixture() : StadiumFixture(options()) {}
};

TEST_F(SynchFixture, ThinkPhaseCommandsRunWhenTheCycleEnds) {
  init(1, "A");
  init(2, "B");
  stadium.send_think();
  net.sent.clear();
  command(1, "(turn 60)(done)");
  command(2, "(turn 60)(score)");
  EXPECT_EQ(body(Side::Left, 1).count.turn, 0) << "kept until the cycle ends";
  EXPECT_TRUE(net.sent.empty());
  EXPECT_FALSE(stadium.all_done());
  command(2, "(done)");
  EXPECT_TRUE(stadium.all_done()) << "a kept (done) counts at once";
  stadium.cycle_completed();
  EXPECT_EQ(body(Side::Left, 1).count.turn, 1);
  EXPECT_EQ(body(Side::Right, 1).count.turn, 1);
  EXPECT_EQ(first(2).rfind("(score 0 0 0)", 0), 0u);
  // Outside the think phase commands run as they come; a (bye) that is kept ends the wait too.
  command(1, "(turn_neck 10)");
  EXPECT_EQ(body(Side::Left, 1).count.turn_neck, 1);
  stadium.send_think();
  command(1, "(bye)");
  command(2, "(done)");
  EXPECT_TRUE(stadium.all_done());
  stadium.think_timed_out();
  EXPECT_FALSE(stadium.player(Side::Left, 1).connected);
}

// The turn noise and everything else drawn while commands run does not depend on their arrival order.
TEST(SynchStadium, ArrivalOrderWithinACycleChangesNothing) {
  auto bodies = [](bool reversed) {
    ServerOptions opt = SynchFixture::options();
    opt.param.player_rand = 0.3;
    sim::Engine engine(opt.param, make_engine_options(opt, choose_seeds(opt)));
    FakeTransport net;
    Stadium stadium(opt, net, engine);
    std::vector<SocketId> sockets;
    for (int i = 0; i < 6; ++i) {
      const Endpoint from{0x7F000001u, static_cast<std::uint16_t>(41000 + i)};
      stadium.on_datagram(kPlayerSocket, from, std::string("(init ") + (i < 3 ? "A" : "B") + " (version 19))\0");
      sockets.push_back(net.last_socket_to(from));
    }
    std::vector<double> out;
    for (int cycle = 0; cycle < 3; ++cycle) {
      stadium.send_think();
      for (int k = 0; k < 6; ++k) {
        const int i = reversed ? 5 - k : k;
        const Endpoint from{0x7F000001u, static_cast<std::uint16_t>(41000 + i)};
        stadium.on_datagram(sockets[i], from, "(turn " + std::to_string(20 * (i + 1)) + ")(done)" + '\0');
      }
      stadium.cycle_completed();
      stadium.simulation_step();
    }
    for (const auto& p : engine.players())
      if (p.enabled) out.push_back(p.body);
    return out;
  };
  const std::vector<double> forward = bodies(false);
  ASSERT_EQ(forward.size(), 6u);
  EXPECT_EQ(forward, bodies(true));
}

TEST_F(AutoModeFixture, EndedConnectWaitKicksOffAtTheNextStep) {
  init(1, "Lefties");
  stadium.end_connect_wait();
  stadium.simulation_step();
  EXPECT_EQ(engine.play_mode(), rcss::PlayMode::KickOff_Left);
}

// The hold before the first cycle (GameLoop) waits for these: 22 players, and each expected coach either gone
// again or with (eye on).
struct ExpectCoachesFixture : StadiumFixture {
  static ServerOptions options() {
    ServerOptions o = test_options();
    o.expect_coaches = 2;
    return o;
  }
  ExpectCoachesFixture() : StadiumFixture(options()) {}
  SocketId coach(int i, const std::string& team) {
    send(i, "(init " + team + " (version 19))", kOnlineCoachSocket);
    const SocketId socket = net.last_socket_to(client(i));
    EXPECT_EQ(first(i), "(init " + std::string(team == "Lefties" ? "l" : "r") + " ok)");
    return socket;
  }
};

TEST_F(ExpectCoachesFixture, ReadyWithAllPlayersAndSettledCoaches) {
  for (int u = 0; u < 11; ++u) init(u, "Lefties", 19, u == 0);
  const SocketId left = coach(50, "Lefties");
  for (int u = 0; u < 10; ++u) init(20 + u, "Righties", 19, u == 0);
  send(50, "(bye)", left);
  EXPECT_FALSE(stadium.coach(Side::Left).connected);
  EXPECT_FALSE(stadium.expected_clients_ready()) << "21 players";
  init(30, "Righties");
  EXPECT_FALSE(stadium.expected_clients_ready()) << "one coach";
  const SocketId right = coach(51, "Righties");
  EXPECT_FALSE(stadium.expected_clients_ready()) << "the right coach may still send commands at any time";
  send(51, "(eye on)", right);
  EXPECT_TRUE(stadium.expected_clients_ready());
}

}  // namespace
}  // namespace fs::server
