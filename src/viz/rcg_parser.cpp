#include "fs/viz/rcg_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "fs/viz/file_io.h"
#include "fs/viz/sexpr.h"

namespace fs::viz {
namespace {

std::string quote(std::string_view s) {
  if (s.size() > 40) s = s.substr(0, 40);
  std::string out(1, '\'');
  out.append(s.data(), s.size());
  out.push_back('\'');
  return out;
}

Result<double> to_number(const SExpr& e, std::string_view what) {
  if (e.is_list || e.quoted) return Error{"expected a number for " + std::string(what) + ", got a list"};
  double v = 0.0;
  const char* b = e.atom.data();
  const char* end = b + e.atom.size();
  if (b != end && *b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, end, v);
  if (ec != std::errc{} || p != end || !std::isfinite(v))
    return Error{"expected a number for " + std::string(what) + ", got " + quote(e.atom)};
  return v;
}

Result<int> to_int(const SExpr& e, std::string_view what) {
  if (e.is_list || e.quoted) return Error{"expected an integer for " + std::string(what) + ", got a list"};
  int v = 0;
  const auto [p, ec] = std::from_chars(e.atom.data(), e.atom.data() + e.atom.size(), v);
  if (ec != std::errc{} || p != e.atom.data() + e.atom.size())
    return Error{"expected an integer for " + std::string(what) + ", got " + quote(e.atom)};
  return v;
}

Result<std::uint32_t> to_state(const SExpr& e) {
  if (e.is_list) return Error{"expected a hex state, got a list"};
  std::string_view s = e.atom;
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  std::uint32_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (s.empty() || ec != std::errc{} || p != s.data() + s.size())
    return Error{"expected a hex state like 0x1, got " + quote(e.atom)};
  return v;
}

Result<char> to_side(const SExpr& e) {
  if (!e.is_list && (e.atom == "l" || e.atom == "r")) return e.atom[0];
  return Error{"expected side l or r, got " + (e.is_list ? std::string("a list") : quote(e.atom))};
}

#define FS_TRY(var, expr)                          \
  auto var##_r = (expr);                           \
  if (!var##_r) return var##_r.error();            \
  auto var = std::move(var##_r).value()

Result<BallState> parse_ball(const SExpr& e) {
  if (e.items.size() != 5) return Error{"ball: expected ((b) X Y VX VY)"};
  BallState b;
  FS_TRY(x, to_number(e.items[1], "ball x"));
  FS_TRY(y, to_number(e.items[2], "ball y"));
  FS_TRY(vx, to_number(e.items[3], "ball vx"));
  FS_TRY(vy, to_number(e.items[4], "ball vy"));
  b.pos = {x, y};
  b.vel = {vx, vy};
  return b;
}

Result<PlayerState> parse_player(const SExpr& e) {
  const SExpr& id = e.items[0];
  if (id.items.size() != 2) return Error{"player: expected (SIDE UNUM) at its start"};
  PlayerState p;
  FS_TRY(side, to_side(id.items[0]));
  FS_TRY(unum, to_int(id.items[1], "player unum"));
  if (unum < 1 || unum > 11) return Error{"player unum " + std::to_string(unum) + " outside 1..11"};
  p.side = side;
  p.unum = unum;
  const std::string who = std::string("player (") + side + " " + std::to_string(unum) + "): ";
  std::vector<const SExpr*> atoms;
  std::size_t i = 1;
  for (; i < e.items.size() && !e.items[i].is_list; ++i) atoms.push_back(&e.items[i]);
  if (atoms.size() != 8 && atoms.size() != 10)
    return Error{who + "expected TYPE STATE X Y VX VY BODY NECK [POINT_DIST POINT_DIR], got " +
                 std::to_string(atoms.size()) + " values"};
  auto wrap = [&](const Error& err) { return Error{who + err.message}; };
  auto type = to_int(*atoms[0], "type");
  if (!type) return wrap(type.error());
  auto state = to_state(*atoms[1]);
  if (!state) return wrap(state.error());
  static constexpr const char* kNames[] = {"x", "y", "vx", "vy", "body", "neck", "point dist", "point dir"};
  double v[8] = {};
  for (std::size_t k = 2; k < atoms.size(); ++k) {
    auto n = to_number(*atoms[k], kNames[k - 2]);
    if (!n) return wrap(n.error());
    v[k - 2] = *n;
  }
  p.type = *type;
  p.state = *state;
  p.pos = {v[0], v[1]};
  p.vel = {v[2], v[3]};
  p.body_deg = v[4];
  p.neck_deg = v[5];
  if (atoms.size() == 10) {
    p.point_dist = v[6];
    p.point_dir_deg = v[7];
  }
  for (; i < e.items.size(); ++i) {
    const SExpr& sub = e.items[i];
    if (!sub.is_list) return Error{who + "unexpected value " + quote(sub.atom) + " after the sub-lists"};
    const std::string_view key = sub.head();
    if (key == "v") {
      if (sub.items.size() != 3) return Error{who + "expected (v h|l WIDTH)"};
      p.view_high = sub.items[1].atom == "h";
      auto w = to_number(sub.items[2], "view width");
      if (!w) return wrap(w.error());
      p.view_width_deg = *w;
    } else if (key == "s") {
      if (sub.items.size() < 2) return Error{who + "expected (s STAMINA ...)"};
      auto s = to_number(sub.items[1], "stamina");
      if (!s) return wrap(s.error());
      p.stamina = *s;
    } else if (key == "f") {
      if (sub.items.size() != 3) return Error{who + "expected (f SIDE UNUM)"};
      auto fs = to_side(sub.items[1]);
      if (!fs) return wrap(fs.error());
      auto fu = to_int(sub.items[2], "focus unum");
      if (!fu) return wrap(fu.error());
      p.focus_side = *fs;
      p.focus_unum = *fu;
    } else if (key.empty()) {
      return Error{who + "sub-list without a key"};
    }
    // (fp ...), (c ...) and keys of future versions carry nothing the viewer draws.
  }
  return p;
}

Result<ShowFrame> parse_show(const SExpr& e, GameLog* log) {
  if (e.items.size() < 2) return Error{"show: expected (show TIME ...)"};
  ShowFrame f;
  FS_TRY(t, to_int(e.items[1], "show time"));
  f.cycle = t;
  bool have_ball = false;
  for (std::size_t i = 2; i < e.items.size(); ++i) {
    const SExpr& obj = e.items[i];
    if (!obj.is_list || obj.items.empty()) return Error{"show: expected an object list, got " + quote(obj.atom)};
    const SExpr& first = obj.items[0];
    if (first.is_list) {
      if (first.items.size() == 1 && !first.items[0].is_list && first.items[0].atom == "b") {
        FS_TRY(b, parse_ball(obj));
        f.ball = b;
        have_ball = true;
        continue;
      }
      FS_TRY(p, parse_player(obj));
      if (f.find(p.side, p.unum) != nullptr)
        return Error{std::string("show: player (") + p.side + " " + std::to_string(p.unum) + ") listed twice"};
      f.players.push_back(p);
      continue;
    }
    // Version 4 logs carry the play mode and teams inside the show line.
    if (first.atom == "pm" && log != nullptr && obj.items.size() == 2) {
      FS_TRY(pm, to_int(obj.items[1], "pm"));
      static constexpr const char* kModes[] = {"", "before_kick_off", "time_over", "play_on", "kick_off_l",
                                               "kick_off_r", "kick_in_l", "kick_in_r", "free_kick_l",
                                               "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l",
                                               "goal_kick_r", "goal_l", "goal_r", "drop_ball", "offside_l",
                                               "offside_r"};
      const std::string mode = pm >= 0 && pm < 19 ? kModes[pm] : "mode_" + std::to_string(pm);
      if (log->playmodes.empty() || log->playmodes.back().mode != mode) log->playmodes.push_back({t, mode});
    } else if (first.atom == "tm" && log != nullptr && obj.items.size() >= 5) {
      TeamChange tc;
      tc.cycle = t;
      tc.left = std::string(obj.items[1].atom);
      tc.right = std::string(obj.items[2].atom);
      FS_TRY(sl, to_int(obj.items[3], "score l"));
      FS_TRY(sr, to_int(obj.items[4], "score r"));
      tc.score_l = sl;
      tc.score_r = sr;
      const auto& b = log->teams;
      if (b.empty() || b.back().left != tc.left || b.back().right != tc.right || b.back().score_l != sl ||
          b.back().score_r != sr)
        log->teams.push_back(tc);
    } else if (first.atom != "pm" && first.atom != "tm") {
      return Error{"show: unknown object " + quote(first.atom)};
    }
  }
  if (!have_ball) return Error{"show: no ball ((b) X Y VX VY)"};
  return f;
}

Status parse_line(std::string_view line, GameLog& log) {
  // Parameter lines are long and carry nothing the viewer needs: skip them without building a tree.
  for (std::string_view skip : {"(server_param ", "(player_param ", "(player_type ", "(team_graphic "}) {
    if (line.substr(0, skip.size()) == skip) {
      ++log.skipped_lines;
      return ok_status();
    }
  }
  auto tree = parse_sexpr(line);
  if (!tree) return Error{tree.error().message + " at column " + std::to_string(tree.error().offset + 1)};
  const SExpr& e = *tree;
  if (!e.is_list) return Error{"expected a '(' line, got " + quote(line)};
  const std::string_view key = e.head();
  if (key == "show") {
    FS_TRY(f, parse_show(e, &log));
    log.frames.push_back(std::move(f));
  } else if (key == "playmode") {
    if (e.items.size() != 3 || e.items[2].is_list) return Error{"playmode: expected (playmode TIME MODE)"};
    FS_TRY(t, to_int(e.items[1], "playmode time"));
    log.playmodes.push_back({t, std::string(e.items[2].atom)});
  } else if (key == "team") {
    if (e.items.size() != 6 && e.items.size() != 10)
      return Error{"team: expected (team TIME LEFT RIGHT SCORE_L SCORE_R [4 penalty counts])"};
    TeamChange tc;
    FS_TRY(t, to_int(e.items[1], "team time"));
    FS_TRY(sl, to_int(e.items[4], "left score"));
    FS_TRY(sr, to_int(e.items[5], "right score"));
    tc.cycle = t;
    tc.left = std::string(e.items[2].atom);
    tc.right = std::string(e.items[3].atom);
    tc.score_l = sl;
    tc.score_r = sr;
    log.teams.push_back(tc);
  } else if (key == "msg") {
    if (e.items.size() != 4) return Error{"msg: expected (msg TIME BOARD \"TEXT\")"};
    FS_TRY(t, to_int(e.items[1], "msg time"));
    FS_TRY(board, to_int(e.items[2], "msg board"));
    log.messages.push_back({t, board, std::string(e.items[3].atom)});
  } else if (key.empty()) {
    return Error{"line does not start with a keyword"};
  } else {
    ++log.skipped_lines;
  }
  return ok_status();
}

#undef FS_TRY

}  // namespace

Result<GameLog> RcgParser::parse(std::string_view text) {
  GameLog log;
  std::size_t pos = 0;
  long line_no = 0;
  bool header_seen = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (!header_seen) {
      if (line.size() >= 4 && line.substr(0, 3) == "ULG") {
        if (line == "ULG4" || line == "ULG5" || line == "ULG6") {
          log.version = line[3] - '0';
          header_seen = true;
          continue;
        }
        if (line.size() >= 4 && static_cast<unsigned char>(line[3]) < 32)
          return Error{where + "binary .rcg (ULG version " + std::to_string(int(line[3])) +
                       ") is not supported; use a text log (game_log_version 4..6)"};
        return Error{where + "unsupported game log header " + quote(line) + " (expected ULG4, ULG5 or ULG6)"};
      }
      return Error{where + "not a text game log: expected the header ULG5 or ULG6, got " + quote(line)};
    }
    auto st = parse_line(line, log);
    if (!st) return Error{where + st.error().message};
  }
  if (!header_seen) return Error{"empty game log: no ULG header"};
  return log;
}

Result<ShowFrame> RcgParser::parse_show_line(std::string_view line) {
  auto tree = parse_sexpr(line);
  if (!tree) return tree.error();
  if (tree->head() != "show") return Error{"not a show line"};
  return parse_show(*tree, nullptr);
}

Result<GameLog> load_rcg(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  auto log = RcgParser::parse(*text);
  if (!log) return Error{path.string() + ": " + log.error().message};
  return log;
}

}  // namespace fs::viz
