// fs_player: one rcssserver client of the formation-strategy team. Thin main: options, logging, exit codes.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "fs/agent/formation.h"
#include "fs/agent/player_agent.h"
#include "fs/agent/sbsp_dump.h"
#include "fs/agent/udp_transport.h"
#include "fs/assign/mark_weights.h"

int main(int argc, char** argv) {
  CLI::App app{"fs_player: a formation-strategy player for rcssserver (protocol v7-19)"};
  app.set_help_flag("--help", "Print this help and exit");
  std::string host = "127.0.0.1";
  int port = 6000;
  fs::agent::AgentOptions opt;
  std::string formation_kind = "static";
  std::string formations_dir;
  std::uint64_t seed = 1;
  std::string log_file, trace_file, contexts_file;
  int dump_sbsp = -1;
  std::string assignment = "on", role_memory = "home", mark_weights_file, marking = "weights";
  app.add_option("-h,--host", host, "Server host")->capture_default_str();
  app.add_option("-p,--port", port, "Server player port")->capture_default_str();
  app.add_option("-t,--team", opt.team, "Team name (1-15 chars of [-+_a-zA-Z0-9])")->capture_default_str();
  app.add_flag("-g,--goalie", opt.goalie, "Connect as the goalie");
  app.add_option("--version", opt.version, "Protocol version")->capture_default_str()->check(CLI::Range(7, 19));
  app.add_option("--formation", formation_kind, "Formation source: learned | static | sbsp")
      ->capture_default_str()
      ->check(CLI::IsMember({"learned", "static", "sbsp"}));
  app.add_option("--formations", formations_dir, "Directory with the learned formation models (--formation learned)");
  app.add_option("--contexts", contexts_file,
                 "Context model (fs_context JSON); default DIR/contexts.json of --formations if present, else "
                 "a built-in play-mode mapping");
  app.add_option("--assignment", assignment, "Dynamic position assignment (Hungarian, roles swap): on | off")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  std::string chaser_presses = "on";
  app.add_option("--chaser-presses", chaser_presses,
                 "The fastest teammate chases even when an opponent is 3+ cycles faster (presses the holder): on | "
                 "off (helios-base's full chase rule)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  std::string focus_point = "off";
  app.add_option("--focus-point", focus_point,
                 "The formation's ball input in play on: the ball where the first player of either team reaches it "
                 "(on, helios-base's focus point) | the ball as seen (off)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  std::string attack_line = "on";
  app.add_option("--attack-line", attack_line,
                 "In the attack context the most advanced roles stand on the offside line: on | off (the "
                 "formation's targets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--attack-forwards", opt.decision.attack.forwards,
                 "With --attack-line on: how many of the most advanced field roles go up to the offside line")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  app.add_option("--pass-margin", opt.decision.planner.safety_margin,
                 "Cycles a pass or dribble must beat the fastest opponent by")
      ->capture_default_str()
      ->check(CLI::Range(0, 5));
  app.add_option("--own-third-margin", opt.decision.planner.own_third_extra_margin,
                 "Extra cycles of margin a pass from our third needs")
      ->capture_default_str()
      ->check(CLI::Range(0, 5));
  std::string stamina_policy = "on";
  app.add_option("--stamina-policy", stamina_policy,
                 "Dash powers from the stamina policy by role and situation: on | off (fixed powers)")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  std::string say = "on";
  app.add_option("--say", say, "Tell teammates the ball by say and merge what they say (team_voice): on | off")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--role-memory", role_memory,
                 "Role the assignment's keep bonus rewards: home (own unum, stateless) | previous (last solution)")
      ->capture_default_str()
      ->check(CLI::IsMember({"home", "previous"}));
  app.add_option("--keep-bonus", opt.decision.team.keep_bonus, "Keep bonus of the assignment (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--confirm-cycles", opt.decision.team.confirm_cycles,
                 "A new role from the assignment is taken after this many cycles in a row (1 = at once)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--context-blend", opt.decision.context_blend_cycles,
                 "Cycles over which a context switch's target jump is spread (0 = off)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--mark-weights", mark_weights_file,
                 "Marking weights (fs_assign JSON) for the mark context; default DIR/mark_weights.json of "
                 "--formations if present");
  app.add_option("--marking", marking,
                 "Marking in the mark context: weights (max-weight matching with --mark-weights) | hand (the "
                 "matching with the hand-set weights) | greedy (each marker takes its nearest opponent) | off "
                 "(formation targets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"weights", "hand", "greedy", "off"}));
  app.add_option("--seed", seed, "Random seed (used by --dump-sbsp)")->capture_default_str();
  app.add_option("--log", log_file, "Write a log to FILE");
  app.add_option("--trace", trace_file,
                 "Write the overlay CSV to FILE (cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader,intent)");
  app.add_flag("--ignore-fullstate", opt.ignore_fullstate, "Localise from see messages even if fullstate arrives");
  app.add_option("--server-timeout", opt.server_timeout_ms, "Exit after this many ms without a server message")
      ->capture_default_str();
  app.add_option("--dump-sbsp", dump_sbsp,
                 "Do not connect: write N SBSP snapshots (ball_x,ball_y,p1_x,...,p11_y) to stdout and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (105, 109, ...) for bad options; ours is 1 (0 for --help).
    return app.exit(e) == 0 ? 0 : 1;
  }

  if (dump_sbsp >= 0) {
    fs::agent::dump_sbsp(std::cout, dump_sbsp, seed);
    return std::cout.good() ? 0 : 1;
  }

  std::shared_ptr<spdlog::logger> logger;
  try {
    if (!log_file.empty()) {
      logger = spdlog::basic_logger_mt("fs_player", log_file, true);
      logger->flush_on(spdlog::level::info);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_player: cannot open log %s: %s\n", log_file.c_str(), e.what());
    return 1;
  }
  std::ofstream trace;
  if (!trace_file.empty()) {
    trace.open(trace_file);
    if (!trace) {
      std::fprintf(stderr, "fs_player: cannot open trace %s\n", trace_file.c_str());
      return 1;
    }
  }
  std::string note;
  auto formation = fs::agent::make_formation(formation_kind, formations_dir, &note);
  if (!formation) {
    std::fprintf(stderr, "fs_player: %s\n", formation.error().message.c_str());
    return 1;
  }
  if (!note.empty()) {
    std::fprintf(stderr, "fs_player: %s\n", note.c_str());
    if (logger) logger->warn("{}", note);
  }
  fs::agent::ContextSource contexts;
  if (contexts_file.empty() && !formations_dir.empty() &&
      std::filesystem::exists(std::filesystem::path(formations_dir) / "contexts.json"))
    contexts_file = (std::filesystem::path(formations_dir) / "contexts.json").string();
  if (!contexts_file.empty()) {
    auto loaded = fs::agent::ContextSource::load(contexts_file);
    if (!loaded) {
      std::fprintf(stderr, "fs_player: %s\n", loaded.error().to_string().c_str());
      return 1;
    }
    contexts = std::move(*loaded);
  }
  opt.decision.team.assignment = assignment == "on";
  opt.decision.chaser_presses = chaser_presses == "on";
  opt.decision.focus_point = focus_point == "on";
  opt.say = say == "on";
  opt.decision.attack_line = attack_line == "on";
  opt.decision.stamina_policy = stamina_policy == "on";
  opt.decision.team.role_memory = *fs::agent::parse_role_memory(role_memory);
  if (mark_weights_file.empty() && !formations_dir.empty() &&
      std::filesystem::exists(std::filesystem::path(formations_dir) / "mark_weights.json"))
    mark_weights_file = (std::filesystem::path(formations_dir) / "mark_weights.json").string();
  opt.decision.team.greedy_marking = marking == "greedy";
  if (marking == "hand" || marking == "greedy") {
    opt.mark_weights = fs::assign::MarkWeights{};  // greedy ignores the weights; they only switch marking on
  } else if (marking == "weights" && !mark_weights_file.empty()) {
    auto w = fs::assign::load_mark_weights(mark_weights_file);
    if (w) {
      opt.mark_weights = *w;
    } else {
      // Not fatal: the mark context then plays the formation targets.
      std::fprintf(stderr, "fs_player: %s; marking off, using formation targets\n", w.error().to_string().c_str());
      if (logger) logger->warn("{}; marking off, using formation targets", w.error().to_string());
    }
  }
  try {
    fs::agent::UdpTransport transport(host, port);
    fs::agent::SteadyClock clock;
    fs::agent::PlayerAgent agent(
        opt, transport, clock, std::move(*formation),
        [&](std::string_view s) {
          if (logger) logger->info("{}", s);
        },
        trace_file.empty() ? nullptr : &trace, std::move(contexts));
    const auto result = agent.run();
    if (logger) logger->info("exit {}: {}", result.code, result.reason);
    if (result.code != 0) std::fprintf(stderr, "fs_player %s: %s\n", opt.team.c_str(), result.reason.c_str());
    return result.code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_player: %s\n", e.what());
    return 2;
  }
}
