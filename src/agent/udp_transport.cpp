#include "fs/agent/udp_transport.h"

#include <array>
#include <boost/asio.hpp>
#include <stdexcept>

namespace fs::agent {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {
constexpr std::size_t kMaxMessage = 8192;  // rcssserver MaxMesg
}

struct UdpTransport::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint initial;
  udp::endpoint peer;
  std::array<char, kMaxMessage + 1> buffer{};
};

UdpTransport::UdpTransport(const std::string& host, int port) : impl_(std::make_unique<Impl>()) {
  udp::resolver resolver(impl_->io);
  boost::system::error_code ec;
  auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
  if (ec || results.empty()) throw std::runtime_error("cannot resolve " + host + ": " + ec.message());
  impl_->initial = impl_->peer = *results.begin();
  impl_->socket.open(udp::v4(), ec);
  if (ec) throw std::runtime_error("cannot open UDP socket: " + ec.message());
  impl_->socket.bind(udp::endpoint(udp::v4(), 0), ec);
  if (ec) throw std::runtime_error("cannot bind UDP socket: " + ec.message());
}

UdpTransport::~UdpTransport() {
  boost::system::error_code ec;
  impl_->socket.close(ec);
}

Status UdpTransport::send(std::string_view message) {
  std::string out(message);
  out.push_back('\0');
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(out), impl_->peer, 0, ec);
  if (ec) return Error{"send to " + impl_->peer.address().to_string() + ":" + std::to_string(impl_->peer.port()) +
                       " failed: " + ec.message()};
  return ok_status();
}

std::optional<std::string> UdpTransport::receive(int timeout_ms) {
  std::optional<std::string> result;
  udp::endpoint from;
  impl_->socket.async_receive_from(asio::buffer(impl_->buffer.data(), kMaxMessage), from,
                                   [&](const boost::system::error_code& ec, std::size_t n) {
                                     if (ec || n == 0) return;
                                     std::size_t len = n;
                                     while (len > 0 && impl_->buffer[len - 1] == '\0') --len;
                                     result.emplace(impl_->buffer.data(), len);
                                   });
  impl_->io.restart();
  impl_->io.run_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
  if (!result) {
    // Timed out: cancel the pending receive and let its handler run before the buffer is reused.
    impl_->socket.cancel();
    impl_->io.restart();
    impl_->io.run();
  }
  if (result && from.address() == impl_->initial.address()) impl_->peer = from;
  return result;
}

void UdpTransport::reset_peer() { impl_->peer = impl_->initial; }

}  // namespace fs::agent
