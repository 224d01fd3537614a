// Text .rcg reader (formats of rcssserver src/serializermonitor.cpp, versions 4-6).
#include "fs/sim/rcg_reader.h"

#include <charconv>
#include <fstream>
#include <sstream>

namespace fs::sim {

namespace {

/// Minimal S-expression cursor over one line: '(' ')' and atoms (quoted strings kept with quotes).
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  bool at_end() { skip(); return i_ >= s_.size(); }
  bool peek_open() { skip(); return i_ < s_.size() && s_[i_] == '('; }
  bool peek_close() { skip(); return i_ < s_.size() && s_[i_] == ')'; }
  bool open() { if (!peek_open()) return false; ++i_; return true; }
  bool close() { if (!peek_close()) return false; ++i_; return true; }
  std::string_view atom() {
    skip();
    const std::size_t b = i_;
    if (i_ < s_.size() && s_[i_] == '"') {
      ++i_;
      while (i_ < s_.size() && s_[i_] != '"') ++i_;
      if (i_ < s_.size()) ++i_;
      return s_.substr(b, i_ - b);
    }
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '(' && s_[i_] != ')' && s_[i_] != '\t') ++i_;
    return s_.substr(b, i_ - b);
  }
  bool number(double& v) {
    const std::string_view a = atom();
    if (a.empty()) return false;
    const auto r = std::from_chars(a.data(), a.data() + a.size(), v);
    return r.ec == std::errc{} && r.ptr == a.data() + a.size();
  }
  bool integer(long& v, int base = 10) {
    std::string_view a = atom();
    if (base == 16 && a.size() > 2 && a[0] == '0' && (a[1] == 'x' || a[1] == 'X')) a.remove_prefix(2);
    else if (base == 16) base = 10;  // a plain "0"
    if (a.empty()) return false;
    const auto r = std::from_chars(a.data(), a.data() + a.size(), v, base);
    return r.ec == std::errc{} && r.ptr == a.data() + a.size();
  }
  /// Skips one balanced list or atom.
  bool skip_item() {
    if (!peek_open()) return !atom().empty();
    int depth = 0;
    do {
      skip();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == '(') { ++depth; ++i_; }
      else if (s_[i_] == ')') { --depth; ++i_; }
      else atom();
    } while (depth > 0);
    return true;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

Error line_error(int line, const std::string& what) { return Error{"rcg line " + std::to_string(line) + ": " + what}; }

Result<RcgPlayer> parse_player(Cursor& c, int line) {
  RcgPlayer p;
  double d = 0;
  long n = 0;
  if (!c.open() || !c.open()) return line_error(line, "expected ((SIDE UNUM)");
  const std::string_view side = c.atom();
  if (side != "l" && side != "r") return line_error(line, "bad side '" + std::string(side) + "'");
  p.side = side == "l" ? rcss::Side::Left : rcss::Side::Right;
  if (!c.integer(n) || !c.close()) return line_error(line, "bad unum");
  p.unum = static_cast<int>(n);
  if (!c.integer(n)) return line_error(line, "bad player type");
  p.type = static_cast<int>(n);
  if (!c.integer(n, 16)) return line_error(line, "bad state");
  p.state = static_cast<std::uint32_t>(n);
  double v[6];
  for (double& x : v)
    if (!c.number(x)) return line_error(line, "bad player position/velocity/angle");
  p.pos = {v[0], v[1]};
  p.vel = {v[2], v[3]};
  p.body = v[4];
  p.neck = v[5];
  if (!c.peek_open()) {
    double px = 0, py = 0;
    if (!c.number(px) || !c.number(py)) return line_error(line, "bad pointing position");
    p.point = Vector2D{px, py};
  }
  while (c.open()) {
    const std::string_view tag = c.atom();
    if (tag == "v") {
      p.high_quality = c.atom() == "h";
      if (!c.number(p.view_angle)) return line_error(line, "bad view width");
    } else if (tag == "s") {
      if (!c.number(p.stamina) || !c.number(p.effort) || !c.number(p.recovery))
        return line_error(line, "bad stamina");
      if (!c.peek_close()) {
        if (!c.number(d)) return line_error(line, "bad capacity");
        p.capacity = d;
      }
    } else if (tag == "c") {
      while (!c.peek_close()) {
        if (!c.integer(n)) return line_error(line, "bad counter");
        p.counts.push_back(static_cast<int>(n));
      }
    } else {
      while (!c.peek_close())
        if (!c.skip_item()) return line_error(line, "unterminated player field");
    }
    if (!c.close()) return line_error(line, "expected ) after player field");
  }
  if (!c.close()) return line_error(line, "expected ) after player");
  return p;
}

Status parse_show(std::string_view text, int line, RcgShow& show) {
  Cursor c(text);
  long n = 0;
  if (!c.open() || c.atom() != "show" || !c.integer(n)) return line_error(line, "expected (show TIME");
  show.time = static_cast<int>(n);
  if (!c.open() || !c.open() || c.atom() != "b" || !c.close()) return line_error(line, "expected ((b)");
  double v[4];
  for (double& x : v)
    if (!c.number(x)) return line_error(line, "bad ball");
  show.ball_pos = {v[0], v[1]};
  show.ball_vel = {v[2], v[3]};
  if (!c.close()) return line_error(line, "expected ) after ball");
  while (c.peek_open()) {
    Result<RcgPlayer> p = parse_player(c, line);
    if (!p.ok()) return p.error();
    show.players.push_back(std::move(*p));
  }
  if (!c.close()) return line_error(line, "expected ) at end of show");
  return ok_status();
}

}  // namespace

