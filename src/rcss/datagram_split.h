#pragma once
// Internal: splitting a client datagram into its top-level commands.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/sexp.h"

namespace fs::rcss {

namespace detail {

// Splits a datagram into top-level chunks: balanced lists (quotes respected), runs of garbage between
// them, and an unbalanced tail; `on_chunk(text, offset, error_or_empty)` gets each.
template <class F>
void split_datagram(std::string_view d, F&& on_chunk) {
  std::size_t i = 0;
  const std::size_t n = d.size();
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; };
  while (i < n) {
    const char c = d[i];
    if (c == '\0') {
      std::size_t j = i;
      while (j < n && (d[j] == '\0' || is_space(d[j]))) ++j;
      if (j < n) on_chunk(d.substr(j), j, std::string("data after the NUL terminator"));
      return;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c != '(') {
      std::size_t j = i;
      while (j < n && d[j] != '(' && d[j] != '\0') ++j;
      on_chunk(d.substr(i, j - i), i, std::string("garbage outside a command"));
      i = j;
      continue;
    }
    int depth = 0;
    bool in_string = false;
    std::size_t j = i;
    for (; j < n; ++j) {
      const char x = d[j];
      if (in_string) {
        if (x == '"') in_string = false;
        continue;
      }
      if (x == '\0') break;
      if (x == '"') in_string = true;
      else if (x == '(') ++depth;
      else if (x == ')' && --depth == 0) break;
    }
    if (j >= n || d[j] != ')') {
      on_chunk(d.substr(i, j - i), i, std::string("unbalanced parentheses"));
      i = j;
      continue;
    }
    on_chunk(d.substr(i, j + 1 - i), i, std::string());
    i = j + 1;
  }
}

// Parses every top-level command of datagram `d` with `from_sexp` (sexp::Value -> Result<command>): one
// `Parsed{text, result}` per chunk of split_datagram, error offsets counted from the start of the datagram.
template <class Parsed, class FromSexp>
std::vector<Parsed> parse_each_command(std::string_view d, FromSexp&& from_sexp) {
  std::vector<Parsed> out;
  sexp::Document doc;
  split_datagram(d, [&](std::string_view text, std::size_t offset, std::string error) {
    if (!error.empty()) {
      out.push_back({text, Error{std::move(error), static_cast<long>(offset)}});
      return;
    }
    auto shifted = [&](Error e) {
      if (e.offset >= 0) e.offset += static_cast<long>(offset);
      return e;
    };
    if (auto st = doc.parse(text); !st) {
      out.push_back({text, shifted(st.error())});
      return;
    }
    auto cmd = from_sexp(doc.front());
    if (!cmd) {
      out.push_back({text, shifted(cmd.error())});
      return;
    }
    out.push_back({text, std::move(cmd)});
  });
  return out;
}

}  // namespace detail

}  // namespace fs::rcss
