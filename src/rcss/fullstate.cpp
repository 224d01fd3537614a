#include "fs/rcss/fullstate.h"

#include <tuple>

#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;
using detail::get_double;
using detail::get_int;
using detail::get_numbers;

Result<FullState::Player> parse_fullstate_player(const sexp::Value& obj) {
  FullState::Player p;
  const sexp::Value name = obj.first();
  // (p SIDE UNUM [g] TYPE)
  if (name.size() != 4 && name.size() != 5) return error_at(name, "fullstate: expected (p SIDE UNUM [g] TYPE)");
  auto side = side_from_string(name[1].is_atom() ? name[1].text() : std::string_view());
  if (!side) return error_at(name[1], "fullstate: expected side l or r, got '" + excerpt(name[1]) + "'");
  p.side = *side;
  FS_RCSS_TRY(p.unum, get_int(name[2], "fullstate unum"));
  if (name.size() == 5) {
    if (!name[3].is("g")) return error_at(name[3], "fullstate: expected 'g', got '" + excerpt(name[3]) + "'");
    p.goalie = true;
  }
  FS_RCSS_TRY(p.type, get_int(name[name.size() - 1], "fullstate player type"));

  sexp::Value v = name.next();
  double x[8];
  int n = 0;
  for (; v.valid() && v.is_atom() && n < 9; v = v.next()) {
    auto d = v.as_double();
    if (!d) break;
    if (n == 8) return error_at(v, "fullstate: too many numbers in player");
    x[n++] = *d;
  }
  if (n != 6 && n != 8) return error_at(obj, "fullstate: expected X Y VX VY BODY NECK [ARMDIST ARMDIR]");
  p.x = x[0], p.y = x[1], p.vx = x[2], p.vy = x[3], p.body = x[4], p.neck = x[5];
  if (n == 8) p.arm_dist = x[6], p.arm_dir = x[7];
  bool have_stamina = false;
  for (; v.valid(); v = v.next()) {
    if (v.is_list() && v.first().is("focus_point")) {
      double d = 0, a = 0;
      if (auto st = get_numbers<double>(v, {&d, &a}, nullptr, "focus_point", "fullstate: expected (focus_point DIST DIR)");
          !st)
        return st.error();
      p.focus_point_dist = d;
      p.focus_point_dir = a;
    } else if (v.is_list() && v.first().is("stamina")) {
      if (auto st = get_numbers<double>(v, {&p.stamina, &p.effort, &p.recovery}, &p.stamina_capacity, "stamina",
                                        "fullstate: expected (stamina S E R [C])");
          !st)
        return st.error();
      have_stamina = true;
    } else if (v.is_atom() && v.text().size() == 1) {
      switch (v.text()[0]) {
        case 't': p.action = ActionFlag::Tackle; break;
        case 'k': p.action = ActionFlag::Kick; break;
        case 'f': p.action = ActionFlag::Foul; break;
        case 'y': p.card = Card::Yellow; break;
        case 'r': p.card = Card::Red; break;
        default: return error_at(v, "fullstate: unexpected '" + excerpt(v) + "'");
      }
    } else {
      return error_at(v, "fullstate: unexpected '" + excerpt(v) + "' in player");
    }
  }
  if (!have_stamina) return error_at(obj, "fullstate: player without (stamina ...)");
  return p;
}

void sp(std::string& out, double v) {
  out.push_back(' ');
  append_number(out, v);
}

}  // namespace

