// A short synch-mode game over real UDP: fs_server with 22 scripted clients started the way librcsc starts
// (init with version and goalie, synch_see, clang, several commands per datagram), to time_over.
#include <gtest/gtest.h>

#include <poll.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "fs/rcss/fullstate.h"
#include "fs/rcss/player_param.h"
#include "fs/rcss/player_type.h"
#include "fs/rcss/server_param.h"
#include "fs/rcss/simple_messages.h"
#include "fs/rcss/rcg_reader.h"
#include "server_process.h"
#include "udp_test_client.h"

namespace fs::server {
namespace {

namespace fsys = std::filesystem;
using testing::ServerProcess;
using testing::UdpTestClient;

std::string read_file(const fsys::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// Names of the server parameters whose values differ between two server_param messages.
std::set<std::string> differing_keys(const rcss::ServerParam& a, const rcss::ServerParam& b) {
  std::map<std::string, std::string> va, vb;
  auto collect = [](const rcss::ServerParam& p, std::map<std::string, std::string>& out) {
    p.visit([&](const char* name, const auto& v) {
      std::ostringstream s;
      s << v;
      out[name] = s.str();
    });
  };
  collect(a, va);
  collect(b, vb);
  std::set<std::string> diff;
  for (const auto& [k, v] : va)
    if (vb[k] != v) diff.insert(k);
  return diff;
}

struct Client {
  std::unique_ptr<UdpTestClient> udp;
  std::string team;
  bool goalie = false;
  int unum = 0;
  char side = '?';
  std::vector<std::string> handshake;   // everything up to the first sense_body
  bool in_game = false;
  std::optional<rcss::FullState> last_fullstate;
  std::vector<std::string> referee;     // (hear T referee MSG) texts
  int thinks = 0;
  std::optional<std::string> score_reply;
};

// Simple behaviour from fullstate: the left team chases the ball and kicks it at the right goal; the right team
// stands at its own goal line. Several commands per datagram, as librcsc sends them.
std::string decide(const Client& c) {
  if (!c.last_fullstate) return "(done)";
  const rcss::FullState& fs = *c.last_fullstate;
  if (fs.play_mode == "before_kick_off") {
    const double x = c.side == 'l' ? -5.0 - 3.0 * c.unum : -30.0 - c.unum;
    return "(move " + std::to_string(x) + " " + std::to_string(-20 + 4 * c.unum) + ")(done)";
  }
  if (c.side == 'r') return "(turn_neck 0)(done)";
  const rcss::FullState::Player* me = nullptr;
  for (const auto& p : fs.players)
    if (p.side == rcss::Side::Left && p.unum == c.unum) me = &p;
  if (!me) return "(done)";
  const double dx = fs.ball_x - me->x, dy = fs.ball_y - me->y;
  const double dist = std::hypot(dx, dy);
  const double to_ball = std::atan2(dy, dx) * 180.0 / M_PI;
  auto rel = [&](double a) {
    a -= me->body;
    while (a > 180) a -= 360;
    while (a < -180) a += 360;
    return a;
  };
  if (dist < 1.0) {
    const double to_goal = std::atan2(0.0 - fs.ball_y, 52.5 - fs.ball_x) * 180.0 / M_PI;
    return "(kick 100 " + std::to_string(rel(to_goal)) + ")(turn_neck 0)(done)";
  }
  if (std::abs(rel(to_ball)) > 15) return "(turn " + std::to_string(rel(to_ball)) + ")(done)";
  return "(dash 100)(done)";
}

TEST(MatchTest, ShortSynchGameOverUdpToTimeOver) {
  const fsys::path dir = fsys::temp_directory_path() / ("fs_match_" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  const std::vector<int> ports = testing::free_udp_ports(3);
  const int port = ports[0], coach_port = ports[1], olcoach_port = ports[2];
  ServerProcess server({"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(coach_port),
                        "server::olcoach_port=" + std::to_string(olcoach_port), "server::synch_mode=true",
                        "server::auto_mode=true", "server::fullstate_l=true", "server::fullstate_r=true",
                        "server::half_time=15", "server::nr_normal_halfs=2", "server::game_over_wait=5",
                        "server::kick_off_wait=5", "server::game_log_dir=" + dir.string(),
                        "server::text_log_dir=" + dir.string(), "server::game_log_fixed=true",
                        "server::game_log_fixed_name=match", "server::random_seed=5", "player::random_seed=3"},
                       (dir / "server.out").string());
  ASSERT_TRUE(server.started());
  ASSERT_TRUE(server.wait_ready(std::chrono::seconds(10))) << server.output();

  std::vector<Client> clients(22);
  for (int i = 0; i < 22; ++i) {
    Client& c = clients[i];
    c.udp = std::make_unique<UdpTestClient>(port);
    c.team = i < 11 ? "MatchL" : "MatchR";
    c.goalie = i == 0 || i == 11;
    c.udp->send("(init " + c.team + " (version 18)" + (c.goalie ? " (goalie)" : "") + ")");
    // librcsc waits for the init reply before the next client connects.
    auto reply = c.udp->receive(2000);
    ASSERT_TRUE(reply.has_value()) << "no init reply for client " << i;
    c.handshake.push_back(*reply);
    auto init = rcss::InitReply::parse(*reply);
    ASSERT_TRUE(init.ok()) << *reply;
    c.side = init->side == rcss::Side::Left ? 'l' : 'r';
    c.unum = init->unum;
    EXPECT_EQ(init->play_mode, rcss::PlayMode::BeforeKickOff);
    EXPECT_NE(c.udp->reply_port(), port);
    c.udp->send("(synch_see)");
    c.udp->send("(clang (ver 8 8))");
  }

  std::vector<pollfd> fds(22);
  for (int i = 0; i < 22; ++i) fds[i] = pollfd{clients[i].udp->fd(), POLLIN, 0};
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool quiet = false;
  while (!quiet && std::chrono::steady_clock::now() < until) {
    if (::poll(fds.data(), fds.size(), 1500) <= 0) {
      quiet = true;  // the server has gone (auto mode exit)
      break;
    }
    for (int i = 0; i < 22; ++i) {
      Client& c = clients[i];
      while (auto m = c.udp->try_receive()) {
        if (m->rfind("(sense_body", 0) == 0) c.in_game = true;
        if (!c.in_game) c.handshake.push_back(*m);
        if (m->rfind("(fullstate", 0) == 0) {
          auto fs = rcss::FullState::parse(*m);
          EXPECT_TRUE(fs.ok()) << *m;
          if (fs.ok()) c.last_fullstate = *fs;
        } else if (m->rfind("(hear ", 0) == 0 && m->find(" referee ") != std::string::npos) {
          c.referee.push_back(m->substr(m->find(" referee ") + 9, m->size() - m->find(" referee ") - 10));
        } else if (m->rfind("(score ", 0) == 0) {
          c.score_reply = *m;
        } else if (*m == "(think)") {
          ++c.thinks;
          std::string cmd = decide(c);
          if (c.last_fullstate && c.last_fullstate->play_mode == "time_over" && !c.score_reply) cmd = "(score)" + cmd;
          c.udp->send(cmd);
        }
      }
    }
  }
  const int rc = server.wait(std::chrono::seconds(10));
  const std::string out = server.output();
  ASSERT_EQ(rc, 0) << out;

  // Handshake, field by field against the captured rcssserver 19 forms (tests/data/server).
  const fsys::path data = fsys::path(std::getenv("FS_TEST_DATA")) / "server";
  auto captured_sp = rcss::ServerParam::parse(read_file(data / "captured_server_param.txt"));
  auto captured_pp = rcss::PlayerParam::parse(read_file(data / "captured_player_param.txt"));
  ASSERT_TRUE(captured_sp.ok());
  ASSERT_TRUE(captured_pp.ok());
  for (const Client& c : clients) {
    const auto& h = c.handshake;
    ASSERT_GE(h.size(), 24u) << c.team << " " << c.unum;
    EXPECT_EQ(h[0], std::string("(init ") + c.side + " " + std::to_string(c.unum) + " before_kick_off)");
    auto sp = rcss::ServerParam::parse(h[1]);
    ASSERT_TRUE(sp.ok()) << h[1].substr(0, 80);
    // Exactly the parameters given on the command line (or by the capture's own flags) differ.
    const std::set<std::string> expected = {"port",         "coach_port",   "olcoach_port",  "game_log_dir",
                                            "text_log_dir", "half_time",    "nr_normal_halfs", "game_over_wait",
                                            "kick_off_wait", "game_log_fixed", "game_log_fixed_name",
                                            // the capture's own log flags
                                            "game_log_dated", "text_log_dated", "text_log_fixed"};
    for (const std::string& k : differing_keys(*sp, *captured_sp))
      EXPECT_TRUE(expected.count(k)) << "server_param differs from the capture in " << k;
    auto pp = rcss::PlayerParam::parse(h[2]);
    ASSERT_TRUE(pp.ok());
    rcss::PlayerParam a = *pp, b = *captured_pp;
    a.random_seed = b.random_seed = 0;
    EXPECT_EQ(a, b);
    EXPECT_EQ(h[3], read_file(data / "captured_player_type_0.txt"));
    for (int t = 0; t < 18; ++t) EXPECT_TRUE(rcss::PlayerType::parse(h[3 + t]).ok());
    // v18: synch_see at init, then the replies to (synch_see) and (clang (ver 8 8)).
    EXPECT_EQ(h[21], "(ok synch_see)");
    EXPECT_NE(std::find(h.begin() + 22, h.end(), "(ok synch_see)"), h.end());
    EXPECT_NE(std::find(h.begin() + 22, h.end(), "(ok clang (ver 8 8))"), h.end());
    EXPECT_TRUE(c.udp->all_nul_terminated());
    EXPECT_GT(c.thinks, 300);
  }

  // Play modes as the referee announced them.
  const auto& ref = clients[0].referee;
  ASSERT_FALSE(ref.empty());
  EXPECT_EQ(ref.front(), "kick_off_l");
  EXPECT_NE(std::find(ref.begin(), ref.end(), "play_on"), ref.end());
  EXPECT_NE(std::find(ref.begin(), ref.end(), "kick_off_r"), ref.end()) << "second half kick-off";
  EXPECT_EQ(ref.back(), "time_over");
  int goals_l = 0, goals_r = 0;
  for (const auto& r : ref) {
    goals_l += r.rfind("goal_l_", 0) == 0;
    goals_r += r.rfind("goal_r_", 0) == 0;
  }

  // Score: the result line, the last fullstate and the (score) reply agree with the referee's goal calls.
  const std::string result = "MatchL " + std::to_string(goals_l) + " - " + std::to_string(goals_r) + " MatchR";
  EXPECT_NE(out.find("Game Over. Exiting..."), std::string::npos) << out;
  EXPECT_NE(out.find("\n" + result + "\n"), std::string::npos) << out;
  ASSERT_TRUE(clients[1].last_fullstate.has_value());
  EXPECT_EQ(clients[1].last_fullstate->score_our, goals_l);
  EXPECT_EQ(clients[1].last_fullstate->score_their, goals_r);
  ASSERT_TRUE(clients[12].score_reply.has_value());
  auto score = rcss::ScoreMessage::parse(*clients[12].score_reply);
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->our, goals_r);
  EXPECT_EQ(score->their, goals_l);

  // The game log parses with the rcss reader: ULG6, the parameter lines as sent, the play modes, the final
  // score and the result message, one show per played cycle.
  const fsys::path rcg = dir / "match.rcg";
  ASSERT_TRUE(fsys::exists(rcg)) << out;
  auto log = rcss::read_rcg_file(rcg.string());
  ASSERT_TRUE(log.ok()) << log.error().to_string();
  EXPECT_EQ(log->version, 6);
  EXPECT_EQ(log->server_param, clients[0].handshake[1]);
  EXPECT_EQ(log->player_param, clients[0].handshake[2]);
  EXPECT_EQ(log->player_types.size(), 18u);
  EXPECT_EQ(log->team_l, "MatchL");
  EXPECT_EQ(log->team_r, "MatchR");
  ASSERT_FALSE(log->play_modes.empty());
  EXPECT_EQ(log->play_modes.front().second, rcss::PlayMode::KickOff_Left);
  EXPECT_EQ(log->play_modes.back().second, rcss::PlayMode::TimeOver);
  EXPECT_GE(log->shows.size(), 300u);
  ASSERT_FALSE(log->shows.empty());
  EXPECT_EQ(log->shows.back().score_l, goals_l);
  EXPECT_EQ(log->shows.back().score_r, goals_r);
  EXPECT_EQ(log->shows.back().players.size(), 22u);
  bool result_msg = false;
  for (const auto& m : log->messages)
    result_msg |= m.text.find("(result ") == 0 &&
                  m.text.find("MatchL_" + std::to_string(goals_l) + "-vs-MatchR_" + std::to_string(goals_r)) !=
                      std::string::npos;
  EXPECT_TRUE(result_msg);
  EXPECT_TRUE(fsys::exists(dir / "match.csv"));
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::server

namespace fs::server {
namespace {

// Real-time mode: sense_body every 100 ms, see on the 150 ms grid for a v15 client and every second cycle for a
// synch_see (v19) client; SIGINT ends the server cleanly.
TEST(MatchTest, RealTimeModeTimingAndSigint) {
  namespace fsys = std::filesystem;
  const fsys::path dir = fsys::temp_directory_path() / ("fs_rt_" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  const std::vector<int> ports = testing::free_udp_ports(3);
  const int port = ports[0];
  testing::ServerProcess server(
      {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(ports[1]),
       "server::olcoach_port=" + std::to_string(ports[2]), "server::game_log_dir=" + dir.string(),
       "server::text_log_dir=" + dir.string()},
      (dir / "server.out").string());
  ASSERT_TRUE(server.wait_ready(std::chrono::seconds(10))) << server.output();
  testing::UdpTestClient old_client(port), new_client(port);
  old_client.send("(init RealTime (version 15))");
  new_client.send("(init RealTime (version 19))");
  std::map<std::string, int> old_count, new_count;
  auto head = [](const std::string& m) { return m.substr(1, m.find_first_of(" )") - 1); };
  const auto start = std::chrono::steady_clock::now();
  const auto window = std::chrono::milliseconds(2000);
  while (std::chrono::steady_clock::now() - start < window) {
    pollfd fds[2] = {{old_client.fd(), POLLIN, 0}, {new_client.fd(), POLLIN, 0}};
    ::poll(fds, 2, 20);
    while (auto m = old_client.try_receive()) ++old_count[head(*m)];
    while (auto m = new_client.try_receive()) ++new_count[head(*m)];
  }
  // 2 s: 20 sense_body; v15 sees every 150 ms (~13), v19 synch_see normal every 2nd cycle (~10). Bounds are
  // generous because the test machine may be loaded.
  EXPECT_GE(old_count["sense_body"], 14);
  EXPECT_LE(old_count["sense_body"], 22);
  EXPECT_GE(old_count["see"], 9);
  EXPECT_LE(old_count["see"], 15);
  EXPECT_GE(new_count["see"], 6);
  EXPECT_LE(new_count["see"], 11);
  EXPECT_GT(old_count["see"], new_count["see"]);
  EXPECT_EQ(old_count["think"], 0);
  server.signal(SIGINT);
  EXPECT_EQ(server.wait(std::chrono::seconds(5)), 0);
  const std::string out = server.output();
  EXPECT_NE(out.find("Interrupted. Exiting..."), std::string::npos) << out;
  EXPECT_NE(out.find("RealTime 0 - 0 null"), std::string::npos) << out;
  // The logs were closed and renamed (dated names, no incomplete.* left behind).
  EXPECT_FALSE(fsys::exists(dir / "incomplete.rcg"));
  EXPECT_FALSE(fsys::exists(dir / "incomplete.rcl"));
  int rcl = 0;
  for (const auto& e : fsys::directory_iterator(dir)) rcl += e.path().extension() == ".rcl";
  EXPECT_EQ(rcl, 1);
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::server

namespace fs::server {
namespace {

namespace fsys = std::filesystem;

// A 2 x 50-cycle synch game of 22 scripted clients (decide() above) and an online coach that changes player 2's
// type and leaves; `pace` is the pause before each init and before the coach's change. Returns the game log
// (whose server_param line has the ports: the same for both games).
std::string play_paced_game(const fsys::path& dir, std::chrono::milliseconds pace, const std::array<int, 3>& ports) {
  const int port = ports[0], olcoach_port = ports[2];
  testing::ServerProcess server(
      {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(ports[1]),
       "server::olcoach_port=" + std::to_string(olcoach_port), "server::synch_mode=true", "server::auto_mode=true",
       "server::fullstate_l=true", "server::fullstate_r=true", "server::half_time=5", "server::game_over_wait=5",
       "server::kick_off_wait=5", "server::connect_wait=200", "server::game_log_dir=" + dir.string(),
       "server::game_log_fixed=true", "server::game_log_fixed_name=match", "server::text_logging=false",
       "server::random_seed=9", "player::random_seed=4", "--expect-coaches", "1"},
      (dir / "server.out").string());
  EXPECT_TRUE(server.wait_ready(std::chrono::seconds(10))) << server.output();
  std::vector<Client> clients(22);
  testing::UdpTestClient coach(olcoach_port);
  for (int i = 0; i < 22; ++i) {
    Client& c = clients[i];
    std::this_thread::sleep_for(pace);
    c.udp = std::make_unique<UdpTestClient>(port);
    c.team = i < 11 ? "PaceL" : "PaceR";
    c.udp->send("(init " + c.team + " (version 19)" + (i % 11 == 0 ? " (goalie)" : "") + ")");
    auto reply = c.udp->receive(2000);
    EXPECT_TRUE(reply.has_value()) << "no init reply for client " << i;
    if (!reply) return {};
    auto init = rcss::InitReply::parse(*reply);
    c.side = init->side == rcss::Side::Left ? 'l' : 'r';
    c.unum = init->unum;
    if (i == 10) {
      coach.send("(init PaceL (version 19))");
      EXPECT_TRUE(coach.receive(2000).has_value()) << "no init reply for the coach";
    }
  }
  std::this_thread::sleep_for(pace);
  coach.send("(change_player_type 2 1)");
  std::vector<pollfd> fds(23);
  for (int i = 0; i < 22; ++i) fds[i] = pollfd{clients[i].udp->fd(), POLLIN, 0};
  fds[22] = pollfd{coach.fd(), POLLIN, 0};
  while (::poll(fds.data(), fds.size(), 1500) > 0) {
    while (auto m = coach.try_receive())
      if (m->rfind("(ok change_player_type", 0) == 0) coach.send("(bye)");
    for (Client& c : clients) {
      while (auto m = c.udp->try_receive()) {
        if (m->rfind("(fullstate", 0) == 0) {
          if (auto fs = rcss::FullState::parse(*m); fs.ok()) c.last_fullstate = *fs;
        } else if (*m == "(think)") {
          c.udp->send(decide(c));
        }
      }
    }
  }
  EXPECT_EQ(server.wait(std::chrono::seconds(10)), 0) << server.output();
  return read_file(dir / "match.rcg");
}

// fs_server holds cycle 0 until everyone is there, so the same seed gives the same game log byte for byte
// whether the clients connect at once or slowly (on rcssserver the T = 0 cycles, and their noise draws, would
// differ), and the coach's type change, coming late, still precedes the first cycle.
TEST(MatchTest, SameSeedSameGameLogWhateverTheConnectPace) {
  const fsys::path dir = fsys::temp_directory_path() / ("fs_pace_" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  const std::vector<int> picked = testing::free_udp_ports(3);
  const std::array<int, 3> ports{picked[0], picked[1], picked[2]};
  const std::string fast = play_paced_game(dir, std::chrono::milliseconds(0), ports);
  const std::string slow = play_paced_game(dir, std::chrono::milliseconds(60), ports);
  ASSERT_GT(fast.size(), 10000u);
  EXPECT_TRUE(fast == slow) << "the game logs differ from byte "
                            << std::mismatch(fast.begin(), fast.end(), slow.begin(), slow.end()).first - fast.begin();
  auto log = rcss::read_rcg_file((dir / "match.rcg").string());
  ASSERT_TRUE(log.ok()) << log.error().to_string();
  ASSERT_FALSE(log->shows.empty());
  // Player 2 of the left team played with type 1 from the first show on.
  const auto& first = log->shows.front().players;
  const auto p2 = std::find_if(first.begin(), first.end(),
                               [](const auto& p) { return p.side == rcss::Side::Left && p.unum == 2; });
  ASSERT_NE(p2, first.end());
  EXPECT_EQ(p2->type, 1);
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::server
