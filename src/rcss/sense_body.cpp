#include "fs/rcss/sense_body.h"

#include <tuple>

#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;
using detail::get_int;
using detail::get_numbers;
using detail::find_sub;
using detail::sub_int;

// `(NAME N)` -> N
Result<int> int_section(const sexp::Value& s) {
  if (s.size() != 2) return error_at(s, "sense_body: expected (" + std::string(s.first().text()) + " N)");
  return get_int(s[1], s.first().text());
}

// The command counters `(NAME N)`, in the order the server sends them.
struct CountSection {
  std::string_view name;
  int SenseBody::*member;
};
constexpr CountSection kCountSections[] = {
    {"kick", &SenseBody::kick},           {"dash", &SenseBody::dash},   {"turn", &SenseBody::turn},
    {"say", &SenseBody::say},             {"turn_neck", &SenseBody::turn_neck},
    {"catch", &SenseBody::catch_count},   {"move", &SenseBody::move},
    {"change_view", &SenseBody::change_view}};

const CountSection* count_section(std::string_view name) {
  for (const CountSection& c : kCountSections)
    if (c.name == name) return &c;
  return nullptr;
}

Result<SenseBody::Focus> parse_focus(const sexp::Value& s) {
  SenseBody::Focus f;
  const sexp::Value t = find_sub(s, "target");
  if (!t.valid()) return error_at(s, "focus: missing (target ...)");
  if (t.size() == 2 && t[1].is("none")) {
    f.side = Side::Neutral;
  } else if (t.size() == 3) {
    auto side = side_from_string(t[1].is_atom() ? t[1].text() : std::string_view());
    if (!side) return error_at(t[1], "focus target: expected l or r, got '" + excerpt(t[1]) + "'");
    f.side = *side;
    FS_RCSS_TRY(f.unum, get_int(t[2], "focus target unum"));
  } else {
    return error_at(t, "focus: expected (target none) or (target SIDE UNUM)");
  }
  FS_RCSS_TRY(f.count, sub_int(s, "count"));
  return f;
}

Result<SenseBody::Collision> parse_collision(const sexp::Value& s) {
  SenseBody::Collision c;
  if (s.size() == 2 && s[1].is("none")) return c;
  for (sexp::Value v = s.first().next(); v.valid(); v = v.next()) {
    if (v.is_list() && v.size() == 1 && v.first().is("ball")) c.ball = true;
    else if (v.is_list() && v.size() == 1 && v.first().is("player")) c.player = true;
    else if (v.is_list() && v.size() == 1 && v.first().is("post")) c.post = true;
    else return error_at(v, "collision: unknown entry '" + excerpt(v) + "'");
  }
  if (!c.ball && !c.player && !c.post) return error_at(s, "collision: empty");
  return c;
}

Result<SenseBody::Foul> parse_foul(const sexp::Value& s) {
  SenseBody::Foul f;
  FS_RCSS_TRY(f.charged, sub_int(s, "charged"));
  const sexp::Value c = find_sub(s, "card");
  if (!c.valid() || c.size() != 2) return error_at(s, "foul: missing (card ...)");
  auto card = card_from_string(c[1].is_atom() ? c[1].text() : std::string_view());
  if (!card) return error_at(c[1], "foul: unknown card '" + excerpt(c[1]) + "'");
  f.card = *card;
  return f;
}

void section(std::string& out, std::string_view name, int v) {
  out += " (";
  out += name;
  out.push_back(' ');
  append_int(out, v);
  out.push_back(')');
}

}  // namespace