Result<FullState> FullState::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "fullstate"); !st) return st.error();
  FullState f;
  FS_RCSS_TRY(f.time, get_int(list[1], "fullstate time"));
  bool have_mode = false, have_ball = false;
  for (sexp::Value s = list[1].next(); s.valid(); s = s.next()) {
    if (!s.is_list() || s.size() == 0) return error_at(s, "fullstate: unexpected '" + excerpt(s) + "'");
    const sexp::Value head = s.first();
    if (head.is("pmode")) {
      if (s.size() != 2 || !s[1].is_atom()) return error_at(s, "fullstate: expected (pmode MODE)");
      f.play_mode = std::string(s[1].text());
      have_mode = true;
    } else if (head.is("vmode")) {
      FS_RCSS_TRY(std::tie(f.view_quality, f.view_width), detail::parse_view_mode(s, "fullstate"));
    } else if (head.is("count")) {
      Counts& c = f.count;
      if (auto st = get_numbers<int>(s, {&c.kick, &c.dash, &c.turn, &c.catch_count, &c.move, &c.turn_neck,
                                         &c.change_view, &c.say},
                                     &c.change_focus, "fullstate count", "fullstate: expected 8 or 9 counters");
          !st)
        return st.error();
    } else if (head.is("arm")) {
      FS_RCSS_TRY(f.arm, detail::parse_arm<Arm>(s));
    } else if (head.is("score")) {
      if (s.size() != 3) return error_at(s, "fullstate: expected (score OUR THEIR)");
      FS_RCSS_TRY(f.score_our, get_int(s[1], "score"));
      FS_RCSS_TRY(f.score_their, get_int(s[2], "score"));
    } else if (head.is_list() && head.size() == 1 && head.first().is("b")) {
      if (s.size() != 5) return error_at(s, "fullstate: expected ((b) X Y VX VY)");
      FS_RCSS_TRY(f.ball_x, get_double(s[1], "ball x"));
      FS_RCSS_TRY(f.ball_y, get_double(s[2], "ball y"));
      FS_RCSS_TRY(f.ball_vx, get_double(s[3], "ball vx"));
      FS_RCSS_TRY(f.ball_vy, get_double(s[4], "ball vy"));
      have_ball = true;
    } else if (head.is_list() && head.first().is("p")) {
      Player p;
      FS_RCSS_TRY(p, parse_fullstate_player(s));
      f.players.push_back(std::move(p));
    } else {
      return error_at(s, "fullstate: unknown section '" + excerpt(s) + "'");
    }
  }
  if (!have_mode || !have_ball) return error_at(list, "fullstate: missing (pmode ...) or ball");
  return f;
}

Result<FullState> FullState::parse(std::string_view text) { return detail::parse_single<FullState>(text); }

std::string FullState::to_string() const {
  std::string out;
  out.reserve(256 + players.size() * 160);
  out += "(fullstate ";
  append_int(out, time);
  out += " (pmode " + play_mode + ") (vmode ";
  detail::append_view_mode(out, view_quality, view_width);
  out += ") (count";
  for (int c : {count.kick, count.dash, count.turn, count.catch_count, count.move, count.turn_neck,
                count.change_view, count.say}) {
    out.push_back(' ');
    append_int(out, c);
  }
  if (count.change_focus) {
    out.push_back(' ');
    append_int(out, *count.change_focus);
  }
  out.push_back(')');
  if (arm) detail::append_arm(out, *arm);
  out += " (score ";
  detail::append_two(out, score_our, score_their);
  out += ") ((b)";
  sp(out, ball_x);
  sp(out, ball_y);
  sp(out, ball_vx);
  sp(out, ball_vy);
  out.push_back(')');
  for (const Player& p : players) {
    out += " ((p ";
    out.push_back(side_char(p.side));
    out.push_back(' ');
    append_int(out, p.unum);
    if (p.goalie) out += " g";
    out.push_back(' ');
    append_int(out, p.type);
    out.push_back(')');
    for (double v : {p.x, p.y, p.vx, p.vy, p.body, p.neck}) sp(out, v);
    if (p.arm_dist && p.arm_dir) {
      sp(out, *p.arm_dist);
      sp(out, *p.arm_dir);
    }
    detail::append_focus_point(out, p.focus_point_dist, p.focus_point_dir);
    out += " (stamina ";
    append_number(out, p.stamina);
    sp(out, p.effort);
    sp(out, p.recovery);
    if (p.stamina_capacity) sp(out, *p.stamina_capacity);
    out.push_back(')');
    switch (p.action) {
      case ActionFlag::None: break;
      case ActionFlag::Tackle: out += " t"; break;
      case ActionFlag::Kick: out += " k"; break;
      case ActionFlag::Foul: out += " f"; break;
    }
    if (p.card == Card::Red) out += " r";
    else if (p.card == Card::Yellow) out += " y";
    out.push_back(')');
  }
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss
