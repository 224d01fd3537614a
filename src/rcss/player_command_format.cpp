// Formatting of player commands and the datagram splitter.
#include <type_traits>

#include "fs/common/overloaded.h"
#include "fs/rcss/player_command.h"
#include "fs/rcss/sexp.h"
#include "fs/rcss/wire_format.h"
#include "datagram_split.h"
#include "parse_util.h"

namespace fs::rcss {
namespace {

void num(std::string& out, double v) {
  out.push_back(' ');
  append_number(out, v);
}

std::string_view team_word(AttentionToCommand::Team t, const std::string& name) {
  switch (t) {
    case AttentionToCommand::Team::Our: return "our";
    case AttentionToCommand::Team::Opp: return "opp";
    case AttentionToCommand::Team::Left: return "l";
    case AttentionToCommand::Team::Right: return "r";
    case AttentionToCommand::Team::Named: return name;
  }
  return "our";
}

void append_command(std::string& out, const PlayerCommand& command) {
  out.push_back('(');
  out += command_name(command);
  std::visit(Overloaded{
                 [&](const InitCommand& c) {
                   out.push_back(' ');
                   out += c.team;
                   if (c.version) {
                     out += " (version";
                     num(out, *c.version);
                     out.push_back(')');
                   }
                   if (c.goalie) out += " (goalie)";
                 },
                 [&](const ReconnectCommand& c) {
                   out.push_back(' ');
                   out += c.team;
                   out.push_back(' ');
                   append_int(out, c.unum);
                 },
                 [&](const DashCommand& c) {
                   num(out, c.power);
                   if (c.dir) num(out, *c.dir);
                 },
                 [&](const LegDashCommand& c) {
                   out += " (l";
                   num(out, c.left_power);
                   num(out, c.left_dir);
                   out += ") (r";
                   num(out, c.right_power);
                   num(out, c.right_dir);
                   out.push_back(')');
                 },
                 [&](const TurnCommand& c) { num(out, c.moment); },
                 [&](const TurnNeckCommand& c) { num(out, c.angle); },
                 [&](const KickCommand& c) {
                   num(out, c.power);
                   num(out, c.dir);
                 },
                 [&](const TackleCommand& c) {
                   num(out, c.dir);
                   if (c.foul) out += *c.foul ? " on" : " off";
                 },
                 [&](const CatchCommand& c) { num(out, c.dir); },
                 [&](const MoveCommand& c) {
                   num(out, c.x);
                   num(out, c.y);
                 },
                 [&](const ChangeViewCommand& c) {
                   out.push_back(' ');
                   out += to_string(c.width);
                   if (c.quality) {
                     out.push_back(' ');
                     out += to_string(*c.quality);
                   }
                 },
                 [&](const SayCommand& c) {
                   out.push_back(' ');
                   if (c.quoted) append_quoted(out, c.message);
                   else out += c.message;
                 },
                 [&](const PointToCommand& c) {
                   if (c.off) {
                     out += " off";
                   } else {
                     num(out, c.dist);
                     num(out, c.dir);
                   }
                 },
                 [&](const AttentionToCommand& c) {
                   if (c.off) {
                     out += " off";
                     return;
                   }
                   out.push_back(' ');
                   out += team_word(c.team, c.team_name);
                   out.push_back(' ');
                   append_int(out, c.unum);
                 },
                 [&](const ChangeFocusCommand& c) {
                   num(out, c.dist);
                   num(out, c.dir);
                 },
                 [&](const EarCommand& c) {
                   out += c.on ? " (on" : " (off";
                   switch (c.team) {
                     case EarCommand::Team::All: break;
                     case EarCommand::Team::Our: out += " our"; break;
                     case EarCommand::Team::Opp: out += " opp"; break;
                     case EarCommand::Team::Left: out += " l"; break;
                     case EarCommand::Team::Right: out += " r"; break;
                     case EarCommand::Team::Named: out += " " + c.team_name; break;
                   }
                   if (c.mode == EarCommand::Mode::Partial) out += " partial";
                   if (c.mode == EarCommand::Mode::Complete) out += " complete";
                   out.push_back(')');
                 },
                 [&](const ClangCommand& c) {
                   out += " (ver ";
                   append_int(out, c.min);
                   out.push_back(' ');
                   append_int(out, c.max);
                   out.push_back(')');
                 },
                 [&](const CompressionCommand& c) {
                   out.push_back(' ');
                   append_int(out, c.level);
                 },
                 [&](const auto&) {},  // commands without arguments
             },
             command);
  out.push_back(')');
}

}  // namespace

std::string_view command_name(const PlayerCommand& command) {
  static constexpr std::string_view kNames[] = {
      "init",    "reconnect",   "bye",        "dash",        "dash",         "turn",
      "turn_neck", "kick",      "tackle",     "catch",       "move",         "change_view",
      "say",     "pointto",     "attentionto", "change_focus", "score",       "sense_body",
      "synch_see", "gaussian_see", "done",    "ear",         "clang",        "compression"};
  static_assert(std::size(kNames) == std::variant_size_v<PlayerCommand>);
  return kNames[command.index()];
}

bool is_body_command(const PlayerCommand& c) {
  return std::holds_alternative<DashCommand>(c) || std::holds_alternative<LegDashCommand>(c) ||
         std::holds_alternative<TurnCommand>(c) || std::holds_alternative<KickCommand>(c) ||
         std::holds_alternative<TackleCommand>(c) || std::holds_alternative<CatchCommand>(c) ||
         std::holds_alternative<MoveCommand>(c);
}

std::string to_string(const PlayerCommand& command) {
  std::string out;
  append_command(out, command);
  return out;
}

std::string to_string(const std::vector<PlayerCommand>& commands) {
  std::string out;
  for (const auto& c : commands) append_command(out, c);
  return out;
}

std::vector<ParsedCommand> parse_commands(std::string_view datagram) {
  return detail::parse_each_command<ParsedCommand>(
      datagram, [](const sexp::Value& v) { return player_command_from_sexp(v); });
}

}  // namespace fs::rcss
