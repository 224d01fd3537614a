#include "fs/rcss/see.h"

#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;

// Trailing markers after the numbers: [t|k|f] [r|y].
Status read_markers(sexp::Value v, ActionFlag& action, Card& card) {
  for (; v.valid(); v = v.next()) {
    if (!v.is_atom() || v.text().size() != 1) return error_at(v, "unexpected '" + excerpt(v) + "' in object");
    switch (v.text()[0]) {
      case 't': action = ActionFlag::Tackle; break;
      case 'k': action = ActionFlag::Kick; break;
      case 'f': action = ActionFlag::Foul; break;
      case 'y': card = Card::Yellow; break;
      case 'r': card = Card::Red; break;
      default: return error_at(v, "unexpected '" + excerpt(v) + "' in object");
    }
  }
  return ok_status();
}

void append_markers(std::string& out, ActionFlag action, Card card) {
  switch (action) {
    case ActionFlag::None: break;
    case ActionFlag::Tackle: out += " t"; break;
    case ActionFlag::Kick: out += " k"; break;
    case ActionFlag::Foul: out += " f"; break;
  }
  if (card == Card::Red) out += " r";
  else if (card == Card::Yellow) out += " y";
}

// Reads up to `max` leading numbers of an object into `nums`; returns how many, and the first non-number.
int read_numbers(sexp::Value& v, double* nums, int max) {
  int n = 0;
  for (; v.valid() && v.is_atom(); v = v.next()) {
    auto d = v.as_double();
    if (!d) break;
    if (n == max) return max + 1;
    nums[n++] = *d;
  }
  return n;
}

Status parse_seen(const sexp::Value& obj, SeenObject& o) {
  if (!obj.is_list() || obj.size() < 2) return error_at(obj, "see: expected ((NAME) FIELDS...), got '" + excerpt(obj) + "'");
  if (auto st = ObjectName::read(obj.first(), o.name); !st) return st.error();
  sexp::Value v = obj.first().next();
  double x[7];
  const int n = read_numbers(v, x, 7);
  const bool player = o.name.type == ObjectType::Player;
  switch (n) {
    case 1: o.dir = x[0]; break;
    case 2: o.dist = x[0]; o.dir = x[1]; break;
    case 3:
      if (!player) return error_at(obj, "see: 3 numbers only allowed for players");
      o.dist = x[0]; o.dir = x[1]; o.point_dir = x[2];
      break;
    case 4: o.dist = x[0]; o.dir = x[1]; o.dist_chg = x[2]; o.dir_chg = x[3]; break;
    case 6:
    case 7:
      if (!player) return error_at(obj, "see: body/head directions only allowed for players");
      o.dist = x[0]; o.dir = x[1]; o.dist_chg = x[2]; o.dir_chg = x[3]; o.body_dir = x[4]; o.head_dir = x[5];
      if (n == 7) o.point_dir = x[6];
      break;
    default:
      return error_at(obj, "see: unexpected number of fields in '" + excerpt(obj) + "'");
  }
  if (v.valid()) {
    if (!player) return error_at(v, "see: unexpected '" + excerpt(v) + "' after the numbers");
    if (auto st = read_markers(v, o.action, o.card); !st) return st.error();
  }
  return ok_status();
}

void append_seen(std::string& out, const SeenObject& o) {
  out += " (";
  o.name.append_to(out);
  if (o.dist) {
    out.push_back(' ');
    append_number(out, *o.dist);
  }
  out.push_back(' ');
  append_number(out, o.dir);
  if (o.dist && o.dist_chg && o.dir_chg) {
    out.push_back(' ');
    append_number(out, *o.dist_chg);
    out.push_back(' ');
    append_number(out, *o.dir_chg);
    if (o.body_dir && o.head_dir) {
      out.push_back(' ');
      append_number(out, *o.body_dir);
      out.push_back(' ');
      append_number(out, *o.head_dir);
    }
  }
  if (o.dist) detail::append_opt(out, o.point_dir);
  append_markers(out, o.action, o.card);
  out.push_back(')');
}

Status parse_global(const sexp::Value& obj, GlobalObject& o) {
  if (!obj.is_list() || obj.size() < 3) return error_at(obj, "see_global: expected ((NAME) X Y ...), got '" + excerpt(obj) + "'");
  if (auto st = ObjectName::read(obj.first(), o.name); !st) return st.error();
  sexp::Value v = obj.first().next();
  double x[7];
  const int n = read_numbers(v, x, 7);
  const bool player = o.name.type == ObjectType::Player;
  if (n != 2 && n != 4 && !(player && (n == 6 || n == 7)))
    return error_at(obj, "see_global: unexpected number of fields in '" + excerpt(obj) + "'");
  o.x = x[0];
  o.y = x[1];
  if (n >= 4) {
    o.vx = x[2];
    o.vy = x[3];
  }
  if (n >= 6) {
    o.body = x[4];
    o.neck = x[5];
  }
  if (n == 7) o.point_dir = x[6];
  if (v.valid()) {
    if (!player) return error_at(v, "see_global: unexpected '" + excerpt(v) + "' after the numbers");
    if (auto st = read_markers(v, o.action, o.card); !st) return st.error();
  }
  return ok_status();
}

void append_global(std::string& out, const GlobalObject& o) {
  out += " (";
  o.name.append_to(out);
  out.push_back(' ');
  append_number(out, o.x);
  out.push_back(' ');
  append_number(out, o.y);
  if (o.vx && o.vy) {
    out.push_back(' ');
    append_number(out, *o.vx);
    out.push_back(' ');
    append_number(out, *o.vy);
    if (o.body && o.neck) {
      out.push_back(' ');
      append_number(out, *o.body);
      out.push_back(' ');
      append_number(out, *o.neck);
      detail::append_opt(out, o.point_dir);
    }
  }
  append_markers(out, o.action, o.card);
  out.push_back(')');
}

template <class Msg, class Obj, class ParseObj>
Result<Msg> parse_objects(const sexp::Value& list, std::string_view head, ParseObj parse_obj) {
  if (auto st = detail::expect_head(list, head); !st) return st.error();
  Msg m;
  FS_RCSS_TRY(m.time, detail::get_int(list[1], std::string(head) + " time"));
  m.objects.resize(list.size() - 2);  // filled in place: one allocation per message
  std::size_t i = 0;
  for (sexp::Value obj = list[1].next(); obj.valid(); obj = obj.next(), ++i)
    if (auto st = parse_obj(obj, m.objects[i]); !st) return st.error();
  return m;
}

}  // namespace

Result<See> See::from_sexp(const sexp::Value& list) {
  return parse_objects<See, SeenObject>(list, "see", parse_seen);
}
Result<See> See::parse(std::string_view text) { return detail::parse_single<See>(text); }

void See::append_to(std::string& out) const {
  out += "(see ";
  append_int(out, time);
  for (const SeenObject& o : objects) append_seen(out, o);
  out.push_back(')');
}
std::string See::to_string() const {
  std::string out;
  out.reserve(32 + objects.size() * 24);
  append_to(out);
  return out;
}

Result<SeeGlobal> SeeGlobal::from_sexp(const sexp::Value& list) {
  return parse_objects<SeeGlobal, GlobalObject>(list, "see_global", parse_global);
}
Result<SeeGlobal> SeeGlobal::parse(std::string_view text) { return detail::parse_single<SeeGlobal>(text); }
std::string SeeGlobal::to_string() const {
  std::string out = "(see_global ";
  append_int(out, time);
  for (const GlobalObject& o : objects) append_global(out, o);
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss
