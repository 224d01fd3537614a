#include "fs/rcss/hear.h"

#include "fs/rcss/object_name.h"
#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;

// Reads the message token (atom, string or list) at `v`; it must be the last element.
Status read_message(const sexp::Value& v, Hear& h) {
  if (!v.valid()) return error_at(v, "hear: missing message");
  if (v.next().valid()) return error_at(v.next(), "hear: unexpected '" + excerpt(v.next()) + "' after the message");
  h.message = std::string(v.text());
  h.form = v.is_string() ? Hear::Form::Quoted : v.is_list() ? Hear::Form::List : Hear::Form::Bare;
  return ok_status();
}

void append_message(std::string& out, const Hear& h) {
  if (!h.message) return;
  out.push_back(' ');
  if (h.form == Hear::Form::Quoted) append_quoted(out, *h.message);
  else out += *h.message;
}

}  // namespace

Result<Hear> Hear::from_sexp(const sexp::Value& list) {
  if (auto st = detail::expect_head(list, "hear"); !st) return st.error();
  Hear h;
  FS_RCSS_TRY(h.time, detail::get_int(list[1], "hear time"));
  const sexp::Value who = list[2];
  if (!who.valid()) return error_at(list, "hear: missing sender");
  if (who.is_list()) {
    ObjectName name;
    FS_RCSS_TRY(name, ObjectName::from_sexp(who));
    if (name.type != ObjectType::Player || name.close || name.team.empty() || !name.unum)
      return error_at(who, "hear: expected (p \"TEAM\" UNUM [goalie]), got '" + excerpt(who) + "'");
    h.sender = Sender::Player;
    h.team = name.team;
    h.unum = name.unum;
    h.goalie = name.goalie;
    if (auto st = read_message(who.next(), h); !st) return st.error();
    return h;
  }
  if (who.is("referee") || who.is("self") || who.is("online_coach_left") || who.is("online_coach_right") ||
      who.is("coach")) {
    h.sender = who.is("referee") ? Sender::Referee
               : who.is("self") ? Sender::Self
               : who.is("coach") ? Sender::Trainer
               : who.is("online_coach_left") ? Sender::OnlineCoachLeft
                                              : Sender::OnlineCoachRight;
    if (auto st = read_message(who.next(), h); !st) return st.error();
    return h;
  }
  auto dir = who.as_double();
  if (!dir) return error_at(who, "hear: unknown sender '" + excerpt(who) + "'");
  h.dir = *dir;
  sexp::Value v = who.next();
  if (v.is("our") || v.is("opp")) {
    h.sender = v.is("our") ? Sender::Our : Sender::Opp;
    v = v.next();
    if (v.is_atom()) {
      if (auto unum = v.as_int()) {
        h.unum = *unum;
        v = v.next();
      }
    }
    if (!v.valid()) return h;  // partial hearing: no message
    if (auto st = read_message(v, h); !st) return st.error();
    return h;
  }
  h.sender = Sender::Direction;
  if (auto st = read_message(v, h); !st) return st.error();
  return h;
}

Result<Hear> Hear::parse(std::string_view text) { return detail::parse_single<Hear>(text); }

std::string Hear::to_string() const {
  std::string out = "(hear ";
  append_int(out, time);
  out.push_back(' ');
  switch (sender) {
    case Sender::Referee: out += "referee"; break;
    case Sender::Self: out += "self"; break;
    case Sender::OnlineCoachLeft: out += "online_coach_left"; break;
    case Sender::OnlineCoachRight: out += "online_coach_right"; break;
    case Sender::Trainer: out += "coach"; break;
    case Sender::Player: {
      ObjectName n;
      n.type = ObjectType::Player;
      n.team = team;
      n.unum = unum;
      n.goalie = goalie;
      n.append_to(out);
      break;
    }
    case Sender::Our:
    case Sender::Opp:
    case Sender::Direction:
      append_number(out, dir.value_or(0.0));
      if (sender == Sender::Our) out += " our";
      if (sender == Sender::Opp) out += " opp";
      if (sender != Sender::Direction && unum) {
        out.push_back(' ');
        append_int(out, *unum);
      }
      break;
  }
  append_message(out, *this);
  out.push_back(')');
  return out;
}

}  // namespace fs::rcss