Result<RcgLog> parse_rcg(std::string_view text) {
  RcgLog log;
  rcss::PlayMode pm = rcss::PlayMode::Null;
  int score_l = 0, score_r = 0;
  int line_no = 0;
  std::size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (first) {
      first = false;
      if (line.size() < 4 || line.substr(0, 3) != "ULG") return line_error(1, "not a text rcg log (no ULG header)");
      log.version = line[3] - '0';
      if (log.version < 4 || log.version > 6) return line_error(1, "unsupported rcg version " + std::string(line));
      continue;
    }
    Cursor c(line);
    if (!c.open()) return line_error(line_no, "expected '('");
    const std::string_view tag = c.atom();
    long n = 0;
    if (tag == "show") {
      RcgShow show;
      show.play_mode = pm;
      show.score_l = score_l;
      show.score_r = score_r;
      if (Status st = parse_show(line, line_no, show); !st.ok()) return st.error();
      log.shows.push_back(std::move(show));
    } else if (tag == "playmode") {
      if (!c.integer(n)) return line_error(line_no, "bad playmode time");
      const std::string_view name = c.atom();
      const auto m = rcss::play_mode_from_string(name);
      if (!m) return line_error(line_no, "unknown play mode '" + std::string(name) + "'");
      pm = *m;
      log.play_modes.emplace_back(static_cast<int>(n), pm);
    } else if (tag == "team") {
      long sl = 0, sr = 0;
      if (!c.integer(n)) return line_error(line_no, "bad team time");
      const std::string_view l = c.atom(), r = c.atom();
      if (!c.integer(sl) || !c.integer(sr)) return line_error(line_no, "bad score");
      log.team_l = l == "null" ? "" : std::string(l);
      log.team_r = r == "null" ? "" : std::string(r);
      score_l = static_cast<int>(sl);
      score_r = static_cast<int>(sr);
    } else if (tag == "msg") {
      long board = 0;
      if (!c.integer(n) || !c.integer(board)) return line_error(line_no, "bad msg");
      std::string_view t = c.atom();
      if (t.size() >= 2 && t.front() == '"') t = t.substr(1, t.size() - 2);
      log.messages.emplace_back(static_cast<int>(n), std::string(t));
    } else if (tag == "server_param") {
      log.server_param = std::string(line);
    } else if (tag == "player_param") {
      log.player_param = std::string(line);
    } else if (tag == "player_type") {
      log.player_types.emplace_back(line);
    } else {
      // other records (draw, team_graphic, ...) are skipped
    }
  }
  if (first) return line_error(0, "empty file");
  return log;
}

Result<RcgLog> read_rcg_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open " + path};
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.size() >= 2 && static_cast<unsigned char>(text[0]) == 0x1f && static_cast<unsigned char>(text[1]) == 0x8b)
    return Error{path + ": gzip-compressed rcg logs are not supported; gunzip it first"};
  Result<RcgLog> r = parse_rcg(text);
  if (!r.ok()) return Error{path + ": " + r.error().message};
  return r;
}

}  // namespace fs::sim
