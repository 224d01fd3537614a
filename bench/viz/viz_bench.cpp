// Costs of the viewer's steps on a full-length game: a 6000-cycle ULG6 log (22 players, made by repeating the
// 120-cycle fixture with shifted cycles; about 15 MB, like rcssserver's logs of a full game).
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "fs/viz/field_scenes.h"
#include "fs/viz/file_io.h"
#include "fs/viz/rcg_parser.h"
#include "fs/viz/replay_page.h"

namespace {
using namespace fs::viz;

const std::string& full_game_text() {
  static const std::string text = [] {
    auto fixture = read_text_file(FS_VIZ_FIXTURE);
    if (!fixture) std::abort();
    std::istringstream in(*fixture);
    std::vector<std::string> shows;
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("(show ", 0) == 0) shows.push_back(line.substr(line.find(' ', 6)));  // drop "(show T"
    std::string out = "ULG6\n(playmode 1 kick_off_l)\n(team 1 A B 0 0)\n";
    for (int t = 0; t < 6000; ++t) out += "(show " + std::to_string(t) + shows[t % shows.size()] + "\n";
    return out;
  }();
  return text;
}

void BM_ParseFullGame(benchmark::State& state) {
  const std::string& text = full_game_text();
  for (auto _ : state) {
    auto log = RcgParser::parse(text);
    benchmark::DoNotOptimize(log);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseFullGame)->Unit(benchmark::kMillisecond);

void BM_HtmlPageFullGame(benchmark::State& state) {
  const GameLog log = RcgParser::parse(full_game_text()).value();
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string page = ReplayPage::html(ReplayPage::game_json(log, nullptr, "game.rcg"), "game.rcg");
    size = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["page_MB"] = static_cast<double>(size) / 1e6;
}
BENCHMARK(BM_HtmlPageFullGame)->Unit(benchmark::kMillisecond);

void BM_CyclePicturePng(benchmark::State& state) {
  const GameLog log = RcgParser::parse(full_game_text()).value();
  for (auto _ : state) {
    auto canvas = render_cycle_picture(log, 3000, nullptr);
    std::vector<unsigned char> png;
    cv::imencode(".png", canvas->image(), png);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_CyclePicturePng)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
