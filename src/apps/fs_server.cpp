// fs_server: the bundled rcssserver-compatible server. Thin main: options, sockets, loop; the work is in
// fs_server_lib (Stadium, GameLoop, UdpTransport).
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/spdlog.h>

#include "fs/server/engine_setup.h"
#include "fs/server/game_loop.h"
#include "fs/server/server_options.h"
#include "fs/server/stadium.h"
#include "fs/server/udp_socket.h"

int main(int argc, char** argv) {
  using namespace fs::server;
  auto parsed = parse_server_options(argc, argv);
  if (!parsed) {
    std::fprintf(stderr, "fs_server: %s\n", parsed.error().to_string().c_str());
    return 2;
  }
  ServerOptions opt = std::move(*parsed);
  if (opt.help) {
    std::cout << server_usage();
    return 0;
  }
  if (opt.version) {
    std::cout << "fs_server 0.1.0 (rcssserver 19 protocol, player versions 1-19)\n";
    return 0;
  }
  if (const fs::Status st = opt.validate(); !st) {
    std::fprintf(stderr, "fs_server: %s\n", st.error().to_string().c_str());
    return 2;
  }
  if (!parse_ipv4(opt.bind_address)) {
    std::fprintf(stderr, "fs_server: --bind %s is not an IPv4 address\n", opt.bind_address.c_str());
    return 2;
  }
  spdlog::set_pattern("%v");
  spdlog::set_level(opt.param.verbose ? spdlog::level::debug : spdlog::level::info);

  try {
    const Seeds seeds = choose_seeds(opt);
    std::cout << "Simulator Random Seed: " << seeds.simulator << "\n"
              << "Player Types Random Seed: " << seeds.player_types << std::endl;
    opt.random_seed = seeds.simulator;
    opt.player_random_seed = seeds.player_types;
    fs::sim::Engine engine(opt.param, make_engine_options(opt, seeds));
    boost::asio::io_context io;
    Stadium* stadium_ptr = nullptr;
    UdpTransport transport(io, opt.bind_address, static_cast<unsigned short>(opt.param.port),
                           static_cast<unsigned short>(opt.param.coach_port),
                           static_cast<unsigned short>(opt.param.olcoach_port),
                           [&stadium_ptr](SocketId s, const Endpoint& from, std::string_view bytes) {
                             if (stadium_ptr) stadium_ptr->on_datagram(s, from, bytes);
                           });
    Stadium stadium(opt, transport, engine);
    stadium.set_output([](const std::string& line) { std::cout << line << std::endl; });
    stadium_ptr = &stadium;
    GameLoop loop(io, stadium, opt);
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      spdlog::info("signal {}: ending the game", sig);
      stadium.finish(sig == SIGINT ? "Interrupted. Exiting..." : "Terminated. Exiting...");
      loop.stop();
    });
    std::cout << "fs_server: players on " << opt.bind_address << ":" << opt.param.port << ", online coach on "
              << opt.param.olcoach_port << (opt.param.synch_mode ? " (synch mode)" : " (real-time mode)")
              << std::endl;
    const LoopSummary summary = loop.run();
    stadium.finish("Exiting...");
    // A synch cycle before time_over that ended by the think timeout went on without someone's commands: a
    // seeded game that had one need not repeat.
    spdlog::info("{} cycles in {:.2f} s ({:.0f} cycles/s); think timeouts: {} before time_over, {} after",
                 summary.cycles, summary.wall_seconds, summary.cycles_per_second(), stadium.stats().missed_in_game,
                 stadium.stats().missed_cycles - stadium.stats().missed_in_game);
    transport.close_all();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_server: %s\n", e.what());
    return 1;
  }
  return 0;
}
