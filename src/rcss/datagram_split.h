#pragma once
// Internal: splitting a client datagram into its top-level commands.

#include <string>
#include <string_view>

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

}  // namespace detail

}  // namespace fs::rcss
