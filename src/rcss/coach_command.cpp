#include "fs/rcss/coach_command.h"

#include "datagram_split.h"
#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;

Result<CoachCommand> parse_coach_init(const sexp::Value& list) {
  CoachInitCommand c;
  sexp::Value v = list.first().next();
  if (v.is_atom()) {
    c.team = std::string(v.text());
    v = v.next();
  }
  for (; v.valid(); v = v.next()) {
    if (!v.is_list() || v.size() != 2 || !v.first().is("version"))
      return error_at(v, "init: unknown option '" + excerpt(v) + "'");
    double ver = 0;
    FS_RCSS_TRY(ver, detail::get_double(v[1], "init version"));
    c.version = ver;
  }
  return CoachCommand(std::move(c));
}

}  // namespace

Result<CoachCommand> coach_command_from_sexp(const sexp::Value& list) {
  if (!list.is_list() || list.size() == 0 || !list.first().is_atom())
    return error_at(list, "expected a (command ...) list, got '" + excerpt(list) + "'");
  const std::string_view h = list.first().text();
  const std::size_t args = list.size() - 1;
  if (h == "init") return parse_coach_init(list);
  if (h == "eye") {
    if (args == 1 && list[1].is("on")) return CoachCommand(EyeCommand{true});
    if (args == 1 && list[1].is("off")) return CoachCommand(EyeCommand{false});
    return error_at(list, "eye: expected on or off");
  }
  if (h == "look" && args == 0) return CoachCommand(LookCommand{});
  if (h == "team_names" && args == 0) return CoachCommand(TeamNamesCommand{});
  if (h == "done" && args == 0) return CoachCommand(DoneCommand{});
  if (h == "bye" && args == 0) return CoachCommand(ByeCommand{});
  if (h == "say") {
    if (args != 1) return error_at(list, "say: expected one message");
    const sexp::Value m = list[1];
    CoachSayCommand c{std::string(m.text()), m.is_string()  ? CoachSayCommand::Form::Quoted
                                             : m.is_list() ? CoachSayCommand::Form::List
                                                           : CoachSayCommand::Form::Bare};
    return CoachCommand(std::move(c));
  }
  if (h == "change_player_type") {
    CoachChangePlayerTypeCommand c;
    sexp::Value v = list[1];
    if (args == 3) {
      if (!v.is_atom()) return error_at(v, "change_player_type: expected a team name");
      c.team = std::string(v.text());
      v = v.next();
    } else if (args != 2) {
      return error_at(list, "change_player_type: expected [TEAM] UNUM TYPE");
    }
    FS_RCSS_TRY(c.unum, detail::get_int(v, "change_player_type unum"));
    FS_RCSS_TRY(c.type, detail::get_int(v.next(), "change_player_type type"));
    return CoachCommand(std::move(c));
  }
  if (h == "ear" || h == "clang" || h == "compression") {
    auto p = player_command_from_sexp(list);
    if (!p) return p.error();
    if (auto* e = std::get_if<EarCommand>(&*p)) return CoachCommand(*e);
    if (auto* c = std::get_if<ClangCommand>(&*p)) return CoachCommand(*c);
    return CoachCommand(std::get<CompressionCommand>(*p));
  }
  if (h == "look" || h == "team_names" || h == "done" || h == "bye")
    return error_at(list, std::string(h) + ": takes no arguments");
  return error_at(list.first(), "unknown coach command '" + excerpt(list.first()) + "'");
}

Result<CoachCommand> parse_coach_command(std::string_view text) {
  sexp::Document doc;
  auto root = detail::single_root(doc, text);
  if (!root) return root.error();
  return coach_command_from_sexp(*root);
}

std::string to_string(const CoachCommand& command) {
  std::string out;
  if (auto* c = std::get_if<CoachInitCommand>(&command)) {
    out = "(init";
    if (c->team) out += " " + *c->team;
    if (c->version) {
      out += " (version ";
      append_number(out, *c->version);
      out.push_back(')');
    }
    out.push_back(')');
  } else if (auto* e = std::get_if<EyeCommand>(&command)) {
    out = e->on ? "(eye on)" : "(eye off)";
  } else if (std::holds_alternative<LookCommand>(command)) {
    out = "(look)";
  } else if (std::holds_alternative<TeamNamesCommand>(command)) {
    out = "(team_names)";
  } else if (std::holds_alternative<DoneCommand>(command)) {
    out = "(done)";
  } else if (std::holds_alternative<ByeCommand>(command)) {
    out = "(bye)";
  } else if (auto* s = std::get_if<CoachSayCommand>(&command)) {
    out = "(say ";
    if (s->form == CoachSayCommand::Form::Quoted) append_quoted(out, s->message);
    else out += s->message;
    out.push_back(')');
  } else if (auto* t = std::get_if<CoachChangePlayerTypeCommand>(&command)) {
    out = "(change_player_type ";
    if (t->team) out += *t->team + " ";
    append_int(out, t->unum);
    out.push_back(' ');
    append_int(out, t->type);
    out.push_back(')');
  } else if (auto* ear = std::get_if<EarCommand>(&command)) {
    out = to_string(PlayerCommand(*ear));
  } else if (auto* cl = std::get_if<ClangCommand>(&command)) {
    out = to_string(PlayerCommand(*cl));
  } else if (auto* co = std::get_if<CompressionCommand>(&command)) {
    out = to_string(PlayerCommand(*co));
  }
  return out;
}

std::vector<ParsedCoachCommand> parse_coach_commands(std::string_view datagram) {
  return detail::parse_each_command<ParsedCoachCommand>(
      datagram, [](const sexp::Value& v) { return coach_command_from_sexp(v); });
}

}  // namespace fs::rcss
