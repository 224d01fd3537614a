#pragma once
// Starts fs_server (bin_dir()) as a child process for the process-level server tests and ends it by its pid.

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "../support/child_process.h"
#include "test_paths.h"

namespace fs::server::testing {

using fs::testing::free_udp_port;
using fs::testing::free_udp_ports;

class ServerProcess {
 public:
  /// `args` are fs_server's arguments; stdout and stderr go to `log_path`.
  ServerProcess(const std::vector<std::string>& args, const std::string& log_path)
      : log_path_(log_path), child_(fs::testing::bin_dir() + "/fs_server", args, log_path) {}
  bool started() const { return child_.started(); }
  /// Waits for the process to exit by itself; returns its exit code, or -1 on timeout.
  int wait(std::chrono::milliseconds timeout) {
    const int code = child_.wait(timeout);
    return code == fs::testing::Child::kRunning ? -1 : code;
  }
  void signal(int sig) { child_.signal(sig); }
  std::string output() const { return fs::testing::slurp(log_path_); }
  /// Waits until the server printed its "players on" line (sockets bound).
  bool wait_ready(std::chrono::milliseconds timeout) const {
    return fs::testing::wait_for_text(log_path_, "players on", timeout);
  }

 private:
  std::string log_path_;
  fs::testing::Child child_;
};

}  // namespace fs::server::testing
