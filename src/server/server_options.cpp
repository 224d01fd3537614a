#include "fs/server/server_options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <type_traits>

namespace fs::server {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::optional<long long> to_integer(std::string_view s) {
  long long v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || b == e) return std::nullopt;
  return v;
}

std::optional<double> to_real(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::string tmp(s);
  char* end = nullptr;
  const double v = std::strtod(tmp.c_str(), &end);
  if (end != tmp.c_str() + tmp.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Error bad_value(std::string_view name, std::string_view value, std::string_view want) {
  return Error{"bad value for " + std::string(name) + ": '" + std::string(value) + "' (expected " +
               std::string(want) + ")"};
}

// rcss::conf accepts on/true/off/false for booleans (any case) and, through its int rule, 0/1.
Status assign(bool& member, std::string_view name, std::string_view value) {
  const std::string v = lower(value);
  if (v == "on" || v == "true" || v == "1") { member = true; return ok_status(); }
  if (v == "off" || v == "false" || v == "0") { member = false; return ok_status(); }
  return bad_value(name, value, "true/false/on/off/1/0");
}
Status assign(int& member, std::string_view name, std::string_view value) {
  const auto v = to_integer(value);
  if (!v || *v < INT32_MIN || *v > INT32_MAX) return bad_value(name, value, "an integer");
  member = static_cast<int>(*v);
  return ok_status();
}
Status assign(double& member, std::string_view name, std::string_view value) {
  const auto v = to_real(value);
  if (!v) return bad_value(name, value, "a number");
  member = *v;
  return ok_status();
}
Status assign(std::string& member, std::string_view, std::string_view value) {
  member = std::string(value);
  return ok_status();
}

Result<std::uint64_t> to_seed(std::string_view name, std::string_view value) {
  const auto v = to_integer(value);
  if (!v || *v < 0) return bad_value(name, value, "a non-negative integer");
  return static_cast<std::uint64_t>(*v);
}

// Strips the quotes rcss::conf allows around string values ("..." or '...').
std::string_view unquote(std::string_view v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
    return v.substr(1, v.size() - 2);
  return v;
}

Status set_parameter(ServerOptions& opt, std::string_view name, std::string_view value) {
  if (name == "server::random_seed") {
    auto s = to_seed(name, value);
    if (!s) return s.error();
    opt.random_seed = *s;
    return ok_status();
  }
  if (name == "player::random_seed") {
    auto s = to_seed(name, value);
    if (!s) return s.error();
    opt.player_random_seed = *s;
    return ok_status();
  }
  if (name.substr(0, 8) != "server::") {
    return Error{"unknown parameter " + std::string(name) +
                 " (fs_server takes server::NAME=VALUE and player::random_seed=N)"};
  }
  const std::string_view key = name.substr(8);
  bool found = false;
  Status status = ok_status();
  opt.param.visit([&](const char* n, auto& member) {
    if (!found && key == n) {
      found = true;
      status = assign(member, name, value);
    }
  });
  if (!found) return Error{"unknown parameter " + std::string(name)};
  return status;
}

// The rcss::conf grammar on the joined command line: `[-[-]]module::name ws* '=' ws* value`.
Status parse_items(ServerOptions& opt, std::string_view line) {
  std::size_t i = 0;
  auto skip_ws = [&] { while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i; };
  while (true) {
    skip_ws();
    if (i >= line.size()) return ok_status();
    const std::size_t start = i;
    while (i < line.size() && line[i] != '=' && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::string_view name = line.substr(start, i - start);
    std::size_t dashes = 0;
    while (dashes < 2 && dashes < name.size() && name[dashes] == '-') ++dashes;
    name.remove_prefix(dashes);
    if (name.find("::") == std::string_view::npos)
      return Error{"unknown option '" + std::string(line.substr(start, i - start)) + "' (see --help)"};
    skip_ws();
    if (i >= line.size() || line[i] != '=')
      return Error{"'=' expected after " + std::string(name) + " (write " + std::string(name) + "=VALUE)"};
    ++i;
    skip_ws();
    if (i >= line.size()) return Error{"value expected after " + std::string(name) + "="};
    const std::size_t vstart = i;
    if (line[i] == '"' || line[i] == '\'') {
      const char q = line[i];
      const std::size_t close = line.find(q, i + 1);
      if (close == std::string_view::npos) return Error{"unterminated quote in the value of " + std::string(name)};
      i = close + 1;
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    }
    const std::string_view value = unquote(line.substr(vstart, i - vstart));
    if (Status s = set_parameter(opt, name, value); !s) return s;
  }
}

}  // namespace

rcss::ServerParam fs_server_default_param() {
  rcss::ServerParam p;
  p.nr_normal_halfs = 2;
  p.nr_extra_halfs = 0;
  p.penalty_shoot_outs = false;
  return p;
}

Result<ServerOptions> parse_server_options(const std::vector<std::string>& args) {
  ServerOptions opt;
  std::string joined;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--help" || a == "-h" || a == "help" || a == "-help" || a == "server::help") {
      opt.help = true;
      continue;
    }
    if (a == "--version" || a == "-v" || a == "-version") {
      opt.version = true;
      continue;
    }
    auto take_value = [&](std::string_view flag, std::string& out) -> Status {
      if (a.size() > flag.size() && a.compare(0, flag.size(), flag) == 0 && a[flag.size()] == '=') {
        out = a.substr(flag.size() + 1);
        return ok_status();
      }
      if (k + 1 >= args.size()) return Error{std::string(flag) + " needs a value"};
      out = args[++k];
      return ok_status();
    };
    if (a == "--bind" || a.rfind("--bind=", 0) == 0) {
      if (Status s = take_value("--bind", opt.bind_address); !s) return s.error();
      continue;
    }
    if (a == "--pre-kick-off-sleep" || a.rfind("--pre-kick-off-sleep=", 0) == 0) {
      std::string v;
      if (Status s = take_value("--pre-kick-off-sleep", v); !s) return s.error();
      const auto n = to_integer(v);
      if (!n || *n < 0 || *n > 10000) return bad_value("--pre-kick-off-sleep", v, "milliseconds in [0, 10000]");
      opt.pre_kick_off_sleep_ms = static_cast<int>(*n);
      continue;
    }
    if (a == "--expect-coaches" || a.rfind("--expect-coaches=", 0) == 0) {
      std::string v;
      if (Status s = take_value("--expect-coaches", v); !s) return s.error();
      const auto n = to_integer(v);
      if (!n || *n < 0 || *n > 2) return bad_value("--expect-coaches", v, "0, 1 or 2 online coaches");
      opt.expect_coaches = static_cast<int>(*n);
      continue;
    }
    if (a == "--synch-spin" || a.rfind("--synch-spin=", 0) == 0) {
      std::string v;
      if (Status s = take_value("--synch-spin", v); !s) return s.error();
      const auto n = to_integer(v);
      if (!n || *n < 0 || *n > 100000) return bad_value("--synch-spin", v, "microseconds in [0, 100000]");
      opt.synch_spin_us = static_cast<int>(*n);
      continue;
    }
    // rcss::conf quotes an argument that contains blanks before joining.
    if (!joined.empty()) joined += ' ';
    const std::size_t eq = a.find('=');
    const bool value_quoted = eq != std::string::npos && eq + 1 < a.size() && (a[eq + 1] == '"' || a[eq + 1] == '\'');
    if (a.find_first_of(" \t") != std::string::npos && eq != std::string::npos && !value_quoted) {
      joined += a.substr(0, eq + 1) + "'" + a.substr(eq + 1) + "'";
    } else {
      joined += a;
    }
  }
  if (Status s = parse_items(opt, joined); !s) return s.error();
  return opt;
}

Result<ServerOptions> parse_server_options(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse_server_options(args);
}

Status ServerOptions::validate() const {
  const rcss::ServerParam& p = param;
  auto refuse = [](std::string what) { return Status(Error{std::move(what)}); };
  auto port_ok = [](int port) { return port >= 1 && port <= 65535; };
  if (!port_ok(p.port)) return refuse("server::port=" + std::to_string(p.port) + " is not a UDP port (1..65535)");
  if (!port_ok(p.coach_port))
    return refuse("server::coach_port=" + std::to_string(p.coach_port) + " is not a UDP port (1..65535)");
  if (!port_ok(p.olcoach_port))
    return refuse("server::olcoach_port=" + std::to_string(p.olcoach_port) + " is not a UDP port (1..65535)");
  if (p.port == p.coach_port || p.port == p.olcoach_port || p.coach_port == p.olcoach_port)
    return refuse("server::port, server::coach_port and server::olcoach_port must differ");
  if (p.simulator_step <= 0 || p.sense_body_step <= 0 || p.send_step <= 0)
    return refuse("server::simulator_step, sense_body_step and send_step must be > 0 ms");
  if (p.slow_down_factor < 1) return refuse("server::slow_down_factor must be >= 1");
  if (p.half_time <= 0)
    return refuse("server::half_time=" + std::to_string(p.half_time) + ": endless games are not implemented (> 0)");
  if (p.nr_normal_halfs < 1)
    return refuse("server::nr_normal_halfs=" + std::to_string(p.nr_normal_halfs) + ": must be >= 1");
  if (p.nr_extra_halfs != 0)
    return refuse("server::nr_extra_halfs=" + std::to_string(p.nr_extra_halfs) +
                  ": extra halves are not implemented (use 0, fs_server's default; rcssserver 19's is 2)");
  if (p.penalty_shoot_outs)
    return refuse("server::penalty_shoot_outs=true: penalty shoot-outs are not implemented (fs_server's default is "
                  "false; rcssserver 19's is true)");
  if (p.keepaway) return refuse("server::keepaway=true: keepaway mode is not implemented");
  if (p.coach || p.coach_w_referee)
    return refuse("server::coach / server::coach_w_referee: offline coach (trainer) mode is not implemented");
  if (p.game_log_version != 6)
    return refuse("server::game_log_version=" + std::to_string(p.game_log_version) +
                  ": only the text log version 6 (ULG6) is written");
  if (p.game_log_compression != 0 || p.text_log_compression != 0)
    return refuse("server::game_log_compression / text_log_compression: compressed logs are not implemented (0)");
  if (!p.team_l_start.empty() || !p.team_r_start.empty())
    return refuse("server::team_l_start / team_r_start: starting teams from the server is not implemented");
  if (p.game_logging && p.game_log_fixed && p.game_log_fixed_name.empty())
    return refuse("server::game_log_fixed_name must not be empty when game_log_fixed=true");
  if (p.text_logging && p.text_log_fixed && p.text_log_fixed_name.empty())
    return refuse("server::text_log_fixed_name must not be empty when text_log_fixed=true");
  return ok_status();
}

std::string server_usage() {
  return "usage: fs_server [server::NAME=VALUE ...] [options]\n"
         "  server::NAME=VALUE     any rcssserver 19 server parameter, e.g. server::port=6000\n"
         "                         server::synch_mode=true server::auto_mode=true server::half_time=300\n"
         "                         (also -server::NAME=VALUE and server::NAME = VALUE)\n"
         "  server::random_seed=N  seed of the simulation RNG (default: from the clock)\n"
         "  player::random_seed=N  seed of the heterogeneous player types (default: from the clock)\n"
         "  --bind ADDR            local IPv4 address to listen on (default 127.0.0.1)\n"
         "  --pre-kick-off-sleep MS  synch mode: sleep per cycle while T=0 and players are missing (default 50)\n"
         "  --expect-coaches N     synch auto mode: cycle 0 also waits until N online coaches have left again\n"
         "                         or turned (eye on) (default 0)\n"
         "  --synch-spin US        synch mode: poll this long after a datagram before blocking (default 0)\n"
         "Defaults are rcssserver 19's (server::nr_normal_halfs=2), except server::nr_extra_halfs=0 and\n"
         "server::penalty_shoot_outs=false: extra halves and penalty shoot-outs are not implemented (refused).\n"
         "  -h, --help             this text\n"
         "  -v, --version          print the version\n"
         "Ports: server::port (players, monitors; 6000), server::olcoach_port (online coach; 6002),\n"
         "server::coach_port (offline coach; 6001, refused: coach mode is off).\n";
}

}  // namespace fs::server
