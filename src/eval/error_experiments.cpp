#include "fs/eval/error_experiments.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "fs/agent/formation.h"
#include "fs/eval/motion_experiments.h"
#include "fs/learn/delaunay_formation.h"
#include "fs/viz/line_plot.h"

namespace fs::eval {
namespace {

using learn::ErrorStats;
using learn::Scheme;
using learn::SnapshotTable;

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string f3(double v) { return fmt("%.3f", v); }

Result<ErrorStats> train_and_test(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                                  const SnapshotTable& test, const learn::TrainOptions& t) {
  auto m = train_model(scheme, train, val, t);
  if (!m) return m.error();
  auto e = learn::evaluate(*m, test);
  if (!e) return e.error();
  return e->all;
}

Status save_plot(const std::string& path, const std::string& title, const std::string& xl, const std::vector<double>& xs,
                 const std::vector<std::pair<std::string, std::pair<std::vector<double>, std::vector<double>>>>& series) {
  // Log scale: the errors span 0.1 to 10 m.
  viz::LinePlot plot(viz::LinePlotOptions{.title = title, .x_label = xl, .y_label = "test error [m], log", .log_y = true});
  for (const auto& [name, ys] : series) {
    std::vector<double> err = ys.second;
    for (size_t i = 0; i < err.size(); ++i) err[i] = std::min(err[i], 0.9 * ys.first[i]);  // bars stay above 0
    auto st = plot.add_series(name, xs, ys.first, err);
    if (!st) return st;
  }
  return plot.save_png(path);
}

template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Mean and max error of the ball scheme over the seeds.
struct SeedStats {
  MeanStd mean, max, std;
};
Result<SeedStats> over_seeds(const EvalOptions& o, const Scheme& s, const SnapshotTable& train, const SnapshotTable& val,
                             const SnapshotTable& test, int hidden, bool update = true) {
  std::vector<double> means, maxes, stds;
  for (int k = 0; k < o.seeds; ++k) {
    auto t = train_options(o, o.seed + k);
    t.hidden = hidden;
    t.update = update;
    auto e = train_and_test(s, train, val, test, t);
    if (!e) return e.error();
    means.push_back(e->mean_error_m);
    maxes.push_back(e->max_error_m);
    stds.push_back(e->std_m);
  }
  return SeedStats{mean_std(means), mean_std(maxes), mean_std(stds)};
}

}  // namespace

Result<ExperimentReport> run_hidden(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "hidden";
  const std::vector<int> hs = o.quick ? std::vector<int>{1, 4, 16} : std::vector<int>{1, 2, 4, 8, 12, 16, 24, 36, 48, 60};
  auto scheme = Scheme::builtin("ball");
  if (!scheme) return scheme.error();
  CsvTable csv{{"hidden", "mean_error_m", "mean_error_sd", "max_error_m", "max_error_sd"}, {}};
  std::vector<double> xs, mean, mean_sd, max, max_sd;
  Status failed = ok_status();
  r.seconds = timed([&] {
    for (int h : hs) {
      auto s = over_seeds(o, *scheme, d.split.train, d.split.val, d.split.test, h);
      if (!s) {
        failed = s.error();
        return;
      }
      o.say("hidden " + std::to_string(h) + ": mean " + f3(s->mean.mean) + " m, max " + f3(s->max.mean) + " m");
      csv.rows.push_back({double(h), s->mean.mean, s->mean.std, s->max.mean, s->max.std});
      xs.push_back(h);
      mean.push_back(s->mean.mean);
      mean_sd.push_back(s->mean.std);
      max.push_back(s->max.mean);
      max_sd.push_back(s->max.std);
    }
  });
  if (!failed) return failed.error();
  if (auto st = write_csv(o.out_path("hidden.csv"), csv); !st) return st.error();
  if (auto st = save_plot(o.out_path("hidden.png"), "Fig. 8: hidden units vs test error",
                          "hidden units", xs, {{"mean error", {mean, mean_sd}}, {"max error", {max, max_sd}}});
      !st)
    return st.error();
  std::string md = "### Fig. 8 - hidden units (`hidden.csv`, `hidden.png`)\n\n![hidden](hidden.png)\n\n"
                   "| hidden | mean error [m] | max error [m] |\n|---:|---:|---:|\n";
  for (size_t i = 0; i < xs.size(); ++i)
    md += "| " + std::to_string(int(xs[i])) + " | " + f3(mean[i]) + " +- " + f3(mean_sd[i]) + " | " + f3(max[i]) +
          " +- " + f3(max_sd[i]) + " |\n";
  if (auto dt = learn::DelaunayFormation::create(d.split.train); dt) {
    if (auto e = learn::evaluate(*dt, d.split.test); e)
      md += "\nDelaunay-interpolation baseline (HELIOS' method) on the same split: mean " + f3(e->all.mean_error_m) +
            " m, max " + f3(e->all.max_error_m) + " m.\n";
  }
  md += "\nPaper: the error falls with more hidden units, then stays flat (early stopping); 36 chosen.\n"
        "Averaged over " + std::to_string(o.seeds) + " seeds (+- = sd over seeds).\n";
  r.markdown = md;
  for (size_t i = 0; i < xs.size(); ++i) {
    // One or two units cannot fit a formation (errors of metres); from 4 on the error must be small.
    const double limit = xs[i] >= 4 ? 5.0 : 20.0;
    check(r, mean[i] > 0 && mean[i] < limit,
          "mean error at " + std::to_string(int(xs[i])) + " hidden out of (0, " + fmt("%.0f", limit) + ") m");
    check(r, max[i] >= mean[i], "max error below mean at " + std::to_string(int(xs[i])) + " hidden");
  }
  const auto at = [&](int h) {
    for (size_t i = 0; i < xs.size(); ++i)
      if (int(xs[i]) == h) return mean[i];
    return -1.0;
  };
  check(r, at(16) < at(1), "16 hidden units not better than 1");
  return r;
}

Result<ExperimentReport> run_samples(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "samples";
  const int n_all = d.split.train.rows();
  std::vector<int> ns = o.quick ? std::vector<int>{20, 80} : std::vector<int>{25, 50, 100, 150, 200, 300, 400, 500, 600};
  std::erase_if(ns, [&](int n) { return n >= n_all; });
  ns.push_back(n_all);
  auto scheme = Scheme::builtin("ball");
  if (!scheme) return scheme.error();
  CsvTable csv{{"samples", "mean_error_m", "mean_error_sd", "max_error_m", "max_error_sd"}, {}};
  std::vector<double> xs, mean, mean_sd, max, max_sd;
  Status failed = ok_status();
  r.seconds = timed([&] {
    for (int n : ns) {
      auto train = subsample(d.split.train, n, o.seed + 77);
      auto s = over_seeds(o, *scheme, train, d.split.val, d.split.test, o.hidden);
      if (!s) {
        failed = s.error();
        return;
      }
      o.say("samples " + std::to_string(n) + ": mean " + f3(s->mean.mean) + " m, max " + f3(s->max.mean) + " m");
      csv.rows.push_back({double(n), s->mean.mean, s->mean.std, s->max.mean, s->max.std});
      xs.push_back(n);
      mean.push_back(s->mean.mean);
      mean_sd.push_back(s->mean.std);
      max.push_back(s->max.mean);
      max_sd.push_back(s->max.std);
    }
  });
  if (!failed) return failed.error();
  if (auto st = write_csv(o.out_path("samples.csv"), csv); !st) return st.error();
  if (auto st = save_plot(o.out_path("samples.png"),
                          "Fig. 9: training samples vs test error",
                          "training samples", xs, {{"mean error", {mean, mean_sd}}, {"max error", {max, max_sd}}});
      !st)
    return st.error();
  std::string md = "### Fig. 9 - training samples (`samples.csv`, `samples.png`)\n\n![samples](samples.png)\n\n"
                   "| samples | mean error [m] | max error [m] |\n|---:|---:|---:|\n";
  for (size_t i = 0; i < xs.size(); ++i)
    md += "| " + std::to_string(int(xs[i])) + " | " + f3(mean[i]) + " +- " + f3(mean_sd[i]) + " | " + f3(max[i]) +
          " +- " + f3(max_sd[i]) + " |\n";
  md += "\nPaper: the error falls with more samples, flattening out; 764 samples sufficient; 0.72 m mean "
        "(and \"0.64\" given as max, though below the mean; probably the std).\n";
  r.markdown = md;
  for (size_t i = 0; i < xs.size(); ++i) check(r, mean[i] > 0 && mean[i] < 5.0, "mean error out of (0, 5) m");
  check(r, mean.back() <= mean.front() * 1.05, "all samples not better than the fewest");
  return r;
}

Result<ExperimentReport> run_noise(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "noise";
  const std::vector<double> vars{0.0, 0.15, 0.3, 0.45, 0.6};
  const double paper_mean[] = {0.72, 0.73, 0.76, 0.78, 0.82}, paper_var[] = {0.64, 0.642, 0.652, 0.662, 0.665};
  auto scheme = Scheme::builtin("ball");
  if (!scheme) return scheme.error();
  const int repeats = o.quick ? 2 : 10;  // noise draws per trained formation
  std::vector<std::vector<double>> means(vars.size()), variances(vars.size());
  Status failed = ok_status();
  r.seconds = timed([&] {
    for (int k = 0; k < o.seeds; ++k) {
      auto m = train_model(*scheme, d.split.train, d.split.val, train_options(o, o.seed + k));
      if (!m) {
        failed = m.error();
        return;
      }
      for (size_t v = 0; v < vars.size(); ++v)
        for (int rep = 0; rep < repeats; ++rep) {
          auto e = learn::evaluate(*m, with_ball_noise(d.split.test, std::sqrt(vars[v]), 1000 * k + 17 * rep + v));
          if (!e) {
            failed = e.error();
            return;
          }
          means[v].push_back(e->all.mean_error_m);
          variances[v].push_back(e->all.std_m * e->all.std_m);
        }
      o.say("noise: seed " + std::to_string(k + 1) + "/" + std::to_string(o.seeds) + " done");
    }
  });
  if (!failed) return failed.error();
  CsvTable csv{{"noise_variance_m2", "noise_sd_m", "mean_error_m", "error_variance_m2", "error_sd_m"}, {}};
  std::string md = "### Table 1 - ball noise (`noise.csv`)\n\n"
                   "| noise variance [m^2] | mean error [m] | errors' variance [m^2] | paper mean | paper variance |\n"
                   "|---:|---:|---:|---:|---:|\n";
  std::vector<double> mean(vars.size());
  for (size_t v = 0; v < vars.size(); ++v) {
    mean[v] = mean_std(means[v]).mean;
    const double var = mean_std(variances[v]).mean;
    csv.rows.push_back({vars[v], std::sqrt(vars[v]), mean[v], var, std::sqrt(var)});
    md += "| " + fmt("%.2f", vars[v]) + " | " + f3(mean[v]) + " | " + f3(var) + " | " + fmt("%.2f", paper_mean[v]) +
          " | " + fmt("%.3f", paper_var[v]) + " |\n";
    o.say("noise variance " + fmt("%.2f", vars[v]) + ": mean " + f3(mean[v]) + " m");
  }
  md += "\nNoise: Gaussian on ball x and y of the test samples, variance as in the paper's column (sd = sqrt); " +
        std::to_string(o.seeds) + " trained formations x " + std::to_string(repeats) + " noise draws.\n";
  r.markdown = md;
  if (auto st = write_csv(o.out_path("noise.csv"), csv); !st) return st.error();
  for (size_t v = 1; v < vars.size(); ++v)
    check(r, mean[v] >= mean[v - 1] - 0.02, "error fell by more than 0.02 m with more noise at " + fmt("%.2f", vars[v]));
  check(r, mean[0] > 0 && mean[0] < 5.0, "noise-free error out of (0, 5) m");
  return r;
}

Result<ExperimentReport> run_update(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "update";
  auto scheme = Scheme::builtin("modular");
  if (!scheme) return scheme.error();
  Result<SeedStats> on = Error{""}, off = Error{""};
  r.seconds = timed([&] {
    on = over_seeds(o, *scheme, d.split.train, d.split.val, d.split.test, o.hidden, true);
    if (on) off = over_seeds(o, *scheme, d.split.train, d.split.val, d.split.test, o.hidden, false);
  });
  if (!on) return on.error();
  if (!off) return off.error();
  const double change = 100.0 * (off->mean.mean / on->mean.mean - 1.0);
  o.say("update on: mean " + f3(on->mean.mean) + " m, off: " + f3(off->mean.mean) + " m (" + fmt("%+.1f", change) + " %)");
  CsvTable csv{{"update", "mean_error_m", "mean_error_sd", "std_m", "max_error_m"},
               {{1, on->mean.mean, on->mean.std, on->std.mean, on->max.mean},
                {0, off->mean.mean, off->mean.std, off->std.mean, off->max.mean}}};
  if (auto st = write_csv(o.out_path("update.csv"), csv); !st) return st.error();
  r.markdown = "### Data-set update (`update.csv`), modular scheme\n\n"
               "| data-set update | mean error [m] | std [m] | max error [m] | paper |\n|---|---:|---:|---:|---|\n"
               "| on | " + f3(on->mean.mean) + " +- " + f3(on->mean.std) + " | " + f3(on->std.mean) + " | " +
               f3(on->max.mean) + " | 0.89 mean, 0.81 std |\n| off | " + f3(off->mean.mean) + " +- " +
               f3(off->mean.std) + " | " + f3(off->std.mean) + " | " + f3(off->max.mean) + " | +5 % |\n\n"
               "Without the update the mean error changes by " + fmt("%+.1f", change) + " % (paper: +5 %).\n";
  check(r, on->mean.mean > 0 && on->mean.mean < 5.0, "update-on error out of (0, 5) m");
  check(r, off->mean.mean > 0.8 * on->mean.mean, "update off better than on by more than 20 %");
  return r;
}

namespace {

// SBSP (fs_agent's formation, play_on) as a FormationFunction of the ball, for the motion scenario.
class SbspFunction final : public learn::FormationFunction {
 public:
  learn::Targets targets(const learn::FormationFeatures& f) const override {
    const auto t = sbsp_.targets_for(f.ball, "play_on");
    learn::Targets out;
    for (int i = 0; i < learn::kNumAgents; ++i) out[i] = t[i];
    return out;
  }
  const std::vector<std::string>& extra_features() const override { return none_; }
  std::string kind() const override { return "sbsp"; }

