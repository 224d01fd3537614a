#include "fs/learn/formation_eval.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "fs/assign/hungarian_solver.h"

namespace fs::learn {
namespace {

struct Acc {
  double sum = 0, sum_sq = 0, sse = 0, max_sum = 0, max_single = 0;
  int n = 0, rows = 0;
  void add(double d, double se) {
    sum += d;
    sum_sq += d * d;
    sse += se;
    ++n;
    max_single = std::max(max_single, d);
  }
  ErrorStats stats(bool row_max) const {
    ErrorStats s;
    s.samples = rows;
    s.pairs = n;
    if (n > 0) {
      s.mean_error_m = sum / n;
      s.std_m = std::sqrt(std::max(0.0, sum_sq / n - s.mean_error_m * s.mean_error_m));
    }
    s.max_error_m = row_max ? (rows > 0 ? max_sum / rows : 0.0) : max_single;
    s.sse = sse;
    return s;
  }
};

}  // namespace

Result<EvalResult> evaluate(const FormationFunction& f, const SnapshotTable& table) {
  const int bx = table.column("ball_x"), by = table.column("ball_y");
  if (bx < 0 || by < 0) return Error{"evaluation data lacks ball_x/ball_y"};
  std::vector<int> extra_cols;
  for (const auto& c : f.extra_features()) {
    const int k = table.column(c);
    if (k < 0) return Error{"evaluation data lacks column '" + c + "' needed by the " + f.kind()};
    extra_cols.push_back(k);
  }
  std::array<int, kNumAgents> cx{}, cy{};
  for (int u = 1; u <= kNumAgents; ++u) {
    cx[u - 1] = table.column(agent_column(u, 'x'));
    cy[u - 1] = table.column(agent_column(u, 'y'));
  }
  EvalResult r;
  Acc all;
  std::array<Acc, kNumAgents> per;
  std::vector<double> extra(extra_cols.size());
  for (int row = 0; row < table.rows(); ++row) {
    bool ok = !SnapshotTable::missing(table.at(row, bx)) && !SnapshotTable::missing(table.at(row, by));
    for (size_t i = 0; ok && i < extra_cols.size(); ++i) {
      extra[i] = table.at(row, extra_cols[i]);
      ok = !SnapshotTable::missing(extra[i]);
    }
    if (!ok) {
      ++r.skipped_rows;
      continue;
    }
    const Targets t = f.targets({{table.at(row, bx), table.at(row, by)}, extra});
    double row_max = 0;
    bool any = false;
    for (int u = 0; u < kNumAgents; ++u) {
      if (cx[u] < 0 || cy[u] < 0) continue;
      const double tx = table.at(row, cx[u]), ty = table.at(row, cy[u]);
      if (SnapshotTable::missing(tx) || SnapshotTable::missing(ty)) continue;
      const double dx = t[u].x - tx, dy = t[u].y - ty;
      const double d = std::hypot(dx, dy);
      all.add(d, dx * dx + dy * dy);
      per[u].add(d, dx * dx + dy * dy);
      ++per[u].rows;
      row_max = std::max(row_max, d);
      any = true;
    }
    if (any) {
      ++all.rows;
      all.max_sum += row_max;
    }
  }
  r.all = all.stats(true);
  for (int u = 0; u < kNumAgents; ++u) r.agents[u] = per[u].stats(false);
  return r;
}

Result<EvalResult> evaluate_matched(const FormationFunction& f, const SnapshotTable& table) {
  if (!f.extra_features().empty()) return Error{"role-matched evaluation takes ball-only functions"};
  if (!table.has_standard_columns()) return Error{"role-matched evaluation needs ball_x..p11_y"};
  const int bx = table.column("ball_x"), by = table.column("ball_y");
  EvalResult r;
  Acc all;
  assign::HungarianSolver solver;
  assign::WeightMatrix w(kNumAgents - 1, kNumAgents - 1);
  assign::Assignment a;
  for (int row = 0; row < table.rows(); ++row) {
    Targets data{};
    bool ok = !SnapshotTable::missing(table.at(row, bx)) && !SnapshotTable::missing(table.at(row, by));
    for (int u = 1; ok && u <= kNumAgents; ++u) {
      data[u - 1] = {table.at(row, table.column(agent_column(u, 'x'))), table.at(row, table.column(agent_column(u, 'y')))};
      ok = !SnapshotTable::missing(data[u - 1].x) && !SnapshotTable::missing(data[u - 1].y);
    }
    if (!ok) {
      ++r.skipped_rows;
      continue;
    }
    const Targets t = f.targets({{table.at(row, bx), table.at(row, by)}});
    for (int i = 1; i < kNumAgents; ++i)
      for (int j = 1; j < kNumAgents; ++j) w(i - 1, j - 1) = -std::hypot(t[i].x - data[j].x, t[i].y - data[j].y);
    if (auto st = solver.solve(w, a); !st) return st.error();
    double row_max = 0;
    for (int i = 0; i < kNumAgents; ++i) {
      const Vector2D& d = i == 0 ? data[0] : data[a.position_of_agent[i - 1] + 1];
      const double dx = t[i].x - d.x, dy = t[i].y - d.y, dist = std::hypot(dx, dy);
      all.add(dist, dx * dx + dy * dy);
      row_max = std::max(row_max, dist);
    }
    ++all.rows;
    all.max_sum += row_max;
  }
  r.all = all.stats(true);
  return r;
}

std::string to_json(const ErrorStats& s) {
  nlohmann::ordered_json j;
  j["samples"] = s.samples;
  j["mean_error_m"] = s.mean_error_m;
  j["std_m"] = s.std_m;
  j["max_error_m"] = s.max_error_m;
  j["sse"] = s.sse;
  return j.dump();
}

}  // namespace fs::learn
