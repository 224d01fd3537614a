// Text .rcg reader (formats of rcssserver src/serializermonitor.cpp, versions 4-6) over the rcss S-expression
// reader, one line at a time.
#include "fs/rcss/rcg_reader.h"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "fs/rcss/sexp.h"
#include "fs/rcss/types.h"

namespace fs::rcss {
namespace {

using sexp::Value;

std::string quote(std::string_view s) {
  if (s.size() > 40) s = s.substr(0, 40);
  std::string out = "'";  // (not "'" + std::string(s): GCC 12 warns a false -Wrestrict on it)
  out.append(s);
  out += '\'';
  return out;
}

std::string got(const Value& v) {
  if (v.is_list()) return "a list";
  if (v.is_string()) return "a string";
  return quote(v.text());
}

Result<double> to_number(const Value& v, std::string_view what) {
  if (!v.valid()) return Error{"expected a number for " + std::string(what) + ", got nothing"};
  if (auto d = v.as_double()) return *d;
  return Error{"expected a number for " + std::string(what) + ", got " + got(v)};
}

Result<int> to_int(const Value& v, std::string_view what) {
  if (!v.valid()) return Error{"expected an integer for " + std::string(what) + ", got nothing"};
  if (auto n = v.as_int()) return *n;
  return Error{"expected an integer for " + std::string(what) + ", got " + got(v)};
}

Result<std::uint32_t> to_state(const Value& v) {
  std::string_view s = v.is_atom() ? v.text() : std::string_view{};
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  std::uint32_t n = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), n, base);
  if (s.empty() || ec != std::errc{} || p != s.data() + s.size())
    return Error{"expected a hex state like 0x1, got " + (v.valid() ? got(v) : std::string("nothing"))};
  return n;
}

Result<Side> to_side(const Value& v) {
  if (v.is("l")) return Side::Left;
  if (v.is("r")) return Side::Right;
  return Error{"expected side l or r, got " + (v.valid() ? got(v) : std::string("nothing"))};
}

