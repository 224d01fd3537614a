// Benchmarks of the learn module on /work/shared/data (skipped with a message when absent):
//  - training the 11 nets 2-36-2 (LM, early stopping, 70/10/20 split) on normal-955.csv, 1 and 2 threads,
//    with the test error as a counter;
//  - the epoch's kernels at the trained shape (668 samples, 2-36-2): the float Gram of M = [B A 1 E], and the
//    Schur step's kernels (Cholesky of S, Y U^-1 and the S update) with the AVX2 and the default kernels;
//  - one team's 11 targets: FormationModel (ball scheme and modular scheme, 2-36-2 / 4-36-2 nets) beside
//    the project's Delaunay baseline (955 and HELIOS' 115 samples).
// Run: FS_SHARED_DIR=/work/shared build/bin/learn_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>

#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/helios_import.h"
#include "fs/learn/simd_train_kernels.h"

namespace {

using namespace fs::learn;

std::string shared() {
  const char* d = std::getenv("FS_SHARED_DIR");
  return d ? d : FS_DEFAULT_SHARED_DIR;
}

const SnapshotTable* bench_data() {
  static const auto t = SnapshotTable::load_csv(shared() + "/data/bench/normal-955.csv");
  return t.ok() ? &*t : nullptr;
}

void BM_Train11Nets955(benchmark::State& state) {
  const SnapshotTable* data = bench_data();
  if (!data) {
    state.SkipWithError("no FS_SHARED_DIR/data/bench/normal-955.csv");
    return;
  }
  const Split sp = split_table(*data, {});
  TrainOptions o;
  o.threads = static_cast<int>(state.range(0));
  double err = 0;
  int epochs = 0;
  for (auto _ : state) {
    auto r = train_formation(*Scheme::builtin("ball"), sp.train, sp.val, o);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    auto m = FormationModel::create(r->weights);
    err = evaluate(*m, sp.test)->all.mean_error_m;
    epochs = 0;
    for (const auto& a : r->agents) epochs += a.nets[0].epochs;
  }
  state.counters["test_error_m"] = err;
  state.counters["epochs_total"] = epochs;
}
BENCHMARK(BM_Train11Nets955)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// The Gram kernel (gram_lower) on M's shape for 668 samples and a 2-36-2 net: 672 x (36 * 4 + 1 + 2) floats,
// columns padded to 12.
void BM_GramLower672x147(benchmark::State& state) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-1, 1);
  const int cols = static_cast<int>(fs::learn::simd::padded(147, fs::learn::simd::kColPad));
  Eigen::MatrixXf m = Eigen::MatrixXf::Zero(672, cols);
  for (int c = 0; c < 147; ++c)
    for (int r = 0; r < 668; ++r) m(r, c) = u(rng);
  Eigen::MatrixXf g(cols, cols);
  for (auto _ : state) {
    fs::learn::simd::gram_lower(m, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(668.0 * 147 * 148, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GramLower672x147);

// The float path's step kernels on a 2-36-2 net's shapes, Arg 0 = the portable kernels, 1 = the default (AVX2 where
// the CPU has it), timed apart (wall clock, us per iteration): cholesky_us = the trainer's 108 x 108 upper Cholesky
// of S (cholesky_upper), y_and_s_us = Y U^-1 (112 x 37) and the S update as the trainer calls them.
void BM_SchurStepKernels(benchmark::State& state) {
  fs::learn::simd::force_portable(state.range(0) == 0);
  std::mt19937 rng(4);
  std::normal_distribution<double> nd;
  const int m = 108, k = 37, nh = 36;
  Eigen::MatrixXd b(m, m + 5);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
  const Eigen::MatrixXd spd = b * b.transpose() + 1e-3 * Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd u = Eigen::MatrixXd::Identity(k, k), y0 = Eigen::MatrixXd::Zero(112, k), w = Eigen::MatrixXd::Zero(112, nh);
  for (int c = 0; c < k; ++c) {
    for (int r = 0; r < c; ++r) u(r, c) = 0.1 * nd(rng);
    for (int r = 0; r < m; ++r) y0(r, c) = 0.1 * nd(rng);
  }
  w.topRows(m).setOnes();
  Eigen::MatrixXd a(m, m), y(112, k), s(m, m);
  double chol_s = 0, schur_s = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    a = spd;
    benchmark::DoNotOptimize(fs::learn::simd::cholesky_upper(a));
    auto t1 = std::chrono::steady_clock::now();
    y = y0;
    fs::learn::simd::solve_right_upper(u, y);
    fs::learn::simd::schur_update_upper(spd, y, w, nh, s);
    benchmark::DoNotOptimize(s.data());
    auto t2 = std::chrono::steady_clock::now();
    chol_s += std::chrono::duration<double>(t1 - t0).count();
    schur_s += std::chrono::duration<double>(t2 - t1).count();
  }
  fs::learn::simd::force_portable(false);
  state.counters["cholesky_us"] = benchmark::Counter(chol_s * 1e6, benchmark::Counter::kAvgIterations);
  state.counters["y_and_s_us"] = benchmark::Counter(schur_s * 1e6, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SchurStepKernels)->Arg(0)->Arg(1);

// Random Nguyen-Widrow weights of the trained shape: inference time does not depend on the values.
FormationWeights random_weights(const std::string& scheme, int hidden) {
  const Scheme s = *Scheme::builtin(scheme);
  FormationWeights w;
  w.context = "bench";
  w.scheme = s;
  std::mt19937_64 rng(1);
  for (int u = 1; u <= kNumAgents; ++u) {
    AgentWeights& a = w.agents[u - 1];
    a.unum = u;
    a.inputs = s.sources(u);
    Mlp net(static_cast<int>(2 * a.inputs.size()), hidden, 2);
    net.init_nguyen_widrow(rng);
    net.input_scaling().min = Eigen::Vector4d(-52.5, -34, -52.5, -34).head(net.inputs());
    net.input_scaling().gain = Eigen::VectorXd::Constant(net.inputs(), 2.0 / 100.0);
    net.output_scaling().min = Eigen::Vector2d(-52.5, -34);
    net.output_scaling().gain = Eigen::Vector2d(2.0 / 105, 2.0 / 68);
    a.nets.push_back(net);
  }
  return w;
}

std::vector<fs::Vector2D> balls() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-52.5, 52.5), uy(-34, 34);
  std::vector<fs::Vector2D> b(1024);
  for (auto& v : b) v = {ux(rng), uy(rng)};
  return b;
}

