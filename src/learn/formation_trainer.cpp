#include "fs/learn/formation_trainer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <cmath>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs::learn {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::vector<int> shuffled(int n, std::uint64_t seed) {
  std::vector<int> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) {  // Fisher-Yates with our own draw: same order on every platform
    const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
    std::swap(idx[static_cast<size_t>(i)], idx[static_cast<size_t>(j)]);
  }
  return idx;
}

template <class F>
void parallel_for(int n, int threads, F&& fn) {
  std::atomic<int> next{0};
  auto work = [&](int worker) {
    for (int i = next++; i < n; i = next++) fn(i, worker);
  };
  const int k = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int w = 1; w < k; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
}

// One agent's data in the working tables.
struct AgentData {
  std::vector<int> in_cols;  // working-table columns in net input order
  int tx = -1, ty = -1;
  Eigen::MatrixXd x, t, xv, tv;  // scaled
  MinMaxScaling in_s, out_s;
  int dropped = 0;
};

// Columns of the rows where every input and the target are present, raw.
void gather(const SnapshotTable& tab, const AgentData& d, Eigen::MatrixXd& x, Eigen::MatrixXd& t, int& dropped) {
  std::vector<int> rows;
  for (int r = 0; r < tab.rows(); ++r) {
    bool ok = !SnapshotTable::missing(tab.at(r, d.tx)) && !SnapshotTable::missing(tab.at(r, d.ty));
    for (int c : d.in_cols) ok = ok && !SnapshotTable::missing(tab.at(r, c));
    if (ok) {
      rows.push_back(r);
    } else {
      ++dropped;
    }
  }
  x.resize(static_cast<Eigen::Index>(d.in_cols.size()), static_cast<Eigen::Index>(rows.size()));
  t.resize(2, static_cast<Eigen::Index>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) {
    for (size_t i = 0; i < d.in_cols.size(); ++i) x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = tab.at(rows[k], d.in_cols[i]);
    t(0, static_cast<Eigen::Index>(k)) = tab.at(rows[k], d.tx);
    t(1, static_cast<Eigen::Index>(k)) = tab.at(rows[k], d.ty);
  }
}

void scale_rows(Eigen::MatrixXd& m, const MinMaxScaling& s) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) m(i, k) = s.apply(static_cast<int>(i), m(i, k));
}

}  // namespace

PairTable helios_pairs() { return {1, 3, 2, 5, 4, 6, 8, 7, 10, 9, 11}; }

SnapshotTable mirror_table(const SnapshotTable& t, const PairTable& pairs) {
  SnapshotTable m = t;
  const int by = t.column("ball_y");
  for (int r = 0; r < t.rows(); ++r) {
    if (by >= 0) m.at(r, by) = -t.at(r, by);
    for (int u = 1; u <= kNumAgents; ++u) {
      const int p = pairs[u - 1];
      const int ux = t.column(agent_column(u, 'x')), uy = t.column(agent_column(u, 'y'));
      const int px = t.column(agent_column(p, 'x')), py = t.column(agent_column(p, 'y'));
      if (ux < 0 || uy < 0 || px < 0 || py < 0) continue;
      m.at(r, ux) = t.at(r, px);
      m.at(r, uy) = -t.at(r, py);
    }
  }
  return m;
}

Status SplitOptions::validate() const {
  if (!(train_fraction > 0 && val_fraction >= 0 && train_fraction + val_fraction <= 1.0))
    return Error{"SplitOptions: train_fraction " + std::to_string(train_fraction) + " + val_fraction " +
                 std::to_string(val_fraction) + " must be in (0, 1] with train_fraction > 0"};
  return ok_status();
}

std::vector<std::vector<int>> twin_groups(const SnapshotTable& t) {
  const int bx = t.column("ball_x"), by = t.column("ball_y");
  std::vector<int> group_of(static_cast<size_t>(t.rows()), -1);
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < t.rows(); ++i) {
    if (group_of[static_cast<size_t>(i)] >= 0) continue;
    group_of[static_cast<size_t>(i)] = static_cast<int>(groups.size());
    groups.push_back({i});
    if (bx < 0 || by < 0 || std::abs(t.at(i, by)) < 1e-9) continue;
    for (int j = i + 1; j < t.rows(); ++j) {
      if (group_of[static_cast<size_t>(j)] >= 0) continue;
      if (std::abs(t.at(j, bx) - t.at(i, bx)) < 1e-6 && std::abs(t.at(j, by) + t.at(i, by)) < 1e-6) {
        group_of[static_cast<size_t>(j)] = group_of[static_cast<size_t>(i)];
        groups.back().push_back(j);
        break;
      }
    }
  }
  return groups;
}

Split split_table(const SnapshotTable& t, const SplitOptions& o) {
  const int n = t.rows();
  const int n_test = static_cast<int>(std::lround(n * (1.0 - o.train_fraction - o.val_fraction)));
  const int n_val = static_cast<int>(std::lround(n * o.val_fraction));
  std::vector<std::vector<int>> groups;
  if (o.twins_together) {
    groups = twin_groups(t);
  } else {
    for (int i = 0; i < n; ++i) groups.push_back({i});
  }
  // Whole groups go to the test part until it is full, then (reshuffled) to validation, the rest to training.
  const auto perm = shuffled(static_cast<int>(groups.size()), o.test_seed);
  std::vector<int> test, rest_groups;
  for (int g : perm) {
    if (static_cast<int>(test.size()) < n_test) {
      for (int r : groups[static_cast<size_t>(g)]) test.push_back(r);
    } else {
      rest_groups.push_back(g);
    }
  }
  const auto perm2 = shuffled(static_cast<int>(rest_groups.size()), o.val_seed);
  std::vector<int> val, train;
  for (int k : perm2) {
    auto& dst = static_cast<int>(val.size()) < n_val ? val : train;
    for (int r : groups[static_cast<size_t>(rest_groups[static_cast<size_t>(k)])]) dst.push_back(r);
  }
  std::sort(test.begin(), test.end());
  std::sort(val.begin(), val.end());
  std::sort(train.begin(), train.end());
  return {t.select(train), t.select(val), t.select(test)};
}

Status TrainOptions::validate() const {
  if (hidden < 1 || hidden > 256) return Error{"TrainOptions.hidden = " + std::to_string(hidden) + ": must be in 1..256"};
  if (restarts < 1) return Error{"TrainOptions.restarts = " + std::to_string(restarts) + ": must be >= 1"};
  if (ensemble < 1) return Error{"TrainOptions.ensemble = " + std::to_string(ensemble) + ": must be >= 1"};
  if (threads < 1) return Error{"TrainOptions.threads = " + std::to_string(threads) + ": must be >= 1"};
  for (int u = 1; u <= kNumAgents; ++u) {
    const int p = pairs[u - 1];
    if (p < 1 || p > kNumAgents || pairs[p - 1] != u)
      return Error{"TrainOptions.pairs: agent " + std::to_string(u) + " pairs with " + std::to_string(p) + ", which is not symmetric"};
  }
  return lm.validate();
}

Result<TrainResult> train_formation(const Scheme& scheme, const SnapshotTable& train_in, const SnapshotTable& val_in,
                                    const TrainOptions& o) {
  const auto t0 = Clock::now();
  if (auto st = o.validate(); !st) return st.error();
  if (!train_in.has_standard_columns()) return Error{"training data lacks standard columns (ball_x..p11_y)"};
  if (auto st = scheme.check_columns(train_in); !st) return st.error();
  if (val_in.rows() > 0 && val_in.columns() != train_in.columns()) return Error{"validation data has different columns from training data"};

  SnapshotTable work = train_in, work_val = val_in.rows() > 0 ? val_in : SnapshotTable(train_in.columns());
  if (o.mirror) {
    auto a = work.concat(mirror_table(work, o.pairs));
    if (!a) return a.error();
    work = std::move(*a);
    if (work_val.rows() > 0) {
      auto b = work_val.concat(mirror_table(work_val, o.pairs));
      if (!b) return b.error();
      work_val = std::move(*b);
    }
  }

  TrainResult res;
  FormationWeights& w = res.weights;
  w.context = o.context;
  w.scheme = scheme;
  w.scheme.set_context(o.context);
  for (const auto& f : scheme.feature_names()) {
    if (f == "ball") continue;
    w.feature_widths.emplace_back(f, static_cast<int>(Scheme::feature_columns(train_in, f)->size()));
  }

  std::array<AgentData, kNumAgents> data;
  auto prepare = [&](int u) {
    AgentData& d = data[u - 1];
    d = AgentData{};
    d.tx = work.column(agent_column(u, 'x'));
    d.ty = work.column(agent_column(u, 'y'));
    for (const auto& s : scheme.sources(u)) {
      if (s.is_agent()) {
        d.in_cols.push_back(work.column(agent_column(s.agent, 'x')));
        d.in_cols.push_back(work.column(agent_column(s.agent, 'y')));
      } else {
        const auto cols = Scheme::feature_columns(work, s.feature);
        for (int c : *cols) d.in_cols.push_back(c);
      }
    }
    Eigen::MatrixXd x, t, xv, tv;
    gather(work, d, x, t, d.dropped);
    if (work_val.rows() > 0) {
      gather(work_val, d, xv, tv, d.dropped);
    } else {
      xv.resize(x.rows(), 0);
      tv.resize(2, 0);
    }
    if (x.cols() < 2) return Status(Error{"agent " + std::to_string(u) + ": fewer than 2 complete training rows"});
    d.in_s = MinMaxScaling::fit(x);
    d.out_s = MinMaxScaling::fit(t);
    scale_rows(x, d.in_s);
    scale_rows(xv, d.in_s);
    scale_rows(t, d.out_s);
    scale_rows(tv, d.out_s);
    d.x = std::move(x);
    d.t = std::move(t);
    d.xv = std::move(xv);
    d.tv = std::move(tv);
    return ok_status();
  };

  // Groups trained together: topological levels with the update, everything at once without.
  std::vector<std::vector<int>> groups;
  for (int u : scheme.order()) {
    const size_t lvl = o.update ? static_cast<size_t>(scheme.levels()[u - 1]) : 0;
    if (groups.size() <= lvl) groups.resize(lvl + 1);
    groups[lvl].push_back(u);
  }

  std::mutex mu;
  auto say = [&](const std::string& s) {
    if (!o.progress) return;
    std::lock_guard<std::mutex> lock(mu);
    o.progress(s);
  };
  std::array<AgentReport, kNumAgents> reports{};
  std::vector<std::unique_ptr<LmTrainer>> trainers;  // one per worker: buffers reused across its tasks
  for (int k = 0; k < o.threads; ++k) trainers.push_back(std::make_unique<LmTrainer>(o.lm));
  const int per_agent = o.restarts * o.ensemble;

  for (size_t g = 0; g < groups.size(); ++g) {
    const auto& group = groups[g];
    for (int u : group)
      if (auto st = prepare(u); !st) return st.error();
    struct Task {
      Mlp net;
      LmSummary sum;
      double score = 0;
      double seconds = 0;
    };
    // Data-set update: replace the trained agents' columns with their estimates (rows with all inputs). The
    // agents of a level are updated in parallel, unless one of them reads another's target columns (as a feature
    // column): then in order, as the estimates it reads depend on it. With one net per agent each agent's update
    // runs in its training task (the other agents of the level train on copies and read none of its columns).
    // After the last level the validation table is not read again.
    bool independent = true;
    for (int a : group)
      for (int b : group)
        for (int c : data[b - 1].in_cols) independent = independent && (a == b || (c != data[a - 1].tx && c != data[a - 1].ty));
    const bool last = g + 1 == groups.size();
    const bool update_in_task = o.update && independent && per_agent == 1;
    auto update_agent = [&](int u, const Mlp* nets, size_t count) {
      const AgentData& d = data[u - 1];
      std::vector<double> x(d.in_cols.size());
      for (SnapshotTable* tab : {&work, &work_val}) {
        if (last && tab == &work_val) continue;
        for (int r = 0; r < tab->rows(); ++r) {
          bool ok = true;
          for (size_t i = 0; i < d.in_cols.size(); ++i) {
            x[i] = tab->at(r, d.in_cols[i]);
            ok = ok && !SnapshotTable::missing(x[i]);
          }
          if (!ok) continue;
          double sx = 0, sy = 0;
          for (size_t k = 0; k < count; ++k) {
            double y[2];
            nets[k].predict(x.data(), y);
            sx += y[0];
            sy += y[1];
          }
          tab->at(r, d.tx) = sx / static_cast<double>(count);
          tab->at(r, d.ty) = sy / static_cast<double>(count);
        }
      }
    };
    std::vector<Task> tasks(group.size() * static_cast<size_t>(per_agent));
    parallel_for(static_cast<int>(tasks.size()), o.threads, [&](int i, int worker) {
      const auto ts = Clock::now();
      const int u = group[static_cast<size_t>(i / per_agent)];
      const int member = (i % per_agent) / o.restarts, restart = i % o.restarts;
      const AgentData& d = data[u - 1];
      Task& task = tasks[static_cast<size_t>(i)];
      task.net = Mlp(static_cast<int>(d.x.rows()), o.hidden, 2, o.activation);
      std::mt19937_64 rng(mix(o.seed ^ mix(static_cast<std::uint64_t>(u * 1000 + member * 37 + restart))));
      task.net.init_nguyen_widrow(rng);
      task.net.input_scaling() = d.in_s;
      task.net.output_scaling() = d.out_s;
      task.sum = trainers[static_cast<size_t>(worker)]->train(task.net, d.x, d.t, d.xv, d.tv);
      task.score = task.sum.best_val_mse >= 0 ? task.sum.best_val_mse : task.sum.final_mse;
      task.seconds = since(ts);
      say("  agent " + std::to_string(u) + " net " + std::to_string(member + 1) + "/" + std::to_string(o.ensemble) +
          (o.restarts > 1 ? " try " + std::to_string(restart + 1) + "/" + std::to_string(o.restarts) : "") + ": " +
          std::to_string(task.sum.epochs) + " epochs, " + to_string(task.sum.status) + ", train mse " +
          std::to_string(task.sum.final_mse) + (task.sum.best_val_mse >= 0 ? ", val mse " + std::to_string(task.sum.best_val_mse) : ""));
      if (update_in_task) update_agent(u, &task.net, 1);
    });
    for (size_t a = 0; a < group.size(); ++a) {
      const int u = group[a];
      AgentWeights& aw = w.agents[u - 1];
      AgentReport& rep = reports[u - 1];
      aw.unum = u;
      aw.inputs = scheme.sources(u);
      rep.unum = u;
      rep.level = scheme.levels()[u - 1];
      rep.train_rows = static_cast<int>(data[u - 1].x.cols());
      rep.val_rows = static_cast<int>(data[u - 1].xv.cols());
      rep.dropped_rows = data[u - 1].dropped;
      for (int m = 0; m < o.ensemble; ++m) {
        const Task* best = nullptr;
        for (int r = 0; r < o.restarts; ++r) {
          const Task& t = tasks[a * static_cast<size_t>(per_agent) + static_cast<size_t>(m * o.restarts + r)];
          rep.seconds += t.seconds;
          if (!best || t.score < best->score) best = &t;
        }
        aw.nets.push_back(best->net);
        rep.nets.push_back(best->sum);
      }
    }
    if (o.update && !update_in_task)
      parallel_for(static_cast<int>(group.size()), independent ? o.threads : 1, [&](int a, int) {
        const AgentWeights& aw = w.agents[group[static_cast<size_t>(a)] - 1];
        update_agent(group[static_cast<size_t>(a)], aw.nets.data(), aw.nets.size());
      });
    say("level " + std::to_string(g) + " done (" + std::to_string(group.size()) + " agents, " +
        std::to_string(since(t0)) + " s)");
  }
  for (int u : scheme.order()) res.agents.push_back(reports[u - 1]);
  nlohmann::json meta;
  meta["hidden"] = o.hidden;
  meta["activation"] = to_string(o.activation);
  meta["update"] = o.update;
  meta["seed"] = o.seed;
  meta["restarts"] = o.restarts;
  meta["ensemble"] = o.ensemble;
  meta["mirror"] = o.mirror;
  meta["weight_decay"] = o.lm.weight_decay;
  meta["bayesian"] = o.lm.bayesian;
  meta["train_rows"] = train_in.rows();
  w.meta_json = meta.dump();
  res.working_train = std::move(work);
  res.seconds = since(t0);
  return res;
}

}  // namespace fs::learn