Result<SenseBody> SenseBody::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "sense_body"); !st) return st.error();
  SenseBody b;
  FS_RCSS_TRY(b.time, get_int(list[1], "sense_body time"));
  bool have_view = false, have_stamina = false, have_speed = false, have_head = false;
  for (sexp::Value s = list[1].next(); s.valid(); s = s.next()) {
    if (!s.is_list() || !s.first().is_atom()) return error_at(s, "sense_body: expected a (name ...) section");
    const std::string_view name = s.first().text();
    if (name == "view_mode") {
      FS_RCSS_TRY(std::tie(b.view_quality, b.view_width), detail::parse_view_mode(s, "sense_body"));
      have_view = true;
    } else if (name == "stamina") {
      if (auto st = get_numbers<double>(s, {&b.stamina, &b.effort}, &b.stamina_capacity, "stamina",
                                        "stamina: expected STAMINA EFFORT [CAPACITY]");
          !st)
        return st.error();
      have_stamina = true;
    } else if (name == "speed") {
      if (auto st = get_numbers<double>(s, {&b.speed_amount, &b.speed_dir}, nullptr, "speed", "speed: expected AMOUNT DIR");
          !st)
        return st.error();
      have_speed = true;
    } else if (name == "head_angle") {
      if (auto st = get_numbers<double>(s, {&b.head_angle}, nullptr, "head_angle", "head_angle: expected ANGLE"); !st)
        return st.error();
      have_head = true;
    } else if (const CountSection* c = count_section(name)) {
      FS_RCSS_TRY(b.*(c->member), int_section(s));
    } else if (name == "change_focus") {
      int n = 0;
      FS_RCSS_TRY(n, int_section(s));
      b.change_focus = n;
    } else if (name == "arm") {
      Arm a;
      FS_RCSS_TRY(a, detail::parse_arm<SenseBody::Arm>(s));
      b.arm = a;
    } else if (name == "focus") {
      Focus f;
      FS_RCSS_TRY(f, parse_focus(s));
      b.focus = f;
    } else if (name == "tackle") {
      Tackle t;
      FS_RCSS_TRY(t.expires, sub_int(s, "expires"));
      FS_RCSS_TRY(t.count, sub_int(s, "count"));
      b.tackle = t;
    } else if (name == "collision") {
      Collision c;
      FS_RCSS_TRY(c, parse_collision(s));
      b.collision = c;
    } else if (name == "foul") {
      Foul f;
      FS_RCSS_TRY(f, parse_foul(s));
      b.foul = f;
    } else if (name == "focus_point") {
      double d = 0, a = 0;
      if (auto st = get_numbers<double>(s, {&d, &a}, nullptr, "focus_point", "focus_point: expected DIST DIR"); !st)
        return st.error();
      b.focus_point_dist = d;
      b.focus_point_dir = a;
    }
    // Unknown sections (a newer server) are skipped on purpose.
  }
  if (!have_view || !have_stamina || !have_speed || !have_head)
    return error_at(list, "sense_body: missing view_mode, stamina, speed or head_angle");
  return b;
}

Result<SenseBody> SenseBody::parse(std::string_view text) { return detail::parse_single<SenseBody>(text); }

std::string SenseBody::to_string() const {
  std::string out;
  out.reserve(512);
  out += "(sense_body ";
  append_int(out, time);
  out += " (view_mode ";
  detail::append_view_mode(out, view_quality, view_width);
  out += ") (stamina ";
  detail::append_two(out, stamina, effort);
  detail::append_opt(out, stamina_capacity);
  out += ") (speed ";
  detail::append_two(out, speed_amount, speed_dir);
  out += ") (head_angle ";
  append_number(out, head_angle);
  out.push_back(')');
  for (const CountSection& c : kCountSections) section(out, c.name, this->*(c.member));
  if (change_focus) section(out, "change_focus", *change_focus);
  if (arm) detail::append_arm(out, *arm);
  if (focus) {
    out += " (focus (target ";
    if (focus->side == Side::Neutral) {
      out += "none";
    } else {
      out.push_back(side_char(focus->side));
      out.push_back(' ');
      append_int(out, focus->unum);
    }
    out += ") (count ";
    append_int(out, focus->count);
    out += "))";
  }
  if (tackle) {
    out += " (tackle (expires ";
    append_int(out, tackle->expires);
    out += ") (count ";
    append_int(out, tackle->count);
    out += "))";
  }
  if (collision) {
    out += " (collision";
    if (!collision->ball && !collision->player && !collision->post) out += " none";
    if (collision->ball) out += " (ball)";
    if (collision->player) out += " (player)";
    if (collision->post) out += " (post)";
    out.push_back(')');
  }
  if (foul) {
    out += " (foul (charged ";
    append_int(out, foul->charged);
    out += ") (card ";
    out += rcss::to_string(foul->card);
    out += "))";
  }
  detail::append_focus_point(out, focus_point_dist, focus_point_dir);
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss
