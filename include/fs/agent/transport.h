#pragma once
/// @file
/// What the agent loop needs from the outside world: a datagram `Transport` and a `Clock` (Ableton Link style:
/// injected, so tests run a scripted conversation with a fake transport and a manual clock, no sockets).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "fs/common/result.h"

namespace fs::agent {

class Transport {
 public:
  virtual ~Transport() = default;
  /// Sends one datagram (the transport appends the NUL terminator) to the current peer.
  virtual Status send(std::string_view message) = 0;
  /// Waits at most `timeout_ms` for one datagram; nullopt on timeout. The NUL terminator is stripped.
  virtual std::optional<std::string> receive(int timeout_ms) = 0;
  /// Sends the next datagrams to the server's initial port again (before `(init)` / `(reconnect)`); replies
  /// then re-bind the peer to the port they came from.
  virtual void reset_peer() = 0;
};

class Clock {
 public:
  virtual ~Clock() = default;
  /// Milliseconds on a monotonic clock.
  virtual std::int64_t now_ms() const = 0;
};

class SteadyClock final : public Clock {
 public:
  std::int64_t now_ms() const override {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

}  // namespace fs::agent
