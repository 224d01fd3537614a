#include "fs/rcss/sexp.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace fs::rcss::sexp {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool is_delim(char c) { return is_space(c) || c == '(' || c == ')' || c == '"' || c == '\0'; }

Error error_at(std::size_t pos, std::string message) { return Error{std::move(message), static_cast<long>(pos)}; }

}  // namespace

Status Document::parse(std::string_view text) {
  text_ = text;
  nodes_.clear();
  stack_.clear();
  if (text.size() >= std::numeric_limits<std::uint32_t>::max()) return Error{"input too large", 0};
  nodes_.push_back(Node{Kind::List, 0, static_cast<std::uint32_t>(text.size()), 0, 0, 0});
  stack_.emplace_back(0u, 0u);

  // Appends a node and links it as the last child of the innermost open list; false when over budget.
  auto add = [this](Kind kind, std::size_t offset, std::size_t length) -> bool {
    if (nodes_.size() >= options_.max_nodes) return false;
    const auto idx = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{kind, static_cast<std::uint32_t>(offset), static_cast<std::uint32_t>(length), 0, 0, 0});
    auto& open = stack_.back();
    Node& p = nodes_[open.first];
    if (p.count == 0) p.first = idx;
    else nodes_[open.second].next = idx;
    ++p.count;
    open.second = idx;
    return true;
  };
  auto over_budget = [this](std::size_t at) {
    return error_at(at, "too many tokens (limit " + std::to_string(options_.max_nodes) + ")");
  };

  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\0') {
      for (std::size_t j = i; j < n; ++j)
        if (text[j] != '\0' && !is_space(text[j])) return error_at(j, "data after the NUL terminator");
      break;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == '(') {
      if (static_cast<int>(stack_.size()) - 1 >= options_.max_depth)
        return error_at(i, "nesting deeper than " + std::to_string(options_.max_depth));
      if (!add(Kind::List, i, 0)) return over_budget(i);
      stack_.emplace_back(static_cast<std::uint32_t>(nodes_.size() - 1), 0u);
      ++i;
      continue;
    }
    if (c == ')') {
      if (stack_.size() == 1) return error_at(i, "unexpected ')'");
      Node& list = nodes_[stack_.back().first];
      list.length = static_cast<std::uint32_t>(i + 1 - list.offset);
      stack_.pop_back();
      ++i;
      continue;
    }
    if (stack_.size() == 1) return error_at(i, "token outside a list");
    if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) return error_at(i, "unterminated string");
      if (!add(Kind::String, i + 1, close - i - 1)) return over_budget(i);
      i = close + 1;
      continue;
    }
    std::size_t j = i;
    while (j < n && !is_delim(text[j])) ++j;
    if (!add(Kind::Atom, i, j - i)) return over_budget(i);
    i = j;
  }
  if (stack_.size() > 1) {
    return error_at(nodes_[stack_.back().first].offset,
                    "unbalanced parentheses: " + std::to_string(stack_.size() - 1) + " unclosed '('");
  }
  if (nodes_[0].count == 0) return error_at(0, "empty message");
  return ok_status();
}

std::optional<double> parse_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> parse_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace fs::rcss::sexp
