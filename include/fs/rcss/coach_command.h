#pragma once
/// @file
/// Online-coach (port 6002) and trainer (port 6001) commands (rcssserver src/coach.cpp).

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/player_command.h"

namespace fs::rcss {

/// `(init TEAM [(version V)])` (online coach) or `(init [(version V)])` (trainer).
struct CoachInitCommand {
  std::optional<std::string> team;
  std::optional<double> version;
  bool operator==(const CoachInitCommand&) const = default;
};
/// `(eye on|off)`
struct EyeCommand {
  bool on = true;
  bool operator==(const EyeCommand&) const = default;
};
/// `(look)`
struct LookCommand { bool operator==(const LookCommand&) const = default; };
/// `(say MSG)`: a quoted string, bare atom, or a clang list such as `(freeform "...")`, kept verbatim.
struct CoachSayCommand {
  enum class Form { Bare, Quoted, List };
  std::string message;  ///< List: the full list text
  Form form = Form::Quoted;
  bool operator==(const CoachSayCommand&) const = default;
};
/// `(change_player_type UNUM TYPE)` (online coach) or `(change_player_type TEAM UNUM TYPE)` (trainer).
struct CoachChangePlayerTypeCommand {
  std::optional<std::string> team;
  int unum = 0;
  int type = 0;
  bool operator==(const CoachChangePlayerTypeCommand&) const = default;
};
/// `(team_names)`
struct TeamNamesCommand { bool operator==(const TeamNamesCommand&) const = default; };

using CoachCommand = std::variant<CoachInitCommand, EyeCommand, LookCommand, CoachSayCommand,
                                  CoachChangePlayerTypeCommand, TeamNamesCommand, DoneCommand, ByeCommand,
                                  EarCommand, ClangCommand, CompressionCommand>;

Result<CoachCommand> parse_coach_command(std::string_view text);
Result<CoachCommand> coach_command_from_sexp(const sexp::Value& list);
std::string to_string(const CoachCommand& command);

struct ParsedCoachCommand {
  std::string_view text;
  Result<CoachCommand> command;
};
/// As parse_commands, for coach datagrams.
std::vector<ParsedCoachCommand> parse_coach_commands(std::string_view datagram);

}  // namespace fs::rcss
