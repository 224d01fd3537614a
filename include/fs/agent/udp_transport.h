#pragma once
/// @file
/// The only socket code of the player: Boost.Asio UDP to rcssserver. Sends to HOST:PORT until the first reply,
/// then to the per-client port the server answers from (rcssserver >= 8 requires it).

#include <memory>
#include <string>

#include "fs/agent/transport.h"

namespace fs::agent {

class UdpTransport final : public Transport {
 public:
  /// Resolves `host` and opens the socket; throws std::runtime_error on failure (boundary: caught in main).
  UdpTransport(const std::string& host, int port);
  ~UdpTransport() override;

  Status send(std::string_view message) override;
  std::optional<std::string> receive(int timeout_ms) override;
  void reset_peer() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fs::agent
