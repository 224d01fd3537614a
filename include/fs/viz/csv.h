#pragma once
/// @file
/// The viewer's CSV inputs: rows with a header, cells split by fs/common/csv.h (RFC 4180 quoting).

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"

namespace fs::viz {

/// A CSV header: column index by name.
using CsvColumns = std::map<std::string, std::size_t>;

/// Reads a CSV text with a header line. The first non-empty line fills `columns` and `on_header` is called once;
/// every later non-empty line is split, must have as many cells as the header and is given to `on_row`. Errors
/// (an unterminated quote, a row of another width, what a callback returns) get the prefix "line N: ".
/// `columns` stays empty when the text has no header line.
Status read_csv_rows(std::string_view text, CsvColumns& columns, const std::function<Status()>& on_header,
                     const std::function<Status(const std::vector<std::string>& cells)>& on_row);

/// Parses a finite double from a CSV cell (surrounding blanks allowed); `what` names it in the error.
Result<double> parse_csv_double(std::string_view cell, std::string_view what);

/// Parses an int from a CSV cell (surrounding blanks allowed); `what` names it in the error.
Result<int> parse_csv_int(std::string_view cell, std::string_view what);

}  // namespace fs::viz
