#include "fs/viz/plot_table.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "fs/viz/csv.h"

namespace fs::viz {

Result<LinePlot> plot_csv_table(std::string_view csv, const PlotTableSpec& spec) {
  if (spec.ys.empty()) return Error{"plot: at least one y column is needed"};
  if ((spec.err || spec.group) && spec.ys.size() != 1)
    return Error{"plot: an error or group column needs exactly one y column"};
  if (auto st = spec.plot.validate(); !st) return st.error();
  struct Points {
    std::vector<double> x, y, e;
  };
  std::vector<std::string> order;  // series in order of first appearance
  std::map<std::string, Points> series;
  CsvColumns col;
  auto check_header = [&]() -> Status {
    std::vector<std::string> need = spec.ys;
    need.push_back(spec.x);
    if (spec.err) need.push_back(*spec.err);
    if (spec.group) need.push_back(*spec.group);
    for (const auto& n : need)
      if (!col.count(n)) return Error{"the table has no column '" + n + "'"};
    return ok_status();
  };
  auto add_row = [&](const std::vector<std::string>& c) -> Status {
    auto x = parse_csv_double(c[col[spec.x]], spec.x);
    if (!x) return x.error();
    for (const auto& yname : spec.ys) {
      auto y = parse_csv_double(c[col[yname]], yname);
      if (!y) return y.error();
      const std::string name = spec.group ? c[col[*spec.group]] : yname;
      if (!series.count(name)) order.push_back(name);
      Points& p = series[name];
      p.x.push_back(*x);
      p.y.push_back(*y);
      if (spec.err) {
        auto e = parse_csv_double(c[col[*spec.err]], *spec.err);
        if (!e) return e.error();
        p.e.push_back(*e);
      }
    }
    return ok_status();
  };
  if (auto st = read_csv_rows(csv, col, check_header, add_row); !st) return st.error();
  if (col.empty()) return Error{"plot: empty table (no header)"};
  LinePlotOptions opt = spec.plot;
  if (opt.x_label.empty()) opt.x_label = spec.x;
  if (opt.y_label.empty()) opt.y_label = spec.ys.size() == 1 ? spec.ys[0] : "";
  LinePlot plot(opt);
  for (const auto& name : order) {
    const Points& p = series[name];
    std::vector<std::size_t> idx(p.x.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return p.x[a] < p.x[b]; });
    std::vector<double> xs, ys, es;
    for (auto i : idx) {
      xs.push_back(p.x[i]);
      ys.push_back(p.y[i]);
      if (!p.e.empty()) es.push_back(p.e[i]);
    }
    if (auto st = plot.add_series(name, std::move(xs), std::move(ys), std::move(es)); !st) return st.error();
  }
  return plot;
}

}  // namespace fs::viz
