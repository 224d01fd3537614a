// fs_player as a process: its command line (the RoboCup-style options, exit code 1 for bad ones) and how it
// ends against a real fs_server that refuses it or goes away (non-zero exit, one line on stderr).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../support/child_process.h"

namespace {

namespace fsys = std::filesystem;
using namespace std::chrono_literals;
using fs::testing::bin_dir;
using fs::testing::Child;
using fs::testing::free_udp_port;
using fs::testing::free_udp_ports;
using fs::testing::slurp;
using fs::testing::wait_for_text;

class PlayerProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    player_ = bin_dir() + "/fs_player";
    server_ = bin_dir() + "/fs_server";
    if (!fsys::exists(player_) || !fsys::exists(server_)) GTEST_SKIP() << "fs_player or fs_server not built";
    dir_ = fsys::temp_directory_path() /
           ("fs_player_process_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fsys::remove_all(dir_);
    fsys::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure() && !dir_.empty()) fsys::remove_all(dir_);
  }
  /// Runs fs_player to its end; returns the exit code, `out` = its stdout + stderr.
  int run_player(const std::vector<std::string>& args, std::string* out) {
    const fsys::path file = dir_ / "player.out";
    Child c(player_, args, file.string());
    const int code = c.wait(20s);
    *out = slurp(file);
    return code;
  }
  /// fs_server on a free port (synch mode, no auto mode: the game never starts by itself).
  std::unique_ptr<Child> start_server(int port, bool synch = true) {
    const std::vector<int> coach_ports = free_udp_ports(2, {port});
    auto s = std::make_unique<Child>(
        server_,
        std::vector<std::string>{"server::port=" + std::to_string(port),
                                 "server::coach_port=" + std::to_string(coach_ports[0]),
                                 "server::olcoach_port=" + std::to_string(coach_ports[1]),
                                 std::string("server::synch_mode=") + (synch ? "true" : "false"),
                                 "server::auto_mode=false", "server::game_logging=false",
                                 "server::text_logging=false"},
        (dir_ / "server.out").string());
    EXPECT_TRUE(wait_for_text(dir_ / "server.out", "players on", 10s)) << slurp(dir_ / "server.out");
    return s;
  }
  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

  std::string player_, server_;
  fsys::path dir_;
};

TEST_F(PlayerProcess, HelpNamesTheRoboCupStyleOptions) {
  std::string out;
  EXPECT_EQ(run_player({"--help"}, &out), 0);
  for (const char* opt : {"-h,--host", "-p,--port", "-t,--team", "-g,--goalie", "--version", "--formations",
                          "--formation", "--contexts", "--assignment", "--marking", "--seed", "--log", "--trace",
                          "--ignore-fullstate", "--server-timeout", "--help"})
    EXPECT_NE(out.find(opt), std::string::npos) << opt << " missing in\n" << out;
}

TEST_F(PlayerProcess, BadOptionsExitWithCodeOne) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--no-such-option"}, {"--version", "99"}, {"--formation", "diamond"},
        {"--assignment", "maybe"}, {"--marking", "zonal"}, {"-p", "not-a-port"}}) {
    std::string out;
    EXPECT_EQ(run_player(args, &out), 1) << args[0] << ": " << out;
    EXPECT_FALSE(out.empty()) << args[0];
  }
  // A team name the server would refuse is caught before connecting.
  std::string out;
  EXPECT_EQ(run_player({"-t", "Bad!Name", "-p", std::to_string(free_udp_port())}, &out), 1) << out;
  EXPECT_NE(out.find("team=Bad!Name"), std::string::npos) << out;
}

TEST_F(PlayerProcess, RefusedInitExitsOneWithTheServersReasonOnOneLine) {
  const int port = free_udp_port();
  auto server = start_server(port);
  const std::string p = std::to_string(port);
  // The second goalie of a team is refused by the server (as rcssserver 19 does:
  // no_more_player_or_goalie_or_illegal_client_version).
  Child goalie(player_, {"-p", p, "-t", "Keepers", "-g", "--log", (dir_ / "goalie.log").string()},
               (dir_ / "goalie.out").string());
  ASSERT_TRUE(wait_for_text(dir_ / "goalie.log", "connected as l 1", 10s)) << slurp(dir_ / "goalie.out");
  std::string out;
  EXPECT_EQ(run_player({"-p", p, "-t", "Keepers", "-g"}, &out), 1) << out;
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("server refused init: (error no_more_player_or_goalie_or_illegal_client_version)"),
            std::string::npos)
      << out;
  EXPECT_EQ(goalie.poll(), Child::kRunning);  // the first goalie is still in the game
}

TEST_F(PlayerProcess, ServerGoneExitsTwoAfterTryingToReconnect) {
  const int port = free_udp_port();
  auto server = start_server(port);
  const fsys::path log = dir_ / "player.log";
  Child player(player_,
               {"-p", std::to_string(port), "-t", "Lonely", "--log", log.string(), "--server-timeout", "4000"},
               (dir_ / "player.out").string());
  ASSERT_TRUE(wait_for_text(log, "connected as l 1", 10s)) << slurp(dir_ / "player.out");
  server->signal(SIGKILL);
  EXPECT_EQ(server->wait(5s), 128 + SIGKILL);
  // 3 s of silence: (reconnect) to the init port; 4 s: give up with exit code 2.
  EXPECT_EQ(player.wait(15s), 2) << slurp(log);
  const std::string out = slurp(dir_ / "player.out");
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("fs_player Lonely: server gone: no message for 4 s"), std::string::npos) << out;
  EXPECT_NE(slurp(log).find("server silent; trying (reconnect)"), std::string::npos) << slurp(log);
}

TEST_F(PlayerProcess, ActsEveryCycleInRealTimeAndInSynchMode) {
  // Before kick-off the server still runs its cycles (time stays 0): a player that acts writes one trace row per
  // cycle. Real-time: on each sense_body (every 100 ms); synch: on each (think), answered with (done) - without
  // the (done) a synch server would not start the next cycle.
  for (const bool synch : {false, true}) {
    const int port = free_udp_port();
    auto server = start_server(port, synch);
    const fsys::path trace = dir_ / (synch ? "synch.trace.csv" : "realtime.trace.csv");
    Child player(player_,
                 {"-p", std::to_string(port), "-t", "Solo", "--trace", trace.string(), "--server-timeout", "3100"},
                 (dir_ / "player.out").string());
    std::this_thread::sleep_for(2s);
    EXPECT_EQ(player.poll(), Child::kRunning) << slurp(dir_ / "player.out");
    // Ending the server lets the player end by itself (exit 2), so its trace is complete.
    server->signal(SIGKILL);
    EXPECT_EQ(player.wait(10s), 2) << slurp(dir_ / "player.out");
    const std::string rows = slurp(trace);
    EXPECT_GE(lines(rows) - 1, 8) << (synch ? "synch" : "real-time") << " mode:\n" << rows;
    EXPECT_NE(rows.find(",l,1,"), std::string::npos) << rows;
  }
}

}  // namespace
