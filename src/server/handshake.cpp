#include "fs/server/handshake.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

namespace fs::server {
namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// A cursor over the NUL-free text, with sscanf's building blocks.
struct Cursor {
  std::string_view s;
  std::size_t i = 0;

  char peek() const { return i < s.size() ? s[i] : '\0'; }
  bool at_end() const { return i >= s.size(); }
  void skip_ws() { while (i < s.size() && is_space(s[i])) ++i; }
  bool starts_with(std::string_view p) const { return s.substr(i, p.size()) == p; }
  // A literal in a scanf format: a blank matches any run of white space (also none), other chars themselves.
  bool match_format(std::string_view fmt) {
    for (char f : fmt) {
      if (f == ' ') { skip_ws(); continue; }
      if (peek() != f || at_end()) return false;
      ++i;
    }
    return true;
  }
  // `%lf`: strtod after leading white space.
  std::optional<double> read_double() {
    skip_ws();
    if (at_end()) return std::nullopt;
    // strtod needs a terminated buffer; numbers are short, so copy at most 64 chars.
    std::string tmp(s.substr(i, 64));
    char* end = nullptr;
    const double v = std::strtod(tmp.c_str(), &end);
    if (end == tmp.c_str()) return std::nullopt;
    i += static_cast<std::size_t>(end - tmp.c_str());
    return v;
  }
  // `%d`
  std::optional<int> read_int() {
    skip_ws();
    std::size_t j = i;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    const std::size_t digits = j;
    long long v = 0;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])) && v < 100000000000LL) {
      v = v * 10 + (s[j] - '0');
      ++j;
    }
    if (j == digits) return std::nullopt;
    if (s[i] == '-') v = -v;
    i = j;
    if (v > INT32_MAX || v < INT32_MIN) return std::nullopt;
    return static_cast<int>(v);
  }
  // `%Ns`: up to N non-blank characters.
  std::string read_word(std::size_t max) {
    skip_ws();
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i]) && i - start < max) ++i;
    return std::string(s.substr(start, i - start));
  }
  // `%N[set]` with the team-name set; at least one character.
  std::optional<std::string> read_team_name(std::size_t max, bool (*in_set)(char)) {
    const std::size_t start = i;
    while (i < s.size() && in_set(s[i]) && i - start < max) ++i;
    if (i == start) return std::nullopt;
    return std::string(s.substr(start, i - start));
  }
};

bool is_blank_or_paren(char c) { return c == '(' || c == ')' || is_space(c); }

HandshakeError error(std::string_view what) { return HandshakeError{"(error " + std::string(what) + ")"}; }

// The older `%15[-_a-zA-Z0-9]` set used for online coach team and coach names.
bool is_coach_name_char(char c) {
  return c == '-' || c == '_' || std::isalnum(static_cast<unsigned char>(c)) != 0;
}

PlayerPortRequest parse_player_init(std::string_view text) {
  Cursor c{text};
  // " ( init %15[...] %n "
  if (!c.match_format(" ( init ")) return error("illegal_teamname");
  auto team = c.read_team_name(15, &is_team_name_char);
  if (!team) return error("illegal_teamname");
  c.skip_ws();
  if (!is_blank_or_paren(c.peek()) || c.at_end()) return error("illegal_teamname_or_too_long_teamname");

  PlayerInitRequest req;
  req.team = std::move(*team);
  while (!c.at_end() && c.peek() != '(') ++c.i;
  while (!c.at_end() && c.peek() != ')') {
    if (c.starts_with("(version ")) {
      // " ( version %lf ) %n "
      Cursor v = c;
      v.match_format(" ( version");
      auto ver = v.read_double();
      if (!ver || !v.match_format(" ) ")) return error("illegal_command_form");
      req.version = *ver;
      c = v;
    } else if (c.starts_with("(goalie)")) {
      req.goalie = true;
      c.i += 8;
    } else {
      return error("illegal_command_form");
    }
    if (!is_blank_or_paren(c.peek()) || c.at_end()) return error("illegal_command_form");
    c.skip_ws();
  }
  return req;
}

PlayerPortRequest parse_reconnect(std::string_view text) {
  Cursor c{text};
  // " ( reconnect %127s %d ) "
  if (!c.match_format(" ( reconnect ")) return error("illegal_command_form");
  std::string team = c.read_word(127);
  if (team.empty()) return error("illegal_command_form");
  auto unum = c.read_int();
  if (!unum) return error("illegal_command_form");
  return ReconnectRequest{std::move(team), *unum};
}

std::optional<MonitorInitRequest> parse_monitor_init(std::string_view text) {
  if (text.substr(0, 10) == "(dispinit)") return MonitorInitRequest{1.0};
  Cursor c{text};
  if (!c.match_format(" ( dispinit version")) return std::nullopt;
  auto v = c.read_double();
  if (!v) return std::nullopt;
  return MonitorInitRequest{*v};
}

}  // namespace

bool is_team_name_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 0x2B && u <= 0x5F) || (u >= 'a' && u <= 'z');
}

std::string_view datagram_text(std::string_view datagram) {
  const std::size_t nul = datagram.find('\0');
  if (nul != std::string_view::npos) datagram = datagram.substr(0, nul);
  if (!datagram.empty() && datagram.back() == '\n') datagram.remove_suffix(1);
  return datagram;
}

PlayerPortRequest parse_player_port_handshake(std::string_view datagram, bool reconnect_allowed) {
  const std::string_view text = datagram_text(datagram);
  if (auto m = parse_monitor_init(text)) return *m;
  if (text.substr(0, 6) == "(init ") return parse_player_init(text);
  if (text.substr(0, 11) == "(reconnect ") {
    if (!reconnect_allowed) return error("cannot_reconnect_while_playon");
    return parse_reconnect(text);
  }
  return error("unknown_command");
}

OnlineCoachRequest parse_online_coach_handshake(std::string_view datagram) {
  const std::string_view text = datagram_text(datagram);
  if (text.substr(0, 5) != "(init") return error("unknown_command");
  Cursor c{text};
  if (!c.match_format(" ( init ")) return error("illegal_command_form");
  auto team = c.read_team_name(15, &is_coach_name_char);
  if (!team) return error("illegal_command_form");
  c.skip_ws();
  OnlineCoachInitRequest req;
  req.team = std::move(*team);
  if (c.peek() != '(' && !c.at_end()) {
    auto name = c.read_team_name(127, &is_coach_name_char);
    if (!name) return error("illegal_command_form");
    c.skip_ws();
    if (!is_blank_or_paren(c.peek()) || c.at_end()) return error("illegal_coachname_or_too_long_coachname");
    req.coach_name = std::move(*name);
  }
  while (!c.at_end() && c.peek() != '(') ++c.i;
  if (c.starts_with("(version")) {
    c.match_format(" ( version");
    auto v = c.read_double();
    if (!v || !c.match_format(" ) ")) return error("illegal_command_form");
    if (!is_blank_or_paren(c.peek()) && !c.at_end()) return error("illegal_client_version");
    if (!(*v >= 5.0)) return error("illegal_client_version");
    req.version = *v;
  }
  return req;
}

bool is_supported_player_version(double version) {
  return std::isfinite(version) && version >= 1.0 && version < 20.0;
}

}  // namespace fs::server