 private:
  agent::SbspFormation sbsp_;
  std::vector<std::string> none_;
};

// Observing SBSP agents while they play: random kicks (as in `smooth`), agents walk to their SBSP targets at
// <= 0.5 m/cycle, every 3rd cycle from cycle 6 on the true ball and the agents' *positions* are recorded.
SnapshotTable observe_sbsp_in_motion(int runs, std::uint64_t seed) {
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= learn::kNumAgents; ++u) cols.push_back(learn::agent_column(u, 'x')), cols.push_back(learn::agent_column(u, 'y'));
  SnapshotTable t(cols);
  const SbspFunction sbsp;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-45, 45), uy(-28, 28), udir(-180, 180), uspeed(1.0, 2.7);
  for (int run = 0; run < runs; ++run) {
    const Vector2D ball0{ux(rng), uy(rng)};
    const Vector2D vel0 = Vector2D::polar(uspeed(rng), udir(rng));
    const MotionOptions mo{.cycles = 50, .chaser = false};
    const auto tr = simulate(sbsp, ball0, vel0, settle(sbsp, ball0, Positions{}, 1), mo);
    for (size_t c = 6; c < tr.ball.size(); c += 3) {
      std::vector<double> row{tr.ball[c].x, tr.ball[c].y};
      for (const auto& p : tr.agents[c]) row.insert(row.end(), {p.x, p.y});
      t.add_row(row);
    }
  }
  return t;
}

