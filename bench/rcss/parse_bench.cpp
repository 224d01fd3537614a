// Parse throughput of the rcss protocol library on real rcssserver 19 messages (from the capture in
// tests/data/rcss/captured_subset.txt). Run: build/bin/rcss_parse_bench
#include <benchmark/benchmark.h>

#include <string>

#include "fs/rcss/player_command.h"
#include "fs/rcss/server_message.h"
#include "fs/rcss/sexp.h"

namespace {

// The largest captured see: 42 objects (38 flags/goals, ball, 2 players, a line).
const std::string kSee = R"rcss((see 0 ((f c) 49.9 0) ((f c t) 60.3 -34) ((f c b) 60.3 34) ((f r t) 107.8 -18) ((f r b) 107.8 18) ((f g r b) 102.5 4) ((g r) 102.5 0) ((f g r t) 102.5 -4) ((G) 2.5 180) ((f p r b) 88.2 13) ((f p r c) 85.6 0) ((f p r t) 88.2 -13) ((f p l b) 24.5 55 0 0) ((f p l c) 14 0 0 0) ((f p l t) 24.5 -55 0 0) ((f t 0) 63.4 -38) ((f t r 10) 71.5 -33) ((f t r 20) 79.8 -29) ((f t r 30) 89.1 -26) ((f t r 40) 98.5 -23) ((f t r 50) 107.8 -21) ((f t l 10) 55.7 -44) ((f t l 20) 49.4 -52) ((f b 0) 63.4 38) ((f b r 10) 71.5 33) ((f b r 20) 79.8 29) ((f b r 30) 89.1 26) ((f b r 40) 98.5 23) ((f b r 50) 107.8 21) ((f b l 10) 55.7 44) ((f b l 20) 49.4 52) ((f r 0) 107.8 0) ((f r t 10) 107.8 -5) ((f r t 20) 108.9 -11) ((f r t 30) 111.1 -16) ((f r b 10) 107.8 5) ((f r b 20) 108.9 11) ((f r b 30) 111.1 16) ((b) 49.4 0) ((p "TestTeam") 44.7 0) ((p "OtherTeam") 60.3 -3) ((l r) 102.5 90)))rcss";
const std::string kSenseBody = R"rcss((sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0)))rcss";
const std::string kFullState = R"rcss((fullstate 44 (pmode play_on) (vmode high normal) (count 1 39 3 0 1 0 0 1 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 23.2284 0.916012 0.169339 0.000382465) ((p l 1 g 0) -49.0523 0.0517941 4.60298e-18 1.00544e-18 4.18608 30 (focus_point 0 0) (stamina 8000 1 1 130500)) ((p l 2 1) 21.8743 0.445702 0.215778 0.0470506 11.6186 0 (focus_point 0 0) (stamina 6854.96 0.841429 1 128625)) ((p r 1 0) 10 -3 0 0 178.222 0 (focus_point 0 0) (stamina 8000 1 1 130600))))rcss";

void BM_ReaderSee(benchmark::State& state) {
  fs::rcss::sexp::Document doc;
  for (auto _ : state) {
    auto st = doc.parse(kSee);
    benchmark::DoNotOptimize(st);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * kSee.size()));
  state.counters["nodes"] = static_cast<double>(doc.node_count());
}
BENCHMARK(BM_ReaderSee);

void BM_ReaderSenseBody(benchmark::State& state) {
  fs::rcss::sexp::Document doc;
  for (auto _ : state) {
    auto st = doc.parse(kSenseBody);
    benchmark::DoNotOptimize(st);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * kSenseBody.size()));
}
BENCHMARK(BM_ReaderSenseBody);

void parse_message(benchmark::State& state, const std::string& text) {
  fs::rcss::ServerMessageParser parser;
  for (auto _ : state) {
    auto m = parser.parse(text);
    if (!m.ok()) state.SkipWithError("parse failed");
    benchmark::DoNotOptimize(m);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
void BM_ParseSee(benchmark::State& state) { parse_message(state, kSee); }
void BM_ParseSenseBody(benchmark::State& state) { parse_message(state, kSenseBody); }
void BM_ParseFullState(benchmark::State& state) { parse_message(state, kFullState); }
BENCHMARK(BM_ParseSee);
BENCHMARK(BM_ParseSenseBody);
BENCHMARK(BM_ParseFullState);

void BM_FormatSee(benchmark::State& state) {
  const auto see = std::get<fs::rcss::See>(*fs::rcss::parse_server_message(kSee));
  std::string out;
  for (auto _ : state) {
    out.clear();
    see.append_to(out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_FormatSee);

void BM_ParseCommands(benchmark::State& state) {
  const std::string datagram = "(dash 100 30)(turn_neck -45)(say \"pass 7\")(done)";
  for (auto _ : state) {
    auto cs = fs::rcss::parse_commands(datagram);
    benchmark::DoNotOptimize(cs);
  }
}
BENCHMARK(BM_ParseCommands);

}  // namespace

BENCHMARK_MAIN();
