#pragma once
// Minimal blocking-free UDP client for the process-level tests (loopback only).

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>

namespace fs::server::testing {

class UdpTestClient {
 public:
  explicit UdpTestClient(int server_port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in me{};
    me.sin_family = AF_INET;
    me.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&me), sizeof me);
    ::fcntl(fd_, F_SETFL, O_NONBLOCK);
    peer_.sin_family = AF_INET;
    peer_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    peer_.sin_port = htons(static_cast<std::uint16_t>(server_port));
  }
  ~UdpTestClient() { if (fd_ >= 0) ::close(fd_); }
  UdpTestClient(const UdpTestClient&) = delete;
  UdpTestClient& operator=(const UdpTestClient&) = delete;

  int fd() const { return fd_; }
  /// Sends `text` + NUL to the current peer (the init port until the first reply arrives).
  void send(const std::string& text) {
    std::string b = text;
    b.push_back('\0');
    ::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  }
  void send_raw(const std::string& bytes) {
    ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  }
  /// One datagram if available (the NUL stripped); the first reply switches the peer to the reply port.
  std::optional<std::string> try_receive() {
    char buf[65536];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) return std::nullopt;
    if (!switched_) {
      reply_port_ = ntohs(from.sin_port);
      peer_ = from;
      switched_ = true;
    }
    std::string s(buf, static_cast<std::size_t>(n));
    nul_terminated_ &= !s.empty() && s.back() == '\0';
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  /// Waits up to `ms` for one datagram.
  std::optional<std::string> receive(int ms) {
    if (auto m = try_receive()) return m;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return std::nullopt;
    return try_receive();
  }
  int reply_port() const { return reply_port_; }
  bool all_nul_terminated() const { return nul_terminated_; }

 private:
  int fd_ = -1;
  sockaddr_in peer_{};
  bool switched_ = false;
  int reply_port_ = 0;
  bool nul_terminated_ = true;
};

}  // namespace fs::server::testing