void run_targets(benchmark::State& state, const FormationFunction& f) {
  const auto b = balls();
  size_t i = 0;
  for (auto _ : state) {
    const Targets t = f.targets({b[i++ & 1023]});
    benchmark::DoNotOptimize(t);
  }
}

void BM_TargetsNets(benchmark::State& state) {
  const auto m = FormationModel::create(random_weights(state.range(0) ? "modular" : "ball", 36));
  run_targets(state, *m);
}
BENCHMARK(BM_TargetsNets)->Arg(0)->Arg(1)->ArgName("modular");

void BM_TargetsDelaunay955(benchmark::State& state) {
  const SnapshotTable* data = bench_data();
  if (!data) {
    state.SkipWithError("no FS_SHARED_DIR/data/bench/normal-955.csv");
    return;
  }
  const auto d = DelaunayFormation::create(*data);
  run_targets(state, *d);
}
BENCHMARK(BM_TargetsDelaunay955);

void BM_TargetsDelaunayHelios115(benchmark::State& state) {
  const auto f = load_helios(shared() + "/data/helios/normal-formation.json.conf");
  if (!f) {
    state.SkipWithError("no FS_SHARED_DIR/data/helios/normal-formation.json.conf");
    return;
  }
  const auto d = DelaunayFormation::create(f->samples);
  run_targets(state, *d);
}
BENCHMARK(BM_TargetsDelaunayHelios115);

}  // namespace

BENCHMARK_MAIN();
