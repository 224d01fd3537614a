#include "fs/learn/formation_eval.h"

#include <cmath>
#include <nlohmann/json.hpp>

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