#define FS_TRY(var, expr)               \
  auto var##_r = (expr);                \
  if (!var##_r) return var##_r.error(); \
  auto var = std::move(var##_r).value()

Status parse_ball(const Value& e, RcgShow& show) {
  if (e.size() != 5) return Error{"ball: expected ((b) X Y VX VY)"};
  FS_TRY(x, to_number(e[1], "ball x"));
  FS_TRY(y, to_number(e[2], "ball y"));
  FS_TRY(vx, to_number(e[3], "ball vx"));
  FS_TRY(vy, to_number(e[4], "ball vy"));
  show.ball_pos = {x, y};
  show.ball_vel = {vx, vy};
  return ok_status();
}

/// One player field list, e.g. (v h 90), (s 8000 1 1 130600), (f l 2), (c 0 0 ...); unknown keys are passed over.
Status parse_player_field(const Value& sub, RcgPlayer& p) {
  const Value key = sub.first();
  if (!key.is_atom()) return Error{"sub-list without a key"};
  if (key.is("v")) {
    if (sub.size() != 3) return Error{"expected (v h|l WIDTH)"};
    p.high_quality = sub[1].is("h");
    FS_TRY(w, to_number(sub[2], "view width"));
    p.view_angle = w;
  } else if (key.is("s")) {
    if (sub.size() != 4 && sub.size() != 5) return Error{"expected (s STAMINA EFFORT RECOVERY [CAPACITY])"};
    FS_TRY(stamina, to_number(sub[1], "stamina"));
    FS_TRY(effort, to_number(sub[2], "effort"));
    FS_TRY(recovery, to_number(sub[3], "recovery"));
    p.stamina = stamina;
    p.effort = effort;
    p.recovery = recovery;
    if (sub.size() == 5) {
      FS_TRY(capacity, to_number(sub[4], "stamina capacity"));
      p.capacity = capacity;
    }
  } else if (key.is("f")) {
    if (sub.size() != 3) return Error{"expected (f SIDE UNUM)"};
    FS_TRY(side, to_side(sub[1]));
    FS_TRY(unum, to_int(sub[2], "focus unum"));
    p.focus = RcgPlayer::Focus{side, unum};
  } else if (key.is("c")) {
    p.counts.clear();
    for (Value c = key.next(); c.valid(); c = c.next()) {
      FS_TRY(n, to_int(c, "counter"));
      p.counts.push_back(n);
    }
  }
  // (fp ...) and keys of future versions carry nothing the readers use.
  return ok_status();
}

/// ((SIDE UNUM) TYPE STATE X Y VX VY BODY NECK [POINT_X POINT_Y] (v ...) (fp ...) (s ...) [(f ...)] (c ...)).
Result<RcgPlayer> parse_show_player(const Value& e) {
  const Value id = e.first();
  if (id.size() != 2) return Error{"player: expected (SIDE UNUM) at its start"};
  RcgPlayer p;
  FS_TRY(side, to_side(id[0]));
  FS_TRY(unum, to_int(id[1], "player unum"));
  if (unum < 1 || unum > 11) return Error{"player unum " + std::to_string(unum) + " outside 1..11"};
  p.side = side;
  p.unum = unum;
  const std::string who = std::string("player (") + side_char(side) + " " + std::to_string(unum) + "): ";
  auto wrap = [&](const Error& err) { return Error{who + err.message}; };
  Value atoms[10];
  std::size_t n = 0;
  Value v = id.next();
  for (; v.valid() && !v.is_list(); v = v.next())
    if (n++ < 10) atoms[n - 1] = v;
  if (n != 8 && n != 10)
    return Error{who + "expected TYPE STATE X Y VX VY BODY NECK [POINT_X POINT_Y], got " + std::to_string(n) +
                 " values"};
  auto type = to_int(atoms[0], "type");
  if (!type) return wrap(type.error());
  auto state = to_state(atoms[1]);
  if (!state) return wrap(state.error());
  static constexpr const char* kNames[] = {"x", "y", "vx", "vy", "body", "neck", "point x", "point y"};
  double d[8] = {};
  for (std::size_t k = 2; k < n; ++k) {
    auto x = to_number(atoms[k], kNames[k - 2]);
    if (!x) return wrap(x.error());
    d[k - 2] = *x;
  }
  p.type = *type;
  p.state = *state;
  p.pos = {d[0], d[1]};
  p.vel = {d[2], d[3]};
  p.body = d[4];
  p.neck = d[5];
  if (n == 10) p.point = Vector2D{d[6], d[7]};
  for (; v.valid(); v = v.next()) {
    if (!v.is_list()) return Error{who + "unexpected value " + got(v) + " after the sub-lists"};
    if (auto st = parse_player_field(v, p); !st) return wrap(st.error());
  }
  return p;
}

/// ULG4 carries the play mode and the teams inside the show line: (pm N) and (tm L R SL SR).
Status parse_show_state(const Value& obj, RcgShow& show, RcgLog* log) {
  const Value key = obj.first();
  if (key.is("pm")) {
    if (obj.size() != 2) return Error{"show: expected (pm MODE)"};
    FS_TRY(pm, to_int(obj[1], "pm"));
    if (pm < 0 || pm >= static_cast<int>(PlayMode::MAX)) return Error{"show: pm " + std::to_string(pm) + " unknown"};
    show.play_mode = static_cast<PlayMode>(pm);
    if (log && (log->play_modes.empty() || log->play_modes.back().second != show.play_mode))
      log->play_modes.emplace_back(show.time, show.play_mode);
    return ok_status();
  }
  if (key.is("tm")) {
    if (obj.size() < 5) return Error{"show: expected (tm LEFT RIGHT SCORE_L SCORE_R ...)"};
    RcgTeams t;
    t.time = show.time;
    t.left = obj[1].is("null") ? "" : std::string(obj[1].text());
    t.right = obj[2].is("null") ? "" : std::string(obj[2].text());
    FS_TRY(sl, to_int(obj[3], "score l"));
    FS_TRY(sr, to_int(obj[4], "score r"));
    t.score_l = show.score_l = sl;
    t.score_r = show.score_r = sr;
    if (log && (log->teams.empty() || log->teams.back().left != t.left || log->teams.back().right != t.right ||
                log->teams.back().score_l != sl || log->teams.back().score_r != sr))
      log->teams.push_back(std::move(t));
    return ok_status();
  }
  return Error{"show: unknown object " + got(key)};
}

Status parse_show(const Value& e, RcgShow& show, RcgLog* log) {
  if (e.size() < 2) return Error{"show: expected (show TIME ...)"};
  FS_TRY(t, to_int(e[1], "show time"));
  show.time = t;
  bool have_ball = false;
  for (Value obj = e[2]; obj.valid(); obj = obj.next()) {
    if (!obj.is_list() || obj.size() == 0) return Error{"show: expected an object list, got " + got(obj)};
    const Value first = obj.first();
    if (!first.is_list()) {
      if (auto st = parse_show_state(obj, show, log); !st) return st;
      continue;
    }
    if (first.size() == 1 && first.first().is("b")) {
      if (auto st = parse_ball(obj, show); !st) return st;
      have_ball = true;
      continue;
    }
    FS_TRY(p, parse_show_player(obj));
    for (const RcgPlayer& q : show.players)
      if (q.side == p.side && q.unum == p.unum)
        return Error{std::string("show: player (") + side_char(p.side) + " " + std::to_string(p.unum) +
                     ") listed twice"};
    show.players.push_back(std::move(p));
  }
  if (!have_ball) return Error{"show: no ball ((b) X Y VX VY)"};
  return ok_status();
}

/// Parses `line` (one top-level list) into `doc`.
Status parse_list(std::string_view line, sexp::Document& doc) {
  if (line.front() != '(') return Error{"expected a '(' line, got " + quote(line)};
  if (auto st = doc.parse(line); !st)
    return Error{st.error().message + " at column " + std::to_string(st.error().offset + 1)};
  if (doc.roots().size() != 1) {
    return Error{"trailing text after the closing ')' at column " + std::to_string(doc.front().next().offset() + 1)};
  }
  return ok_status();
}

/// State carried from line to line: the play mode and score in effect.
struct Carry {
  PlayMode play_mode = PlayMode::Null;
  int score_l = 0, score_r = 0;
};

/// A show, playmode, team, msg or other line.
Status parse_record(std::string_view line, sexp::Document& doc, Carry& carry, RcgLog& log) {
  if (auto st = parse_list(line, doc); !st) return st;
  const Value e = doc.front();
  const Value key = e.first();
  if (key.is("show")) {
    RcgShow show;
    show.play_mode = carry.play_mode;
    show.score_l = carry.score_l;
    show.score_r = carry.score_r;
    if (auto st = parse_show(e, show, &log); !st) return st;
    carry = {show.play_mode, show.score_l, show.score_r};
    log.shows.push_back(std::move(show));
  } else if (key.is("playmode")) {
    if (e.size() != 3 || !e[2].is_atom()) return Error{"playmode: expected (playmode TIME MODE)"};
    FS_TRY(t, to_int(e[1], "playmode time"));
    const auto m = play_mode_from_string(e[2].text());
    if (!m) return Error{"playmode: unknown play mode " + quote(e[2].text())};
    carry.play_mode = *m;
    log.play_modes.emplace_back(t, *m);
  } else if (key.is("team")) {
    if (e.size() != 6 && e.size() != 10)
      return Error{"team: expected (team TIME LEFT RIGHT SCORE_L SCORE_R [4 penalty counts])"};
    RcgTeams tm;
    FS_TRY(t, to_int(e[1], "team time"));
    FS_TRY(sl, to_int(e[4], "left score"));
    FS_TRY(sr, to_int(e[5], "right score"));
    tm.time = t;
    tm.left = e[2].is("null") ? "" : std::string(e[2].text());
    tm.right = e[3].is("null") ? "" : std::string(e[3].text());
    tm.score_l = carry.score_l = sl;
    tm.score_r = carry.score_r = sr;
    log.teams.push_back(std::move(tm));
  } else if (key.is("msg")) {
    if (e.size() != 4 || e[3].is_list()) return Error{"msg: expected (msg TIME BOARD \"TEXT\")"};
    FS_TRY(t, to_int(e[1], "msg time"));
    FS_TRY(board, to_int(e[2], "msg board"));
    log.messages.push_back({t, board, std::string(e[3].text())});
  } else if (!key.is_atom()) {
    return Error{"line does not start with a keyword"};
  } else {
    ++log.skipped_lines;  // draw, and kinds of future versions
  }
  return ok_status();
}

Status parse_line(std::string_view line, sexp::Document& doc, Carry& carry, RcgLog& log) {
  // Parameter lines are long and used verbatim; team_graphic lines are long and unused: no tree for them.
  auto starts = [&](std::string_view p) { return line.substr(0, p.size()) == p; };
  if (starts("(server_param ")) {
    log.server_param = std::string(line);
  } else if (starts("(player_param ")) {
    log.player_param = std::string(line);
  } else if (starts("(player_type ")) {
    log.player_types.emplace_back(line);
  } else if (starts("(team_graphic ")) {
    ++log.skipped_lines;
  } else {
    return parse_record(line, doc, carry, log);
  }
  return ok_status();
}

#undef FS_TRY

/// The ULG header line: its version, or an error.
Result<int> parse_header(std::string_view line) {
  if (line == "ULG4" || line == "ULG5" || line == "ULG6") return line[3] - '0';
  if (line.size() >= 4 && line.substr(0, 3) == "ULG") {
    if (static_cast<unsigned char>(line[3]) < 32)
      return Error{"binary .rcg (ULG version " + std::to_string(int(line[3])) +
                   ") is not supported; use a text log (game_log_version 4..6)"};
    return Error{"unsupported game log header " + quote(line) + " (expected ULG4, ULG5 or ULG6)"};
  }
  return Error{"not a text game log: expected the header ULG5 or ULG6, got " + quote(line)};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

}  // namespace

Result<RcgLog> parse_rcg(std::string_view text) {
  RcgLog log;
  sexp::Document doc;
  Carry carry;
  std::size_t pos = 0;
  long line_no = 0;
  bool header_seen = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    auto where = [&](const Error& e) { return Error{"line " + std::to_string(line_no) + ": " + e.message}; };
    if (!header_seen) {
      auto v = parse_header(line);
      if (!v) return where(v.error());
      log.version = *v;
      header_seen = true;
      continue;
    }
    if (auto st = parse_line(line, doc, carry, log); !st) return where(st.error());
  }
  if (!header_seen) return Error{"empty game log: no ULG header"};
  if (!log.teams.empty()) {
    log.team_l = log.teams.back().left;
    log.team_r = log.teams.back().right;
  }
  return log;
}

Result<RcgShow> parse_rcg_show(std::string_view line) {
  line = trim(line);
  sexp::Document doc;
  if (line.empty()) return Error{"empty show line"};
  if (auto st = parse_list(line, doc); !st) return st.error();
  if (!doc.front().first().is("show")) return Error{"not a show line"};
  RcgShow show;
  if (auto st = parse_show(doc.front(), show, nullptr); !st) return st.error();
  return show;
}

Result<std::string> read_maybe_gzipped(const std::string& path) {
  // gzread reads plain files transparently, so one code path serves .rcg and .rcg.gz.
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) return Error{"cannot open '" + path + "': " + std::strerror(errno)};
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(in, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  // A truncated stream ends reads with Z_BUF_ERROR ("unexpected end of file"), not with n < 0.
  int code = Z_OK;
  const char* what = gzerror(in, &code);
  const std::string message = n < 0 || (code != Z_OK && code != Z_STREAM_END) ? std::string(what ? what : "error") : "";
  gzclose(in);
  if (!message.empty()) return Error{"cannot read '" + path + "': " + message};
  return text;
}

Result<RcgLog> read_rcg_file(const std::string& path) {
  auto text = read_maybe_gzipped(path);
  if (!text) return text.error();
  auto log = parse_rcg(*text);
  if (!log) return Error{path + ": " + log.error().message};
  return log;
}

}  // namespace fs::rcss
