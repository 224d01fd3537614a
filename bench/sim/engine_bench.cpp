// Cycles per second of a headless 11 v 11 match with the scripted chase agents, without and with vision
// (sense_body + see when due + hear for all 22 players each cycle). Counters: cycles/s, goals.
#include <benchmark/benchmark.h>

#include "fs/sim/match.h"

namespace {

void run(benchmark::State& state, bool sensors) {
  fs::rcss::ServerParam sp;
  sp.half_time = 300;
  sp.nr_normal_halfs = 2;
  long cycles = 0;
  int goals = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    fs::sim::MatchOptions o;
    o.seed = seed++;
    o.sensors = sensors;
    o.max_cycles = state.range(0);
    auto m = fs::sim::Match::create(sp, o, fs::sim::make_chase_agent(), fs::sim::make_chase_agent());
    if (!m.ok()) {
      state.SkipWithError(m.error().message.c_str());
      return;
    }
    while ((*m)->step()) {
    }
    cycles += (*m)->engine().cycle();
    goals += (*m)->engine().score(fs::rcss::Side::Left) + (*m)->engine().score(fs::rcss::Side::Right);
  }
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["goals/match"] = static_cast<double>(goals) / static_cast<double>(state.iterations());
}

void BM_Match11v11_NoVision(benchmark::State& s) { run(s, false); }
void BM_Match11v11_WithVision(benchmark::State& s) { run(s, true); }

}  // namespace

BENCHMARK(BM_Match11v11_NoVision)->Arg(6000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Match11v11_WithVision)->Arg(6000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
