#pragma once
// A child process for the process-level tests (fs_server, fs_player): stdout and stderr to one file, killed by
// its pid when still running at destruction; plus the small helpers those tests share.

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs::testing {

/// FS_BIN_DIR (cmake/FsTesting.cmake), else the directory of the running test binary (build/bin).
inline std::string bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR")) return d;
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

class Child {
 public:
  Child(const std::string& exe, std::vector<std::string> args, const std::string& out) {
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0 && code_ == kRunning) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  /// Exit code (128 + signal when killed), or kRunning while it still runs.
  int poll() {
    if (pid_ <= 0) return -1;
    if (code_ != kRunning) return code_;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return code_;
  }
  /// Polls until the process ended or `timeout` passed; returns poll().
  int wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (poll() == kRunning && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return poll();
  }
  void signal(int sig) {
    if (pid_ > 0 && code_ == kRunning) ::kill(pid_, sig);
  }
  static constexpr int kRunning = -1000;

 private:
  pid_t pid_ = -1;
  int code_ = kRunning;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `n` distinct UDP ports on loopback, none of them in `besides`, that were free a moment ago. Every socket stays
/// bound until all are picked: picked and released one at a time, the kernel may hand out the same port twice
/// (a server given one port for players and coach then refuses to start).
inline std::vector<int> free_udp_ports(std::size_t n, const std::vector<int>& besides = {}) {
  std::vector<int> fds, ports;
  while (ports.size() < n && fds.size() < n + besides.size() + 8) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) break;
    fds.push_back(fd);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      continue;
    const int port = ntohs(a.sin_port);
    if (std::find(besides.begin(), besides.end(), port) == besides.end()) ports.push_back(port);
  }
  for (int fd : fds) ::close(fd);
  ports.resize(n, 0);
  return ports;
}

/// A UDP port on loopback that was free a moment ago.
inline int free_udp_port() { return free_udp_ports(1)[0]; }

/// Waits until `file` contains `text`.
inline bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                          std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (slurp(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace fs::testing