// The same table with every agent at its SBSP target for the ball (what the observed agents were aiming at).
SnapshotTable with_sbsp_targets(const SnapshotTable& t) {
  SnapshotTable c = t;
  const SbspFunction sbsp;
  const int bx = t.column("ball_x"), by = t.column("ball_y");
  for (int r = 0; r < t.rows(); ++r) {
    const auto tg = sbsp.targets({{t.at(r, bx), t.at(r, by)}});
    for (int u = 1; u <= learn::kNumAgents; ++u) {
      c.at(r, c.column(learn::agent_column(u, 'x'))) = tg[u - 1].x;
      c.at(r, c.column(learn::agent_column(u, 'y'))) = tg[u - 1].y;
    }
  }
  return c;
}

}  // namespace

Result<ExperimentReport> run_observe(const EvalOptions& o) {
  ExperimentReport r;
  r.name = "observe";
  auto scheme = Scheme::builtin("ball");
  if (!scheme) return scheme.error();
  // (1) SBSP's targets at random balls (fs_player --dump-sbsp): the paper's noise-free observation.
  auto t = sbsp_table(o.quick ? 300 : 955, o.seed + 5);
  if (!t) return t.error();
  learn::SplitOptions so;
  so.val_seed = o.seed;
  auto split = learn::split_table(*t, so);
  // (2) SBSP agents observed in motion: positions lag the targets while the ball rolls.
  const auto moving = observe_sbsp_in_motion(o.quick ? 8 : 24, o.seed + 6);
  auto msplit = learn::split_table(moving, so);
  const auto mtest_targets = with_sbsp_targets(msplit.test);
  std::vector<double> means, stds, maxes, mm, ms, mx, tm, ts, tx;
  Status failed = ok_status();
  r.seconds = timed([&] {
    for (int k = 0; k < o.seeds; ++k) {
      auto e = train_and_test(*scheme, split.train, split.val, split.test, train_options(o, o.seed + k));
      if (!e) {
        failed = e.error();
        return;
      }
      means.push_back(e->mean_error_m);
      stds.push_back(e->std_m);
      maxes.push_back(e->max_error_m);
      auto m = train_model(*scheme, msplit.train, msplit.val, train_options(o, o.seed + k));
      if (!m) {
        failed = m.error();
        return;
      }
      auto ep = learn::evaluate(*m, msplit.test);
      auto et = learn::evaluate(*m, mtest_targets);
      if (!ep || !et) {
        failed = ep ? et.error() : ep.error();
        return;
      }
      mm.push_back(ep->all.mean_error_m);
      ms.push_back(ep->all.std_m);
      mx.push_back(ep->all.max_error_m);
      tm.push_back(et->all.mean_error_m);
      ts.push_back(et->all.std_m);
      tx.push_back(et->all.max_error_m);
    }
  });
  if (!failed) return failed.error();
  const auto m = mean_std(means), s = mean_std(stds), x = mean_std(maxes);
  const auto pm = mean_std(mm), ps = mean_std(ms), px = mean_std(mx), qm = mean_std(tm), qs = mean_std(ts), qx = mean_std(tx);
  o.say("observe SBSP: mean " + f3(m.mean) + " m, std " + f3(s.mean) + " m; in motion: " + f3(pm.mean) +
             " m (vs targets " + f3(qm.mean) + " m)");
  CsvTable csv{{"source", "rows", "mean_error_m", "mean_error_sd", "std_m", "max_error_m"},
               {{0, double(t->rows()), m.mean, m.std, s.mean, x.mean},
                {1, double(moving.rows()), pm.mean, pm.std, ps.mean, px.mean},
                {2, double(moving.rows()), qm.mean, qm.std, qs.mean, qx.mean}}};
  if (auto st = write_csv(o.out_path("observe.csv"), csv); !st) return st.error();
  r.markdown = "### Learning SBSP by observation (`observe.csv`), ball scheme, " + std::to_string(o.hidden) +
               " hidden units\n\n| observed | mean error [m] | std [m] | max error [m] |\n|---|---:|---:|---:|\n"
               "| SBSP targets at " + std::to_string(t->rows()) + " random balls (`fs_player --dump-sbsp`) | " +
               f3(m.mean) + " | " + f3(s.mean) + " | " + f3(x.mean) + " |\n"
               "| SBSP agents' positions in motion (" + std::to_string(moving.rows()) +
               " frames of kicked-ball runs), vs those positions | " + f3(pm.mean) + " | " + f3(ps.mean) + " | " +
               f3(px.mean) + " |\n| the same nets vs SBSP's targets for those balls | " + f3(qm.mean) + " | " +
               f3(qs.mean) + " | " + f3(qx.mean) + " |\n| paper | 0.031 | 0.032 | - |\n\n"
               "`source` in `observe.csv`: 0 = targets, 1 = positions in motion, 2 = the motion nets against the "
               "targets. The motion frames: random ball start and velocity (as `smooth`), SBSP agents walking to "
               "their targets at <= 0.5 m/cycle, every 3rd cycle from cycle 6 of 50.\n";
  check(r, m.mean > 0 && m.mean < 1.0, "SBSP error out of (0, 1) m");
  check(r, pm.mean > 0 && pm.mean < 5.0, "SBSP-in-motion error out of (0, 5) m");
  check(r, qm.mean > 0 && qm.mean < 10.0, "SBSP-in-motion nets vs targets out of (0, 10) m");
  return r;
}

