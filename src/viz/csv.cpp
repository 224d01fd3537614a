#include "fs/viz/csv.h"

#include <charconv>
#include <cmath>

#include "fs/common/csv.h"

namespace fs::viz {
namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}
}  // namespace

Status read_csv_rows(std::string_view text, CsvColumns& columns, const std::function<Status()>& on_header,
                     const std::function<Status(const std::vector<std::string>& cells)>& on_row) {
  std::size_t pos = 0, n_cols = 0;
  long line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty() || line == "\r") continue;
    auto where = [&](const Error& e) { return Error{"line " + std::to_string(line_no) + ": " + e.message}; };
    auto cells = csv::split_line(line);
    if (!cells) return where(cells.error());
    if (columns.empty()) {
      for (std::size_t i = 0; i < cells->size(); ++i) columns[(*cells)[i]] = i;
      n_cols = cells->size();
      if (auto st = on_header(); !st) return where(st.error());
      continue;
    }
    if (cells->size() != n_cols)
      return where(Error{"expected " + std::to_string(n_cols) + " cells, got " + std::to_string(cells->size())});
    if (auto st = on_row(*cells); !st) return where(st.error());
  }
  return ok_status();
}

Result<double> parse_csv_double(std::string_view cell, std::string_view what) {
  const std::string_view s = trim(cell);
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || p != s.data() + s.size() || !std::isfinite(v))
    return Error{"expected a finite number for " + std::string(what) + ", got '" + std::string(cell) + "'"};
  return v;
}

Result<int> parse_csv_int(std::string_view cell, std::string_view what) {
  const std::string_view s = trim(cell);
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || p != s.data() + s.size())
    return Error{"expected an integer for " + std::string(what) + ", got '" + std::string(cell) + "'"};
  return v;
}

}  // namespace fs::viz
