#pragma once
/// @file
/// Number and string formatting as rcssserver writes it (C++ ostream defaults: `%g` with 6 significant digits,
/// so 125.096, 0.006, 1e-07, 4.60298e-18, -0, 130600, 1.23457e+06).
///
/// Round trip: a double read from text with at most 6 significant digits (everything rcssserver prints) is
/// printed back to the same number; values with more digits are rounded to 6 (the server's own precision).

#include <string>
#include <string_view>

namespace fs::rcss {

/// Appends `v` like `std::ostream << v` with default flags and precision 6.
void append_number(std::string& out, double v);
/// Appends the decimal integer `v`.
void append_int(std::string& out, long long v);
/// `v` formatted like append_number.
std::string format_number(double v);
/// Appends `"s"` (rcssserver has no escapes; `s` must not contain a double quote).
void append_quoted(std::string& out, std::string_view s);

}  // namespace fs::rcss
