// fs_stats: the figures of one match from its game log alone (rcssserver's or fs_server's .rcg / .rcg.gz):
// the result line, and with --json score, kicks, passes (completed), shots (on target), catches, tackles,
// possession and the referee's offence calls per side. Thin main: the work is in fs_stats.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "fs/stats/match_stats.h"

int main(int argc, char** argv) {
  CLI::App app{"fs_stats: match figures from a game log (.rcg): result line, passes, shots, possession, offences"};
  std::string path;
  bool json = false;
  app.add_option("log", path, "game log (.rcg or .rcg.gz)")->required();
  app.add_flag("--json", json, "print one JSON object instead of the result line");
  CLI11_PARSE(app, argc, argv);
  auto stats = fs::stats::stats_from_file(path);
  if (!stats) {
    std::fprintf(stderr, "fs_stats: %s\n", stats.error().message.c_str());
    return 1;
  }
  std::printf("%s\n", json ? stats->to_json().c_str() : stats->result_line().c_str());
  return 0;
}
