#pragma once
/// @file
/// All of fs_server's socket code: a UDP socket over (header-only) Boost.Asio, and UdpTransport, the Transport
/// that owns the listening sockets and the per-client sockets. Modelled on Ableton Link's
/// platforms/asio/Socket.hpp: a fixed receive buffer of kMaxDatagram bytes, the handler is called only for
/// 0 < n <= kMaxDatagram, errors are logged and the receive is re-armed, nothing throws out of the I/O loop.

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "fs/server/transport.h"

namespace fs::server {

/// One bound UDP socket with a perpetual asynchronous receive.
/// Lifetime: owned through shared_ptr because the pending receive handler keeps the socket alive until the
/// I/O context drops it (the Link pattern for asynchronous lifetimes).
class UdpSocket : public std::enable_shared_from_this<UdpSocket> {
 public:
  /// Called with the sender and the datagram bytes (valid during the call only).
  using Handler = std::function<void(const Endpoint& from, std::string_view bytes)>;

  /// Opens and binds to `address:port` (port 0 = ephemeral). Throws boost::system::system_error on failure
  /// (socket set-up is a boundary: caught by the caller).
  UdpSocket(boost::asio::io_context& io, const std::string& address, unsigned short port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Starts receiving; `handler` runs on the I/O context's thread.
  void listen(Handler handler);
  /// Sends synchronously (UDP sends do not block in practice); errors are logged, not thrown.
  void send_to(const Endpoint& to, std::string_view bytes);
  /// Closes the socket (error_code overloads, never throws); a pending receive completes with an error.
  void close();
  unsigned short local_port() const { return local_port_; }

 private:
  void arm();

  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint sender_;
  // One extra byte so that an oversized datagram is seen as longer than kMaxDatagram and dropped.
  std::array<char, kMaxDatagram + 1> buffer_{};
  Handler handler_;
  unsigned short local_port_ = 0;
  bool closed_ = false;
};

/// The production Transport: three listening sockets plus one socket per client, all on `address`.
class UdpTransport final : public Transport {
 public:
  /// Called for every received datagram with the id of the socket it arrived on.
  using Receiver = std::function<void(SocketId socket, const Endpoint& from, std::string_view bytes)>;

  /// Binds the three listening sockets (player, offline coach, online coach ports). Throws on failure.
  UdpTransport(boost::asio::io_context& io, std::string address, unsigned short player_port,
               unsigned short offline_coach_port, unsigned short online_coach_port, Receiver receiver);
  ~UdpTransport() override;

  std::optional<SocketId> open_socket() override;
  void close_socket(SocketId id) override;
  void send(SocketId from, const Endpoint& to, std::string_view bytes) override;

  /// Local port of a socket (0 if unknown): tests and logs.
  unsigned short local_port(SocketId id) const;
  /// Closes every socket.
  void close_all();

 private:
  void add(SocketId id, std::shared_ptr<UdpSocket> socket);

  boost::asio::io_context& io_;
  std::string address_;
  Receiver receiver_;
  std::map<SocketId, std::shared_ptr<UdpSocket>> sockets_;
  SocketId next_id_ = 3;
};

/// Parses a dotted IPv4 address ("127.0.0.1") to host order; nullopt for anything else.
std::optional<std::uint32_t> parse_ipv4(std::string_view text);

}  // namespace fs::server
