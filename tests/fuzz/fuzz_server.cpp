// libFuzzer target for fs_server's datagram path without sockets: bytes go into Stadium::on_datagram as if
// received on one of the server's sockets from one of a few clients. Two players, an online coach and a monitor
// are connected first so the command, coach and monitor paths are reached; every few inputs the cycle runs.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <string_view>

#include "fs/server/engine_setup.h"
#include "fs/server/stadium.h"

namespace {

using namespace fs::server;

class NullTransport final : public Transport {
 public:
  std::optional<SocketId> open_socket() override {
    if (open_.size() > 64) return std::nullopt;
    open_.insert(next_);
    return next_++;
  }
  void close_socket(SocketId id) override { open_.erase(id); }
  void send(SocketId, const Endpoint&, std::string_view bytes) override { sent_bytes_ += bytes.size(); }
  std::size_t sent_bytes_ = 0;

 private:
  std::set<SocketId> open_;
  SocketId next_ = 3;
};

struct World {
  World() {
    opt.param.game_logging = false;
    opt.param.text_logging = false;
    opt.param.synch_mode = true;
    opt.param.auto_mode = true;
    opt.param.half_time = 2;
    opt.random_seed = 1;
    opt.player_random_seed = 1;
    engine = std::make_unique<fs::sim::Engine>(opt.param, make_engine_options(opt, choose_seeds(opt)));
    stadium = std::make_unique<Stadium>(opt, net, *engine);
    datagram(kPlayerSocket, 0, "(init FuzzL (version 19) (goalie))");
    datagram(kPlayerSocket, 1, "(init FuzzR (version 7))");
    datagram(kOnlineCoachSocket, 2, "(init FuzzL (version 19))");
    datagram(kPlayerSocket, 3, "(dispinit version 5)");
  }
  void datagram(SocketId s, int client, std::string_view text) {
    std::string b(text);
    b.push_back('\0');
    stadium->on_datagram(s, Endpoint{0x7F000001u, static_cast<std::uint16_t>(40000 + client)}, b);
  }

  ServerOptions opt;
  NullTransport net;
  std::unique_ptr<fs::sim::Engine> engine;
  std::unique_ptr<Stadium> stadium;
  long inputs = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static auto* world = new World();
  if (size < 2) return 0;
  if (!world->stadium->alive()) {
    delete world;
    world = new World();
  }
  // Byte 0: socket (0..2 listening, 3.. the client sockets opened above, one unknown); byte 1: sender.
  const SocketId socket = data[0] % 8;
  const int client = data[1] % 6;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 2), size - 2);
  if (!bytes.empty() && bytes.size() <= kMaxDatagram)
    world->stadium->on_datagram(socket, Endpoint{0x7F000001u, static_cast<std::uint16_t>(40000 + client)}, bytes);
  if (++world->inputs % 16 == 0) {
    world->stadium->simulation_step();
    world->stadium->send_sense_body();
    world->stadium->send_visuals();
    world->stadium->send_synch_visuals();
    world->stadium->send_coach_visuals();
    world->stadium->send_think();
  }
  return 0;
}
