#pragma once
/// @file
/// Minimal CSV line splitting for the viewer's inputs (RFC 4180 quoting: "a,b" and "" inside quotes).

#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"

namespace fs::viz {

/// Splits one CSV line into cells; a trailing '\r' is dropped. Error on an unterminated quote.
Result<std::vector<std::string>> split_csv_line(std::string_view line);

/// Parses a finite double from a CSV cell (surrounding blanks allowed); `what` names it in the error.
Result<double> parse_csv_double(std::string_view cell, std::string_view what);

/// Parses an int from a CSV cell (surrounding blanks allowed); `what` names it in the error.
Result<int> parse_csv_int(std::string_view cell, std::string_view what);

}  // namespace fs::viz
