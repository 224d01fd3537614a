#include "fs/learn/snapshot_table.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "fs/common/csv.h"
#include "fs/learn/atomic_file.h"

namespace fs::learn {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Strict number: the whole cell must parse and be finite ("nan", "inf", "1e999" are errors).
bool parse_number(std::string_view cell, double& out) {
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  return ec == std::errc() && ptr == cell.data() + cell.size() && std::isfinite(out);
}

std::string fmt_number(double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("0");
}

}  // namespace

std::string agent_column(int unum, char c) {
  // Appended, not `"p" + std::to_string(unum)`: inlined in a unity build, GCC 12 warns a false -Wrestrict.
  std::string s = "p";
  s += std::to_string(unum);
  s += '_';
  s += c;
  return s;
}

SnapshotTable::SnapshotTable(std::vector<std::string> columns)
    : columns_(std::move(columns)), values_(0, static_cast<Eigen::Index>(columns_.size())) {}

int SnapshotTable::column(std::string_view name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

bool SnapshotTable::has_standard_columns() const {
  if (column("ball_x") < 0 || column("ball_y") < 0) return false;
  for (int u = 1; u <= kNumAgents; ++u)
    if (column(agent_column(u, 'x')) < 0 || column(agent_column(u, 'y')) < 0) return false;
  return true;
}

Result<SnapshotTable> SnapshotTable::parse_csv(std::string_view text, const std::string& source) {
  SnapshotTable t;
  int line_no = 0;
  int context_col = -1;
  size_t n_cells = 0;
  bool have_header = false;
  std::vector<double> row, data;
  std::vector<std::string> contexts;
  std::vector<int> lines;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view line = trim(text.substr(pos, nl - pos));
    pos = nl + 1;
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    if (line.empty() || line.front() == '#') continue;
    auto split = csv::split_line(line);
    if (!split) return Error{where + split.error().message};
    std::vector<std::string_view> cells;
    cells.reserve(split->size());
    for (const std::string& c : *split) cells.push_back(trim(c));
    if (!have_header) {
      std::set<std::string_view> seen;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty()) return Error{where + "empty column name in header (column " + std::to_string(i + 1) + ")"};
        if (!seen.insert(cells[i]).second) return Error{where + "duplicate column '" + std::string(cells[i]) + "'"};
        if (cells[i] == "context") {
          context_col = static_cast<int>(i);
        } else {
          t.columns_.emplace_back(cells[i]);
        }
      }
      n_cells = cells.size();
      t.has_context_ = context_col >= 0;
      have_header = true;
      continue;
    }
    if (cells.size() != n_cells)
      return Error{where + "expected " + std::to_string(n_cells) + " columns, found " + std::to_string(cells.size())};
    row.clear();
    std::string ctx;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (static_cast<int>(i) == context_col) {
        ctx = std::string(cells[i]);
        continue;
      }
      double v = kMissing;
      if (!cells[i].empty() && !parse_number(cells[i], v)) {
        const std::string col = t.columns_[row.size()];
        return Error{where + "column '" + col + "': '" + std::string(cells[i]) + "' is not a finite number"};
      }
      row.push_back(v);
    }
    data.insert(data.end(), row.begin(), row.end());
    if (t.has_context_) contexts.push_back(std::move(ctx));
    lines.push_back(line_no);
  }
  t.add_rows(data, static_cast<int>(lines.size()), contexts, lines);
  if (!have_header) return Error{source + ": empty file (no header line)"};
  if (t.rows() == 0) return Error{source + ": no data rows"};
  for (const char* c : {"ball_x", "ball_y"})
    if (t.column(c) < 0) return Error{source + ":1: missing required column '" + std::string(c) + "'"};
  return t;
}

Result<SnapshotTable> SnapshotTable::load_csv(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  return parse_csv(*text, path);
}

std::string SnapshotTable::to_csv() const {
  std::string out;
  for (size_t i = 0; i < columns_.size(); ++i) out += (i ? "," : "") + columns_[i];
  if (has_context_) out += columns_.empty() ? "context" : ",context";
  out += '\n';
  for (int r = 0; r < rows(); ++r) {
    for (int c = 0; c < cols(); ++c) {
      if (c) out += ',';
      if (!missing(values_(r, c))) out += fmt_number(values_(r, c));
    }
    if (has_context_) out += (cols() ? "," : "") + contexts_[r];
    out += '\n';
  }
  return out;
}

Status SnapshotTable::save_csv(const std::string& path) const { return write_file_atomic(path, to_csv()); }

void SnapshotTable::add_row(const std::vector<double>& values, const std::string& context, int line) {
  add_rows(values, 1, {context}, {line});
}

void SnapshotTable::add_rows(const std::vector<double>& row_major, int n, const std::vector<std::string>& contexts,
                             const std::vector<int>& lines) {
  const auto nc = static_cast<Eigen::Index>(columns_.size());
  FS_DEMAND(n >= 0 && row_major.size() == static_cast<size_t>(n) * columns_.size());
  FS_DEMAND((contexts.empty() || contexts.size() == static_cast<size_t>(n)) && (lines.empty() || lines.size() == static_cast<size_t>(n)));
  const Eigen::Index r0 = values_.rows();
  values_.conservativeResize(r0 + n, nc);
  values_.bottomRows(n) = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(row_major.data(), n, nc);
  if (has_context_)
    for (int i = 0; i < n; ++i) contexts_.push_back(contexts.empty() ? std::string() : contexts[static_cast<size_t>(i)]);
  for (int i = 0; i < n; ++i) lines_.push_back(lines.empty() ? 0 : lines[static_cast<size_t>(i)]);
}

SnapshotTable SnapshotTable::select(const std::vector<int>& rows) const {
  SnapshotTable t;
  t.columns_ = columns_;
  t.has_context_ = has_context_;
  t.values_.resize(static_cast<Eigen::Index>(rows.size()), values_.cols());
  for (size_t i = 0; i < rows.size(); ++i) {
    t.values_.row(static_cast<Eigen::Index>(i)) = values_.row(rows[i]);
    if (has_context_) t.contexts_.push_back(contexts_[rows[i]]);
    t.lines_.push_back(lines_[rows[i]]);
  }
  return t;
}

Result<SnapshotTable> SnapshotTable::with_context(const std::string& name) const {
  if (!has_context_) return Error{"data has no 'context' column, cannot select context '" + name + "'"};
  std::vector<int> keep;
  for (int r = 0; r < rows(); ++r)
    if (contexts_[r] == name) keep.push_back(r);
  if (keep.empty()) return Error{"no rows with context '" + name + "'"};
  return select(keep);
}

Result<SnapshotTable> SnapshotTable::concat(const SnapshotTable& other) const {
  if (other.columns_ != columns_ || other.has_context_ != has_context_)
    return Error{"cannot concatenate tables with different columns"};
  SnapshotTable t = *this;
  t.values_.conservativeResize(rows() + other.rows(), values_.cols());
  t.values_.bottomRows(other.rows()) = other.values_;
  t.contexts_.insert(t.contexts_.end(), other.contexts_.begin(), other.contexts_.end());
  t.lines_.insert(t.lines_.end(), other.lines_.begin(), other.lines_.end());
  return t;
}

}  // namespace fs::learn
