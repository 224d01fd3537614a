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
  std::map<std::string, std::size_t> col;
  std::size_t pos = 0, n_cols = 0;
  long line_no = 0;
  while (pos < csv.size()) {
    std::size_t end = csv.find('\n', pos);
    if (end == std::string_view::npos) end = csv.size();
    const std::string_view line = csv.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    auto cells_r = split_csv_line(line);
    if (!cells_r) return Error{where + cells_r.error().message};
    const auto& c = *cells_r;
    if (col.empty()) {
      for (std::size_t i = 0; i < c.size(); ++i) col[c[i]] = i;
      n_cols = c.size();
      std::vector<std::string> need = spec.ys;
      need.push_back(spec.x);
      if (spec.err) need.push_back(*spec.err);
      if (spec.group) need.push_back(*spec.group);
      for (const auto& n : need)
        if (!col.count(n)) return Error{where + "the table has no column '" + n + "'"};
      continue;
    }
    if (c.size() != n_cols)
      return Error{where + "expected " + std::to_string(n_cols) + " cells, got " + std::to_string(c.size())};
    auto x = parse_csv_double(c[col[spec.x]], spec.x);
    if (!x) return Error{where + x.error().message};
    for (const auto& yname : spec.ys) {
      auto y = parse_csv_double(c[col[yname]], yname);
      if (!y) return Error{where + y.error().message};
      const std::string name = spec.group ? c[col[*spec.group]] : yname;
      if (!series.count(name)) order.push_back(name);
      Points& p = series[name];
      p.x.push_back(*x);
      p.y.push_back(*y);
      if (spec.err) {
        auto e = parse_csv_double(c[col[*spec.err]], *spec.err);
        if (!e) return Error{where + e.error().message};
        p.e.push_back(*e);
      }
    }
  }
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
