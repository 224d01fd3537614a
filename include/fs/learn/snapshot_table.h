#pragma once
/// @file
/// SnapshotTable: the expert's snapshots as a table (one row per snapshot, one column per named value), read
/// from and written to the project's snapshot CSV. Coordinates are metres in rcssserver's global frame (our
/// goal at x = -52.5). The standard columns are `ball_x,ball_y,p1_x,p1_y,...,p11_x,p11_y`; any other column
/// (`idx`, further features) is kept as a numeric feature. A column named `context` holds a text label per row.
/// An empty cell is a missing value (partial observability) and is stored as NaN; the text "nan"/"inf" or any
/// non-number in a numeric column is an error naming the line and column.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"

namespace fs::learn {

inline constexpr int kNumAgents = 11;

/// Column name of agent `unum` (1..11) coordinate `c` ('x' or 'y'), e.g. "p4_x".
std::string agent_column(int unum, char c);

class SnapshotTable {
 public:
  SnapshotTable() = default;
  /// An empty table with these numeric columns (no `context`).
  explicit SnapshotTable(std::vector<std::string> columns);

  /// Parses snapshot CSV text; `source` names the input in error messages ("file.csv:12: ...").
  static Result<SnapshotTable> parse_csv(std::string_view text, const std::string& source = "<csv>");
  /// Reads a snapshot CSV file.
  static Result<SnapshotTable> load_csv(const std::string& path);
  /// The CSV text of this table (missing values as empty cells, `context` last when present).
  std::string to_csv() const;
  /// Writes the CSV atomically (temp file + rename): on error nothing is left at `path`.
  Status save_csv(const std::string& path) const;

  int rows() const { return static_cast<int>(values_.rows()); }
  int cols() const { return static_cast<int>(columns_.size()); }
  const std::vector<std::string>& columns() const { return columns_; }
  /// Index of a numeric column, or -1.
  int column(std::string_view name) const;
  /// True when every standard column (ball and the 11 players) is present.
  bool has_standard_columns() const;

  /// Value (NaN when missing).
  double at(int row, int col) const { return values_(row, col); }
  double& at(int row, int col) { return values_(row, col); }
  static bool missing(double v) { return v != v; }
  const Eigen::MatrixXd& values() const { return values_; }
  Eigen::MatrixXd& values() { return values_; }

  /// Per-row `context` labels (empty vector when the CSV has no `context` column).
  const std::vector<std::string>& contexts() const { return contexts_; }
  /// Source line of each row (1-based, 0 for rows not read from a file).
  const std::vector<int>& lines() const { return lines_; }

  /// Appends a row (values in column order; `context` used only when the table has contexts).
  void add_row(const std::vector<double>& values, const std::string& context = "", int line = 0);
  /// Appends n rows at once, `row_major` holding n x columns() values (one reallocation: add_row copies the
  /// table each time, so building a large table row by row is quadratic); contexts and lines empty or n long.
  void add_rows(const std::vector<double>& row_major, int n, const std::vector<std::string>& contexts = {},
                const std::vector<int>& lines = {});
  /// The rows with the given indices, in that order.
  SnapshotTable select(const std::vector<int>& rows) const;
  /// The rows whose `context` equals `name`; error when the table has no context column or none match.
  Result<SnapshotTable> with_context(const std::string& name) const;
  /// This table followed by `other`'s rows (same columns required).
  Result<SnapshotTable> concat(const SnapshotTable& other) const;

 private:
  std::vector<std::string> columns_;
  Eigen::MatrixXd values_;
  std::vector<std::string> contexts_;
  bool has_context_ = false;
  std::vector<int> lines_;
};

}  // namespace fs::learn
