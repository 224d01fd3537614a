// fs_coach: the team's online coach (rcssserver's olcoach port, like helios-base's sample_coach): before
// kick-off it gives each player a heterogeneous type chosen for its role (fs_coach_lib). Thin main.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>

#include "fs/agent/udp_transport.h"
#include "fs/coach/coach_agent.h"

int main(int argc, char** argv) {
  CLI::App app{"fs_coach: online coach of formation-strategy (heterogeneous player types per role)"};
  app.set_help_flag("--help", "print this help and exit");  // -h is the host, as in helios-base
  std::string host = "127.0.0.1", log_file;
  int port = 6002;
  fs::coach::CoachOptions opt;
  bool keep_default = false;
  app.add_option("-h,--host", host, "server host");
  app.add_option("-p,--port", port, "the server's online coach port (server::olcoach_port)")->check(CLI::Range(1, 65535));
  app.add_option("-t,--team", opt.team, "team name (the players' -t)")->required();
  app.add_flag("--default-types", keep_default, "choose no player types (the server assigns 0, 1, 2, ... at kick-off)");
  app.add_option("--log", log_file, "log file");
  CLI11_PARSE(app, argc, argv);
  opt.change_types = !keep_default;
  std::shared_ptr<spdlog::logger> logger;
  if (!log_file.empty()) {
    try {
      logger = spdlog::basic_logger_mt("fs_coach", log_file, true);
      logger->flush_on(spdlog::level::info);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fs_coach: cannot open log %s: %s\n", log_file.c_str(), e.what());
      return 1;
    }
  }
  try {
    fs::agent::UdpTransport transport(host, port);
    fs::agent::SteadyClock clock;
    fs::coach::CoachAgent coach(opt, transport, clock, [&](std::string_view s) {
      if (logger) logger->info("{}", s);
    });
    const auto result = coach.run();
    if (logger) logger->info("exit {}: {}", result.code, result.reason);
    if (result.code != 0) std::fprintf(stderr, "fs_coach %s: %s\n", opt.team.c_str(), result.reason.c_str());
    return result.code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_coach: %s\n", e.what());
    return 2;
  }
}
