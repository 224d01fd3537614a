#pragma once
/// @file
/// The seam between the protocol logic (Stadium) and the sockets: the Stadium sends through a Transport and is
/// fed received datagrams by whoever owns the sockets (UdpTransport in production, a recording fake in tests).

#include <compare>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace fs::server {

/// rcssserver's message buffer size (MaxMesg): datagrams longer than this are dropped.
inline constexpr std::size_t kMaxDatagram = 8192;

/// An IPv4 UDP address in host byte order.
struct Endpoint {
  std::uint32_t address = 0;  ///< e.g. 0x7F000001 for 127.0.0.1
  std::uint16_t port = 0;
  auto operator<=>(const Endpoint&) const = default;
  /// "127.0.0.1:6000"
  std::string to_string() const;
};

struct EndpointHash {
  std::size_t operator()(const Endpoint& e) const noexcept {
    return std::hash<std::uint64_t>{}((std::uint64_t{e.address} << 16) | e.port);
  }
};

/// Identifies one of the server's sockets. The three listening sockets have fixed ids; per-client sockets
/// (rcssserver answers every client from a new ephemeral port) get ids from open_socket().
using SocketId = int;
inline constexpr SocketId kPlayerSocket = 0;        ///< server::port (players, monitors)
inline constexpr SocketId kOfflineCoachSocket = 1;  ///< server::coach_port
inline constexpr SocketId kOnlineCoachSocket = 2;   ///< server::olcoach_port

class Transport {
 public:
  virtual ~Transport() = default;
  /// A new socket on an ephemeral port of the bind address; nullopt if the system refuses one.
  virtual std::optional<SocketId> open_socket() = 0;
  /// Closes a per-client socket (no-op for the listening sockets and unknown ids).
  virtual void close_socket(SocketId id) = 0;
  /// Sends `bytes` as one datagram from socket `from` to `to`. Failures are logged by the transport and
  /// otherwise ignored (UDP: the client sees a lost message).
  virtual void send(SocketId from, const Endpoint& to, std::string_view bytes) = 0;
};

}  // namespace fs::server
