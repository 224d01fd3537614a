// fs_agreement: closed-loop matches on the in-process engine in which every player has its own see-based world
// model; prints how often the left team's independently computed position and marking assignments agree, per
// context.
//   fs_agreement --matches 4 --half-time 60 --left learned --formations formations --right sbsp
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "fs/scenario/seeing_match.h"
#include "report_exceptions.h"

namespace {

using fs::scenario::AgreementCounts;

double pct(long a, long b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; }

int run(int argc, char** argv) {
  CLI::App app{"fs_agreement: agreement of the players' assignments under the engine's vision noise"};
  int matches = 4, half_time = 60, threads = 0;
  std::uint64_t seed = 1;
  fs::scenario::SeeingTeamConfig left, right;
  left.formation = "learned";
  left.formations_dir = "formations";
  right.formation = "sbsp";
  app.add_option("--matches", matches, "matches (seeds seed..seed+N-1)")->check(CLI::PositiveNumber);
  app.add_option("--half-time", half_time, "seconds per half (10 cycles/s)")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "first match seed");
  app.add_option("--threads", threads, "matches in parallel (0 = hardware threads)");
  app.add_option("--left", left.formation, "left team formation: learned | static | sbsp");
  app.add_option("--formations", left.formations_dir, "left team's formations directory (contexts, mark weights)");
  app.add_option("--right", right.formation, "right team formation: learned | static | sbsp");
  app.add_option("--right-formations", right.formations_dir, "right team's formations directory");
  std::string assignment = "on", role_memory = "home";
  app.add_option("--assignment", assignment, "left team's position assignment: on | off")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--role-memory", role_memory, "left team's keep-bonus role: home | previous")
      ->capture_default_str()
      ->check(CLI::IsMember({"home", "previous"}));
  app.add_option("--keep-bonus", left.team.keep_bonus, "left team's keep bonus (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--confirm-cycles", left.team.confirm_cycles, "left team's role confirmation (cycles)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--exclude-chaser", left.team.exclude_chaser, "left team's ball chaser leaves the assignment");
  bool scripted = false;
  app.add_flag("--right-scripted-attack", scripted, "right team = fs_scenario's scripted attack (pressure)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  left.team.assignment = assignment == "on";
  left.team.role_memory = *fs::agent::parse_role_memory(role_memory);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<fs::Result<fs::scenario::SeeingMatchResult>> results(static_cast<std::size_t>(matches),
                                                                   fs::Error{"not run"});
  std::mutex print;
  auto work = [&](int t) {
    for (int i = t; i < matches; i += threads) {
      fs::scenario::SeeingMatchOptions o;
      o.seed = seed + static_cast<std::uint64_t>(i);
      o.half_time_s = half_time;
      o.left = left;
      o.right = right;
      o.right_scripted_attack = scripted;
      results[static_cast<std::size_t>(i)] = fs::scenario::play_seeing_match(o);
      std::lock_guard<std::mutex> lock(print);
      const auto& r = results[static_cast<std::size_t>(i)];
      if (r.ok())
        std::printf("  match seed %llu: %d - %d, %ld cycles%s\n", static_cast<unsigned long long>(o.seed), r->goals_l,
                    r->goals_r, r->cycles, r->time_over ? "" : " (no time_over)");
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min(threads, matches); ++t) pool.emplace_back(work, t);
  for (auto& th : pool) th.join();

  std::map<std::string, AgreementCounts> total;
  AgreementCounts all;
  int gl = 0, gr = 0;
  for (const auto& r : results) {
    if (!r.ok()) {
      std::fprintf(stderr, "fs_agreement: %s\n", r.error().message.c_str());
      return 1;
    }
    gl += r->goals_l;
    gr += r->goals_r;
    for (const auto& [k, c] : r->agreement_l) {
      total[k] += c;
      all += c;
    }
  }
  std::printf("\n%d matches, 2 x %d s, left %s vs right %s, goals %d - %d\n\n", matches, half_time,
              left.formation.c_str(), scripted ? "scripted attack" : right.formation.c_str(), gl, gr);
  std::printf("| context | cycles | roles identical | roles distinct | marking cycles | marks identical | marks distinct |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto row = [](const std::string& name, const AgreementCounts& c) {
    std::printf("| %s | %ld | %.1f%% | %.1f%% | %ld | %.1f%% | %.1f%% |\n", name.c_str(), c.cycles,
                pct(c.roles_identical, c.cycles), pct(c.roles_distinct, c.cycles), c.mark_cycles,
                pct(c.marks_identical, c.mark_cycles), pct(c.marks_distinct, c.mark_cycles));
  };
  for (const auto& [k, c] : total) row(k, c);
  row("all", all);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return fs::apps::report_exceptions("fs_agreement", run, argc, argv); }
