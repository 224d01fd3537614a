#pragma once
// Internal: parse/format of the `(NAME (key value)...)` parameter messages through the structs' visit().

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "parse_util.h"

namespace fs::rcss::detail {

template <class P>
Result<P> parse_params(std::string_view text, std::string_view head) {
  sexp::Document doc;
  auto root = single_root(doc, text);
  if (!root) return root.error();
  if (auto st = expect_head(*root, head); !st) return st.error();

  // Collect the entries once; the visitor then looks each member up (both are short, one-off messages).
  std::vector<std::pair<std::string_view, sexp::Value>> entries;
  entries.reserve(root->size());
  for (sexp::Value e = root->first().next(); e.valid(); e = e.next()) {
    if (!e.is_list() || e.size() != 2 || !e.first().is_atom())
      return error_at(e, std::string(head) + ": expected (name value), got '" + excerpt(e) + "'");
    entries.emplace_back(e.first().text(), e[1]);
  }

  P p;
  std::optional<Error> error;
  p.visit([&](const char* name, auto& member) {
    if (error) return;
    const std::string_view key(name);
    for (const auto& [k, v] : entries) {
      if (k != key) continue;
      using T = std::decay_t<decltype(member)>;
      if constexpr (std::is_same_v<T, bool>) {
        if (v.is("1") || v.is("true") || v.is("on")) member = true;
        else if (v.is("0") || v.is("false") || v.is("off")) member = false;
        else error = error_at(v, std::string(key) + ": expected 0 or 1, got '" + excerpt(v) + "'");
      } else if constexpr (std::is_same_v<T, int>) {
        if (auto i = v.as_int()) member = *i;
        else error = error_at(v, std::string(key) + ": expected an integer, got '" + excerpt(v) + "'");
      } else if constexpr (std::is_same_v<T, double>) {
        if (auto d = v.as_double()) member = *d;
        else error = error_at(v, std::string(key) + ": expected a number, got '" + excerpt(v) + "'");
      } else {
        static_assert(std::is_same_v<T, std::string>);
        if (v.is_string() || v.is_atom()) member = std::string(v.text());
        else error = error_at(v, std::string(key) + ": expected a string, got '" + excerpt(v) + "'");
      }
      break;
    }
  });
  if (error) return *error;
  return p;
}

template <class P>
std::string format_params(const P& p, std::string_view head) {
  std::string out;
  out.reserve(4096);
  out.push_back('(');
  out.append(head);
  out.push_back(' ');
  p.visit([&](const char* name, const auto& member) {
    using T = std::decay_t<decltype(member)>;
    out.push_back('(');
    out.append(name);
    out.push_back(' ');
    if constexpr (std::is_same_v<T, bool>) out.push_back(member ? '1' : '0');
    else if constexpr (std::is_same_v<T, int>) append_int(out, member);
    else if constexpr (std::is_same_v<T, double>) append_number(out, member);
    else append_quoted(out, member);
    out.push_back(')');
  });
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss::detail
