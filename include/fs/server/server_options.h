#pragma once
/// @file
/// fs_server's command line: rcssserver's `server::NAME=VALUE` items (also `-server::NAME=VALUE`,
/// `--server::NAME = VALUE`; rcss/conf/parser.cpp joins argv with spaces and needs the `=`), plus the
/// project's own switches (`--help`, `--version`, `--bind ADDR`, `--pre-kick-off-sleep MS`, `--expect-coaches N`).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/server_param.h"

namespace fs::server {

/// fs_server's parameter defaults: rcss::ServerParam's, which are the captured rcssserver's flags, except
/// nr_normal_halfs = 2 as in rcssserver 19 (a default game has two halves). rcssserver 19 also defaults to
/// nr_extra_halfs 2 and penalty_shoot_outs on; fs_server implements neither, so those stay 0 / off here and
/// asking for them is refused by ServerOptions::validate().
rcss::ServerParam fs_server_default_param();

/// Everything fs_server is started with. Defaults are rcssserver 19's, except the bind address (loopback) and
/// the unimplemented extra halves / penalty shoot-outs (see fs_server_default_param).
struct ServerOptions {
  /// Every `server::NAME` parameter (sent to clients in `(server_param ...)`).
  rcss::ServerParam param = fs_server_default_param();
  /// Local IPv4 address the three listening sockets and the per-client sockets bind to. rcssserver binds
  /// 0.0.0.0; we default to loopback so a test run never listens on the network (`--bind 0.0.0.0` for that).
  std::string bind_address = "127.0.0.1";
  /// `server::random_seed=N`: seed of the engine's RNG (noise, random shuffles). Unset = from the clock, as
  /// rcssserver does ("Simulator Random Seed" printed at start).
  std::optional<std::uint64_t> random_seed;
  /// `player::random_seed=N`: seed of the heterogeneous player types (rcssserver's PlayerParam); unset = clock.
  std::optional<std::uint64_t> player_random_seed;
  /// Synch mode only: wall-clock sleep per cycle (ms) while T == 0 and fewer than 22 players are connected.
  /// rcssserver sleeps 50 ms per cycle whenever T == 0 (stadium.cpp doSendThink), which is what makes
  /// `connect_wait` (40 cycles) mean ~2 s; we keep that pacing only while players are still missing, so a
  /// full 22-player game reaches kick-off at full speed. 0 = never sleep.
  int pre_kick_off_sleep_ms = 50;
  /// Synch auto mode: how many online coaches the hold before the first cycle waits for (0..2;
  /// Stadium::expected_clients_ready).
  int expect_coaches = 0;
  /// Synch mode: while waiting for (done), keep polling the sockets without blocking for this long (us) after
  /// the last datagram before sleeping in epoll. 0 (default) = always block: on the 2-core machine spinning took
  /// the CPU the clients need (bench/server: ~3000 cycles/s blocking vs ~2000 with 100 us of spinning).
  int synch_spin_us = 0;
  bool help = false;     ///< `--help` / `-h` / `help`: print usage and exit 0
  bool version = false;  ///< `--version` / `-v`: print the version and exit 0

  /// Refuses values that fs_server parses but cannot honour (message names the parameter, the value and why).
  Status validate() const;
};

/// Parses argv[1..argc-1]. Errors name the offending item: unknown parameter, bad value, missing '='.
Result<ServerOptions> parse_server_options(int argc, const char* const* argv);
/// Same, from already split arguments (tests).
Result<ServerOptions> parse_server_options(const std::vector<std::string>& args);

/// The `--help` text (one line per switch, then the parameter syntax).
std::string server_usage();

}  // namespace fs::server
