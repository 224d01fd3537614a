#pragma once
// Internal helpers shared by the typed message parsers (not installed API).

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "fs/common/result.h"
#include "fs/rcss/sexp.h"
#include "fs/rcss/types.h"
#include "fs/rcss/wire_format.h"

namespace fs::rcss::detail {

inline Error error_at(const sexp::Value& at, std::string message) {
  return Error{std::move(message), at.valid() ? at.offset() : -1};
}

/// Short, printable excerpt of a token for error messages.
inline std::string excerpt(const sexp::Value& v) {
  if (!v.valid()) return "<end of list>";
  std::string_view t = v.text();
  std::string out(t.substr(0, 40));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  if (t.size() > 40) out += "...";
  return out;
}

inline Result<double> get_double(const sexp::Value& v, std::string_view what) {
  if (auto d = v.as_double()) return *d;
  return error_at(v, std::string(what) + ": expected a number, got '" + excerpt(v) + "'");
}

inline Result<int> get_int(const sexp::Value& v, std::string_view what) {
  if (auto i = v.as_int()) return *i;
  return error_at(v, std::string(what) + ": expected an integer, got '" + excerpt(v) + "'");
}

/// Checks that `list` is a list whose first child is the atom `head`.
inline Status expect_head(const sexp::Value& list, std::string_view head) {
  if (!list.is_list()) return error_at(list, "expected a list");
  if (!list.first().is(head))
    return error_at(list.first(), "expected '" + std::string(head) + "', got '" + excerpt(list.first()) + "'");
  return ok_status();
}

/// Parses `text` into `doc` and returns its single top-level list.
inline Result<sexp::Value> single_root(sexp::Document& doc, std::string_view text) {
  if (auto st = doc.parse(text); !st) return st.error();
  if (doc.roots().size() != 1)
    return Error{"expected one message, got " + std::to_string(doc.roots().size()), -1};
  return doc.front();
}

/// T::parse(text) in terms of T::from_sexp.
template <class T>
Result<T> parse_single(std::string_view text) {
  sexp::Document doc;
  auto root = single_root(doc, text);
  if (!root) return root.error();
  return T::from_sexp(*root);
}

/// `FS_TRY(var, expr)`-like helper: assigns or returns the error.
#define FS_RCSS_TRY(lhs, expr)                  \
  do {                                          \
    auto fs_rcss_try_ = (expr);                 \
    if (!fs_rcss_try_) return fs_rcss_try_.error(); \
    lhs = std::move(*fs_rcss_try_);             \
  } while (0)

/// The child list `(NAME ...)` of `section` (after its head), e.g. (count N) in (arm ...), or an invalid Value.
inline sexp::Value find_sub(const sexp::Value& section, std::string_view name) {
  for (sexp::Value c = section.first().next(); c.valid(); c = c.next())
    if (c.is_list() && c.first().is(name)) return c;
  return {};
}

/// N of the child `(NAME N)` of `section`.
inline Result<int> sub_int(const sexp::Value& section, std::string_view name) {
  const sexp::Value c = find_sub(section, name);
  if (!c.valid() || c.size() != 2)
    return error_at(section, std::string(section.first().text()) + ": missing (" + std::string(name) + " N)");
  return get_int(c[1], name);
}

/// `(arm (movable N) (expires N) (target DIST DIR) (count N))` as in sense_body and fullstate (their Arm types).
template <class Arm>
Result<Arm> parse_arm(const sexp::Value& s) {
  Arm a;
  FS_RCSS_TRY(a.movable, sub_int(s, "movable"));
  FS_RCSS_TRY(a.expires, sub_int(s, "expires"));
  const sexp::Value t = find_sub(s, "target");
  if (!t.valid() || t.size() != 3) return error_at(s, "arm: missing (target DIST DIR)");
  FS_RCSS_TRY(a.target_dist, get_double(t[1], "arm target dist"));
  FS_RCSS_TRY(a.target_dir, get_double(t[2], "arm target dir"));
  FS_RCSS_TRY(a.count, sub_int(s, "count"));
  return a;
}

/// `(HEAD N1 ... Nk [N])`: the k numbers after the head (T = int or double) into `out`, then a (k+1)-th into
/// `opt` when the section has one and `opt` is not null; any other length is the error `message`. Shared by
/// sense_body's and fullstate's stamina, count and focus_point sections; `what` names the numbers in errors.
template <class T>
Status get_numbers(const sexp::Value& s, std::initializer_list<T*> out, std::optional<T>* opt,
                   std::string_view what, std::string message) {
  static_assert(std::is_same_v<T, int> || std::is_same_v<T, double>);
  const std::size_t k = out.size();
  if (s.size() != k + 1 && (!opt || s.size() != k + 2)) return error_at(s, std::move(message));
  auto get = [&](std::size_t i) -> Result<T> {
    if constexpr (std::is_same_v<T, int>) return get_int(s[i], what);
    else return get_double(s[i], what);
  };
  std::size_t i = 1;
  for (T* to : out) FS_RCSS_TRY(*to, get(i++));
  if (s.size() == k + 2) FS_RCSS_TRY(*opt, get(k + 1));
  return ok_status();
}

/// `(HEAD QUALITY WIDTH)`: sense_body's view_mode and fullstate's vmode.
inline Result<std::pair<ViewQuality, ViewWidth>> parse_view_mode(const sexp::Value& s, std::string_view what) {
  if (s.size() != 3) return error_at(s, std::string(what) + ": expected (" + std::string(s.first().text()) + " QUALITY WIDTH)");
  auto q = view_quality_from_string(s[1].text());
  auto w = view_width_from_string(s[2].text());
  if (!q || !w) return error_at(s, std::string(what) + ": unknown view mode '" + excerpt(s) + "'");
  return std::pair{*q, *w};
}

/// `A B`, the two-number pairs of the messages (score, speed, arm target, focus_point): integers as integers.
template <class T>
void append_two(std::string& out, T a, T b) {
  auto one = [&](T v) {
    if constexpr (std::is_integral_v<T>) append_int(out, v);
    else append_number(out, v);
  };
  one(a);
  out.push_back(' ');
  one(b);
}

/// `QUALITY WIDTH`, the form parse_view_mode reads.
inline void append_view_mode(std::string& out, ViewQuality quality, ViewWidth width) {
  out += to_string(quality);
  out.push_back(' ');
  out += to_string(width);
}

/// ` (arm (movable N) (expires N) (target DIST DIR) (count N))`, the form parse_arm reads.
template <class Arm>
void append_arm(std::string& out, const Arm& arm) {
  out += " (arm (movable ";
  append_int(out, arm.movable);
  out += ") (expires ";
  append_int(out, arm.expires);
  out += ") (target ";
  append_two(out, arm.target_dist, arm.target_dir);
  out += ") (count ";
  append_int(out, arm.count);
  out += "))";
}

/// ` (focus_point DIST DIR)` when both are known (v18+).
inline void append_focus_point(std::string& out, const std::optional<double>& dist, const std::optional<double>& dir) {
  if (!dist || !dir) return;
  out += " (focus_point ";
  append_two(out, *dist, *dir);
  out.push_back(')');
}

inline void append_opt(std::string& out, const std::optional<double>& v) {
  if (v) {
    out.push_back(' ');
    append_number(out, *v);
  }
}

}  // namespace fs::rcss::detail