Result<ExperimentReport> run_quality(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "quality";
  // The paper's two data sets: the expert's and a less experienced person's, each split 70/10/20 and tested on
  // its own constant test part. Defaults: normal_expert.csv / normal_novice.csv beside the main data.
  const std::string expert_path = o.expert.empty() ? sibling_file(d.source, "normal_expert.csv") : o.expert;
  const std::string novice_path = o.novice.empty() ? sibling_file(d.source, "normal_novice.csv") : o.novice;
  learn::SplitOptions so;
  so.val_seed = o.seed;
  learn::Split esplit = d.split, nsplit;
  std::string expert_source = "`" + d.source + "` (the main data)", novice_source;
  if (!expert_path.empty()) {
    auto t = SnapshotTable::load_csv(expert_path);
    if (!t) return t.error();
    if (!t->has_standard_columns()) return Error{expert_path + ": needs the columns ball_x,ball_y,p1_x,...,p11_y"};
    esplit = learn::split_table(*t, so);
    expert_source = "`" + expert_path + "` (" + std::to_string(t->rows()) + " snapshots)";
  }
  if (!novice_path.empty()) {
    auto t = SnapshotTable::load_csv(novice_path);
    if (!t) return t.error();
    if (!t->has_standard_columns()) return Error{novice_path + ": needs the columns ball_x,ball_y,p1_x,...,p11_y"};
    nsplit = learn::split_table(*t, so);
    novice_source = "`" + novice_path + "` (" + std::to_string(t->rows()) + " snapshots)";
  } else {
    // Stand-in for a less careful expert: the same snapshots with each player placed 2 m off at random.
    auto noisy = with_placement_noise(d.all, 2.0, o.seed + 99);
    nsplit = learn::split_table(noisy, so);
    novice_source = "the main data + 2 m Gaussian placement noise (sd per coordinate, goalie exact; a stand-in)";
  }
  auto scheme = Scheme::builtin("ball");
  if (!scheme) return scheme.error();
  Result<SeedStats> ex = Error{""}, nv = Error{""};
  r.seconds = timed([&] {
    ex = over_seeds(o, *scheme, esplit.train, esplit.val, esplit.test, o.hidden);
    if (ex) nv = over_seeds(o, *scheme, nsplit.train, nsplit.val, nsplit.test, o.hidden);
  });
  if (!ex) return ex.error();
  if (!nv) return nv.error();
  const double dm = 100.0 * (nv->mean.mean / ex->mean.mean - 1.0), dx = 100.0 * (nv->max.mean / ex->max.mean - 1.0);
  o.say("quality: expert mean " + f3(ex->mean.mean) + " m, novice " + f3(nv->mean.mean) + " m");
  CsvTable csv{{"novice", "mean_error_m", "std_m", "max_error_m"},
               {{0, ex->mean.mean, ex->std.mean, ex->max.mean}, {1, nv->mean.mean, nv->std.mean, nv->max.mean}}};
  if (auto st = write_csv(o.out_path("quality.csv"), csv); !st) return st.error();
  r.markdown = "### Data quality (`quality.csv`), ball scheme, " + std::to_string(o.hidden) +
               " hidden units\n\nExpert data: " + expert_source + "; novice data: " + novice_source +
               ". Each set is tested on its own constant test part (as the paper).\n\n"
               "| data | mean error [m] | max error [m] |\n|---|---:|---:|\n| expert | " + f3(ex->mean.mean) + " | " +
               f3(ex->max.mean) + " |\n| novice | " + f3(nv->mean.mean) + " | " + f3(nv->max.mean) +
               " |\n| novice vs expert | " + fmt("%+.0f %%", dm) + " | " + fmt("%+.0f %%", dx) +
               " |\n| paper | +300 % | +670 % |\n";
  check(r, ex->mean.mean > 0 && ex->mean.mean < 5.0, "expert error out of (0, 5) m");
  check(r, nv->mean.mean > ex->mean.mean, "novice data not worse than expert data");
  return r;
}

}  // namespace fs::eval
