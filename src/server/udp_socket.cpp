#include "fs/server/udp_socket.h"

#include <boost/asio/ip/address_v4.hpp>
#include <spdlog/spdlog.h>

namespace fs::server {
namespace asio = boost::asio;
using asio::ip::udp;

std::string Endpoint::to_string() const {
  return asio::ip::address_v4(address).to_string() + ":" + std::to_string(port);
}

std::optional<std::uint32_t> parse_ipv4(std::string_view text) {
  boost::system::error_code ec;
  const auto a = asio::ip::make_address_v4(std::string(text), ec);
  if (ec) return std::nullopt;
  return a.to_uint();
}

UdpSocket::UdpSocket(asio::io_context& io, const std::string& address, unsigned short port) : socket_(io) {
  const udp::endpoint local(asio::ip::make_address_v4(address), port);
  socket_.open(udp::v4());
  socket_.bind(local);
  local_port_ = socket_.local_endpoint().port();
}

UdpSocket::~UdpSocket() { close(); }

void UdpSocket::listen(Handler handler) {
  handler_ = std::move(handler);
  arm();
}

void UdpSocket::arm() {
  if (closed_) return;
  // The handler holds a weak reference: a closed and released socket does not keep itself alive.
  std::weak_ptr<UdpSocket> weak = weak_from_this();
  socket_.async_receive_from(asio::buffer(buffer_), sender_, [weak](const boost::system::error_code& ec,
                                                                    std::size_t n) {
    auto self = weak.lock();
    if (!self || self->closed_) return;
    if (ec) {
      if (ec != asio::error::operation_aborted)
        spdlog::warn("udp port {}: receive failed: {}", self->local_port_, ec.message());
    } else if (n > 0 && n <= kMaxDatagram && self->sender_.address().is_v4()) {
      const Endpoint from{self->sender_.address().to_v4().to_uint(), self->sender_.port()};
      try {
        self->handler_(from, std::string_view(self->buffer_.data(), n));
      } catch (const std::exception& e) {
        // Protocol code returns errors as data; this is the last line of defence for the I/O loop.
        spdlog::error("udp port {}: handler threw: {}", self->local_port_, e.what());
      }
    } else if (n > kMaxDatagram) {
      spdlog::debug("udp port {}: dropped a datagram longer than {} bytes", self->local_port_, kMaxDatagram);
    }
    self->arm();
  });
}

void UdpSocket::send_to(const Endpoint& to, std::string_view bytes) {
  if (closed_) return;
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(bytes.data(), bytes.size()),
                  udp::endpoint(asio::ip::address_v4(to.address), to.port), 0, ec);
  if (ec) spdlog::debug("udp port {}: send to {} failed: {}", local_port_, to.to_string(), ec.message());
}

void UdpSocket::close() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ec;
  socket_.cancel(ec);
  socket_.close(ec);
}

UdpTransport::UdpTransport(asio::io_context& io, std::string address, unsigned short player_port,
                           unsigned short offline_coach_port, unsigned short online_coach_port, Receiver receiver)
    : io_(io), address_(std::move(address)), receiver_(std::move(receiver)) {
  add(kPlayerSocket, std::make_shared<UdpSocket>(io_, address_, player_port));
  add(kOfflineCoachSocket, std::make_shared<UdpSocket>(io_, address_, offline_coach_port));
  add(kOnlineCoachSocket, std::make_shared<UdpSocket>(io_, address_, online_coach_port));
}

UdpTransport::~UdpTransport() { close_all(); }

void UdpTransport::add(SocketId id, std::shared_ptr<UdpSocket> socket) {
  socket->listen([this, id](const Endpoint& from, std::string_view bytes) { receiver_(id, from, bytes); });
  sockets_[id] = std::move(socket);
}

std::optional<SocketId> UdpTransport::open_socket() {
  try {
    const SocketId id = next_id_++;
    add(id, std::make_shared<UdpSocket>(io_, address_, 0));
    return id;
  } catch (const std::exception& e) {
    spdlog::error("cannot open a client socket on {}: {}", address_, e.what());
    return std::nullopt;
  }
}

void UdpTransport::close_socket(SocketId id) {
  if (id <= kOnlineCoachSocket) return;
  auto it = sockets_.find(id);
  if (it == sockets_.end()) return;
  it->second->close();
  sockets_.erase(it);
}

void UdpTransport::send(SocketId from, const Endpoint& to, std::string_view bytes) {
  auto it = sockets_.find(from);
  if (it == sockets_.end()) return;
  it->second->send_to(to, bytes);
}

unsigned short UdpTransport::local_port(SocketId id) const {
  auto it = sockets_.find(id);
  return it == sockets_.end() ? 0 : it->second->local_port();
}

void UdpTransport::close_all() {
  for (auto& [id, s] : sockets_) s->close();
  sockets_.clear();
}

}  // namespace fs::server
