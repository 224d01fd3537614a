// A real match over UDP: fs_server (synch mode, short halves) against 22 fs_player processes (static formation,
// the same team code on both sides). Checks: all 22 connect and stay to the end, the server never answered a
// player with (error ...), the game reaches time_over, and the ball gets into both halves (from the .rcg).
// Goals are reported, not asserted (2 x 20 s halves rarely produce one).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "../support/child_process.h"

namespace {

namespace fsys = std::filesystem;
using fs::testing::bin_dir;
using fs::testing::Child;
using fs::testing::slurp;

TEST(ServerMatch, StaticTeamAgainstItselfPlaysAFullGame) {
  const std::string server = bin_dir() + "/fs_server", player = bin_dir() + "/fs_player";
  if (!fsys::exists(server) || !fsys::exists(player)) GTEST_SKIP() << "fs_server or fs_player not built";
  const fsys::path dir = fsys::temp_directory_path() / ("fs_server_match_" + std::to_string(::getpid()));
  fsys::remove_all(dir);
  fsys::create_directories(dir);
  const int port = 20000 + static_cast<int>(::getpid() % 20000);
  const std::string p = std::to_string(port);
  Child srv(server,
            {"server::port=" + p, "server::olcoach_port=" + std::to_string(port + 2),
             "server::coach_port=" + std::to_string(port + 1), "server::synch_mode=true", "server::auto_mode=true",
             "server::half_time=20", "server::nr_normal_halfs=2", "server::game_log_dir=" + dir.string(),
             "server::text_log_dir=" + dir.string(), "server::game_log_fixed=true", "server::text_log_fixed=true",
             "server::game_log_dated=false", "server::text_log_dated=false", "server::game_over_wait=10",
             "server::random_seed=5", "player::random_seed=5"},
            (dir / "server.out").string());
  ASSERT_TRUE(srv.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<std::unique_ptr<Child>> players;
  for (const std::string team : {"Left", "Right"}) {
    for (int u = 1; u <= 11; ++u) {
      std::vector<std::string> args = {"-h", "127.0.0.1", "-p", p, "-t", team, "--formation", "static",
                                       "--log", (dir / (team + std::to_string(u) + ".log")).string()};
      if (u == 1) args.push_back("-g");
      players.push_back(std::make_unique<Child>(player, args, (dir / (team + std::to_string(u) + ".out")).string()));
      std::this_thread::sleep_for(std::chrono::milliseconds(u == 1 ? 150 : 30));
    }
  }
  // 2 x 200 cycles in synch mode take a few seconds; allow plenty on a loaded machine.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (srv.poll() == Child::kRunning && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_NE(srv.poll(), Child::kRunning) << "server did not finish in time; see " << dir;
  for (int i = 0; i < 50; ++i) {
    bool all = true;
    for (auto& c : players) all = all && c->poll() != Child::kRunning;
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  const std::string out = slurp(dir / "server.out");
  int connected = 0;
  for (std::size_t at = out.find("connected."); at != std::string::npos; at = out.find("connected.", at + 1))
    ++connected;
  EXPECT_EQ(connected, 22) << out;
  for (std::size_t i = 0; i < players.size(); ++i) {
    EXPECT_EQ(players[i]->poll(), 0) << "player " << i << ": " << slurp(dir / ((i < 11 ? "Left" : "Right") +
                                                                               std::to_string(i % 11 + 1) + ".log"));
  }
  // No (error ...) from the server to any player (players log every error they receive).
  for (const auto& e : fsys::directory_iterator(dir)) {
    if (e.path().extension() != ".log") continue;
    EXPECT_EQ(slurp(e.path()).find("server error"), std::string::npos) << e.path();
  }
  // The .rcg: time_over reached, ball in both halves.
  std::string rcg;
  for (const auto& e : fsys::directory_iterator(dir))
    if (e.path().extension() == ".rcg") rcg = slurp(e.path());
  ASSERT_FALSE(rcg.empty()) << "no .rcg in " << dir;
  EXPECT_NE(rcg.find("time_over"), std::string::npos);
  const std::regex ball(R"(\(show (\d+) \(\(b\) (-?[0-9.]+) (-?[0-9.]+))");
  bool left = false, right = false;
  for (std::sregex_iterator it(rcg.begin(), rcg.end(), ball), end; it != end; ++it) {
    const double x = std::stod((*it)[2]);
    left |= x < -5.0;
    right |= x > 5.0;
  }
  EXPECT_TRUE(left && right) << "ball stayed in one half";
  std::smatch score;
  const std::regex team(R"(\(team \d+ Left Right (\d+) (\d+))");
  std::string last_score = "?";
  for (std::sregex_iterator it(rcg.begin(), rcg.end(), team), end; it != end; ++it)
    last_score = (*it)[1].str() + "-" + (*it)[2].str();
  std::printf("fs_server match Left vs Right (static, 2 x 200 cycles): %s, logs in %s\n", last_score.c_str(),
              dir.c_str());
  if (!HasFailure()) fsys::remove_all(dir);
}

}  // namespace
