#pragma once
// A Transport that records every datagram instead of sending it (Ableton Link's test Interface idea).

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "fs/server/transport.h"

namespace fs::server::testing {

class FakeTransport final : public Transport {
 public:
  struct Sent {
    SocketId from;
    Endpoint to;
    std::string text;  // without the trailing NUL (which every server message must have)
  };

  std::optional<SocketId> open_socket() override {
    if (refuse_sockets) return std::nullopt;
    open.insert(next);
    return next++;
  }
  void close_socket(SocketId id) override { open.erase(id); }
  void send(SocketId from, const Endpoint& to, std::string_view bytes) override {
    EXPECT_FALSE(bytes.empty());
    EXPECT_EQ(bytes.back(), '\0') << "server message without NUL: " << bytes;
    sent.push_back({from, to, std::string(bytes.substr(0, bytes.empty() ? 0 : bytes.size() - 1))});
  }

  /// Texts sent to `to` (in order), and forget them.
  std::vector<std::string> take(const Endpoint& to) {
    std::vector<std::string> out;
    std::vector<Sent> rest;
    for (auto& s : sent) {
      if (s.to == to) out.push_back(s.text);
      else rest.push_back(std::move(s));
    }
    sent = std::move(rest);
    return out;
  }
  /// The socket the last message to `to` came from.
  SocketId last_socket_to(const Endpoint& to) const {
    for (auto it = sent.rbegin(); it != sent.rend(); ++it)
      if (it->to == to) return it->from;
    return -1;
  }

  std::vector<Sent> sent;
  std::set<SocketId> open;
  SocketId next = 3;
  bool refuse_sockets = false;
};

}  // namespace fs::server::testing
