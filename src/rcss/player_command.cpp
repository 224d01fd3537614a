// Parsing of player commands, following rcssserver 19's grammar (src/player_command_parser.ypp) for the
// in-game commands and src/stadium.cpp for init/reconnect.
#include "fs/rcss/player_command.h"

#include "parse_util.h"

namespace fs::rcss {
namespace {

using detail::error_at;
using detail::excerpt;
using detail::get_double;
using detail::get_int;

Status arity(const sexp::Value& list, std::size_t args) {
  if (list.size() != args + 1)
    return error_at(list, std::string(list.first().text()) + ": expected " + std::to_string(args) +
                              " argument(s), got " + std::to_string(list.size() - 1));
  return ok_status();
}

#define FS_RCSS_CHECK(expr)         \
  do {                              \
    auto fs_rcss_st_ = (expr);      \
    if (!fs_rcss_st_) return fs_rcss_st_.error(); \
  } while (0)

Result<PlayerCommand> parse_player_init(const sexp::Value& list) {
  InitCommand c;
  const sexp::Value team = list[1];
  if (!team.is_atom()) return error_at(list, "init: missing team name");
  c.team = std::string(team.text());
  for (sexp::Value opt = team.next(); opt.valid(); opt = opt.next()) {
    if (opt.is_list() && opt.first().is("version") && opt.size() == 2) {
      double v = 0;
      FS_RCSS_TRY(v, get_double(opt[1], "init version"));
      c.version = v;
    } else if (opt.is_list() && opt.first().is("goalie") && opt.size() == 1) {
      c.goalie = true;
    } else {
      return error_at(opt, "init: unknown option '" + excerpt(opt) + "'");
    }
  }
  return PlayerCommand(std::move(c));
}

Result<PlayerCommand> parse_dash(const sexp::Value& list) {
  if (list.size() == 3 && list[1].is_list()) {
    // (dash (l POWER DIR) (r POWER DIR))
    LegDashCommand c;
    const sexp::Value l = list[1], r = list[2];
    if (!l.is_list() || l.size() != 3 || !l.first().is("l") || !r.is_list() || r.size() != 3 || !r.first().is("r"))
      return error_at(list, "dash: expected (dash (l POWER DIR) (r POWER DIR))");
    FS_RCSS_TRY(c.left_power, get_double(l[1], "dash left power"));
    FS_RCSS_TRY(c.left_dir, get_double(l[2], "dash left dir"));
    FS_RCSS_TRY(c.right_power, get_double(r[1], "dash right power"));
    FS_RCSS_TRY(c.right_dir, get_double(r[2], "dash right dir"));
    return PlayerCommand(c);
  }
  if (list.size() != 2 && list.size() != 3) return error_at(list, "dash: expected POWER [DIR]");
  DashCommand c;
  FS_RCSS_TRY(c.power, get_double(list[1], "dash power"));
  if (list.size() == 3) {
    double d = 0;
    FS_RCSS_TRY(d, get_double(list[2], "dash dir"));
    c.dir = d;
  }
  return PlayerCommand(c);
}

Result<AttentionToCommand::Team> team_side(const sexp::Value& v) {
  if (v.is("our")) return AttentionToCommand::Team::Our;
  if (v.is("opp")) return AttentionToCommand::Team::Opp;
  if (v.is("l")) return AttentionToCommand::Team::Left;
  if (v.is("r")) return AttentionToCommand::Team::Right;
  return AttentionToCommand::Team::Named;
}

Result<PlayerCommand> parse_attentionto(const sexp::Value& list) {
  AttentionToCommand c;
  if (list.size() == 2 && list[1].is("off")) {
    c.off = true;
    return PlayerCommand(c);
  }
  FS_RCSS_CHECK(arity(list, 2));
  if (!list[1].is_atom()) return error_at(list[1], "attentionto: expected a team");
  FS_RCSS_TRY(c.team, team_side(list[1]));
  if (c.team == AttentionToCommand::Team::Named) c.team_name = std::string(list[1].text());
  FS_RCSS_TRY(c.unum, get_int(list[2], "attentionto unum"));
  return PlayerCommand(std::move(c));
}

Result<PlayerCommand> parse_ear(const sexp::Value& list) {
  // (ear (on|off [our|opp|l|r|TEAM] [partial|complete]))
  FS_RCSS_CHECK(arity(list, 1));
  const sexp::Value spec = list[1];
  if (!spec.is_list() || spec.size() < 1 || spec.size() > 3)
    return error_at(spec, "ear: expected (on|off [TEAM] [partial|complete])");
  EarCommand c;
  if (spec.first().is("on")) c.on = true;
  else if (spec.first().is("off")) c.on = false;
  else return error_at(spec.first(), "ear: expected on or off, got '" + excerpt(spec.first()) + "'");
  sexp::Value v = spec.first().next();
  if (v.valid() && !v.is("partial") && !v.is("complete")) {
    if (!v.is_atom()) return error_at(v, "ear: expected a team");
    if (v.is("our")) c.team = EarCommand::Team::Our;
    else if (v.is("opp")) c.team = EarCommand::Team::Opp;
    else if (v.is("l")) c.team = EarCommand::Team::Left;
    else if (v.is("r")) c.team = EarCommand::Team::Right;
    else {
      c.team = EarCommand::Team::Named;
      c.team_name = std::string(v.text());
    }
    v = v.next();
  }
  if (v.valid()) {
    if (v.is("partial")) c.mode = EarCommand::Mode::Partial;
    else if (v.is("complete")) c.mode = EarCommand::Mode::Complete;
    else return error_at(v, "ear: expected partial or complete, got '" + excerpt(v) + "'");
    if (v.next().valid()) return error_at(v.next(), "ear: unexpected '" + excerpt(v.next()) + "'");
  }
  return PlayerCommand(std::move(c));
}

Result<PlayerCommand> parse_change_view(const sexp::Value& list) {
  if (list.size() != 2 && list.size() != 3) return error_at(list, "change_view: expected WIDTH [QUALITY]");
  ChangeViewCommand c;
  auto w = list[1].is_atom() ? view_width_from_string(list[1].text()) : std::nullopt;
  if (!w) return error_at(list[1], "change_view: expected narrow|normal|wide, got '" + excerpt(list[1]) + "'");
  c.width = *w;
  if (list.size() == 3) {
    auto q = list[2].is_atom() ? view_quality_from_string(list[2].text()) : std::nullopt;
    if (!q) return error_at(list[2], "change_view: expected low|high, got '" + excerpt(list[2]) + "'");
    c.quality = *q;
  }
  return PlayerCommand(c);
}

Result<PlayerCommand> parse_tackle(const sexp::Value& list) {
  if (list.size() != 2 && list.size() != 3) return error_at(list, "tackle: expected DIR [on|off]");
  TackleCommand c;
  FS_RCSS_TRY(c.dir, get_double(list[1], "tackle dir"));
  if (list.size() == 3) {
    const sexp::Value f = list[2];
    if (f.is("on") || f.is("true")) c.foul = true;
    else if (f.is("off") || f.is("false")) c.foul = false;
    else return error_at(f, "tackle: expected on|off|true|false, got '" + excerpt(f) + "'");
  }
  return PlayerCommand(c);
}

Result<PlayerCommand> parse_say(const sexp::Value& list) {
  FS_RCSS_CHECK(arity(list, 1));
  const sexp::Value m = list[1];
  if (!m.is_string() && !m.is_atom()) return error_at(m, "say: expected a message");
  return PlayerCommand(SayCommand{std::string(m.text()), m.is_string()});
}

Result<PlayerCommand> parse_pointto(const sexp::Value& list) {
  PointToCommand c;
  if (list.size() == 2 && list[1].is("off")) {
    c.off = true;
    return PlayerCommand(c);
  }
  FS_RCSS_CHECK(arity(list, 2));
  FS_RCSS_TRY(c.dist, get_double(list[1], "pointto dist"));
  FS_RCSS_TRY(c.dir, get_double(list[2], "pointto dir"));
  return PlayerCommand(c);
}

Result<PlayerCommand> parse_clang(const sexp::Value& list) {
  FS_RCSS_CHECK(arity(list, 1));
  const sexp::Value v = list[1];
  if (!v.is_list() || v.size() != 3 || !v.first().is("ver")) return error_at(v, "clang: expected (ver MIN MAX)");
  ClangCommand c;
  FS_RCSS_TRY(c.min, get_int(v[1], "clang min"));
  FS_RCSS_TRY(c.max, get_int(v[2], "clang max"));
  return PlayerCommand(c);
}

template <class T>
Result<PlayerCommand> no_args(const sexp::Value& list) {
  FS_RCSS_CHECK(arity(list, 0));
  return PlayerCommand(T{});
}

}  // namespace

Result<PlayerCommand> player_command_from_sexp(const sexp::Value& list) {
  if (!list.is_list() || list.size() == 0 || !list.first().is_atom())
    return error_at(list, "expected a (command ...) list, got '" + excerpt(list) + "'");
  const std::string_view h = list.first().text();
  if (h == "dash") return parse_dash(list);
  if (h == "turn" || h == "turn_neck" || h == "catch") {
    FS_RCSS_CHECK(arity(list, 1));
    double v = 0;
    FS_RCSS_TRY(v, get_double(list[1], h));
    if (h == "turn") return PlayerCommand(TurnCommand{v});
    if (h == "turn_neck") return PlayerCommand(TurnNeckCommand{v});
    return PlayerCommand(CatchCommand{v});
  }
  if (h == "kick" || h == "move" || h == "change_focus") {
    FS_RCSS_CHECK(arity(list, 2));
    double a = 0, b = 0;
    FS_RCSS_TRY(a, get_double(list[1], h));
    FS_RCSS_TRY(b, get_double(list[2], h));
    if (h == "kick") return PlayerCommand(KickCommand{a, b});
    if (h == "move") return PlayerCommand(MoveCommand{a, b});
    return PlayerCommand(ChangeFocusCommand{a, b});
  }
  if (h == "tackle") return parse_tackle(list);
  if (h == "done") return no_args<DoneCommand>(list);
  if (h == "say") return parse_say(list);
  if (h == "change_view") return parse_change_view(list);
  if (h == "pointto") return parse_pointto(list);
  if (h == "attentionto") return parse_attentionto(list);
  if (h == "sense_body") return no_args<SenseBodyCommand>(list);
  if (h == "score") return no_args<ScoreCommand>(list);
  if (h == "synch_see") return no_args<SynchSeeCommand>(list);
  if (h == "gaussian_see") return no_args<GaussianSeeCommand>(list);
  if (h == "bye") return no_args<ByeCommand>(list);
  if (h == "ear") return parse_ear(list);
  if (h == "clang") return parse_clang(list);
  if (h == "compression") {
    FS_RCSS_CHECK(arity(list, 1));
    int level = 0;
    FS_RCSS_TRY(level, get_int(list[1], "compression level"));
    return PlayerCommand(CompressionCommand{level});
  }
  if (h == "init") return parse_player_init(list);
  if (h == "reconnect") {
    FS_RCSS_CHECK(arity(list, 2));
    if (!list[1].is_atom()) return error_at(list[1], "reconnect: expected a team name");
    ReconnectCommand c{std::string(list[1].text()), 0};
    FS_RCSS_TRY(c.unum, get_int(list[2], "reconnect unum"));
    return PlayerCommand(std::move(c));
  }
  return error_at(list.first(), "unknown command '" + excerpt(list.first()) + "'");
}

Result<PlayerCommand> parse_player_command(std::string_view text) {
  sexp::Document doc;
  auto root = detail::single_root(doc, text);
  if (!root) return root.error();
  return player_command_from_sexp(*root);
}

}  // namespace fs::rcss
