#pragma once
/// @file
/// The one CSV line splitter of the project (RFC 4180 quoting: `"a,b"` is one cell, `""` inside quotes is a
/// quote), shared by the snapshot tables (fs_learn) and the viewer's inputs (fs_viz). Cells are returned as
/// written, blanks included: trimming and number parsing are the callers' rules.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fs/common/result.h"

namespace fs::csv {

/// Splits one line into its cells (at least one: an empty line is one empty cell); a trailing '\r' is dropped.
/// Error "unterminated quoted cell" when a quote is left open.
inline Result<std::vector<std::string>> split_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string> cells;
  std::string cell;
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c != '"') {
        cell += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else {
        in_quotes = false;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (in_quotes) return Error{"unterminated quoted cell"};
  cells.push_back(std::move(cell));
  return cells;
}

}  // namespace fs::csv
