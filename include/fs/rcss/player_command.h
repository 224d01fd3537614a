#pragma once
/// @file
/// Client->server player commands (rcssserver src/player_command_parser.ypp, src/player.cpp, src/stadium.cpp
/// for init/reconnect), one value type each, the `PlayerCommand` variant, and the datagram splitter.
///
/// Numbers are accepted in every form the server's lexer accepts (integers, decimals, exponents). Angles and
/// powers are stored as sent; clamping to the server's ranges is the simulator's job.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/types.h"

namespace fs::rcss {

namespace sexp { class Value; }

/// `(init TEAM [(version V)] [(goalie)])`; version defaults to 3 on the server when absent.
struct InitCommand {
  std::string team;
  std::optional<double> version;
  bool goalie = false;
  bool operator==(const InitCommand&) const = default;
};
/// `(reconnect TEAM UNUM)`
struct ReconnectCommand {
  std::string team;
  int unum = 0;
  bool operator==(const ReconnectCommand&) const = default;
};
struct ByeCommand { bool operator==(const ByeCommand&) const = default; };
/// `(dash POWER [DIR])`
struct DashCommand {
  double power = 0.0;
  std::optional<double> dir;  ///< deg relative to the body
  bool operator==(const DashCommand&) const = default;
};
/// `(dash (l POWER DIR) (r POWER DIR))`: the per-leg form; recognised, not simulated by the bundled server.
struct LegDashCommand {
  double left_power = 0.0, left_dir = 0.0, right_power = 0.0, right_dir = 0.0;
  bool operator==(const LegDashCommand&) const = default;
};
/// `(turn MOMENT)`, deg
struct TurnCommand {
  double moment = 0.0;
  bool operator==(const TurnCommand&) const = default;
};
/// `(turn_neck ANGLE)`, deg (relative change)
struct TurnNeckCommand {
  double angle = 0.0;
  bool operator==(const TurnNeckCommand&) const = default;
};
/// `(kick POWER DIR)`
struct KickCommand {
  double power = 0.0;
  double dir = 0.0;
  bool operator==(const KickCommand&) const = default;
};
/// `(tackle DIR [on|off])` (v12+ DIR is a direction, earlier a power); the flag requests an intentional foul.
struct TackleCommand {
  double dir = 0.0;
  std::optional<bool> foul;
  bool operator==(const TackleCommand&) const = default;
};
/// `(catch DIR)`
struct CatchCommand {
  double dir = 0.0;
  bool operator==(const CatchCommand&) const = default;
};
/// `(move X Y)` in the client's own frame
struct MoveCommand {
  double x = 0.0, y = 0.0;
  bool operator==(const MoveCommand&) const = default;
};
/// `(change_view WIDTH [QUALITY])`
struct ChangeViewCommand {
  ViewWidth width = ViewWidth::Normal;
  std::optional<ViewQuality> quality;
  bool operator==(const ChangeViewCommand&) const = default;
};
/// `(say "MSG")` or `(say MSG)`
struct SayCommand {
  std::string message;
  bool quoted = true;
  bool operator==(const SayCommand&) const = default;
};
/// `(pointto DIST DIR)` or `(pointto off)`
struct PointToCommand {
  bool off = false;
  double dist = 0.0, dir = 0.0;
  bool operator==(const PointToCommand&) const = default;
};
/// `(attentionto our|opp|l|r|TEAM UNUM)` or `(attentionto off)`
struct AttentionToCommand {
  enum class Team { Our, Opp, Left, Right, Named };
  bool off = false;
  Team team = Team::Our;
  std::string team_name;  ///< Named
  int unum = 0;
  bool operator==(const AttentionToCommand&) const = default;
};
/// `(change_focus DDIST DDIR)` (v18+)
struct ChangeFocusCommand {
  double dist = 0.0, dir = 0.0;
  bool operator==(const ChangeFocusCommand&) const = default;
};
struct ScoreCommand { bool operator==(const ScoreCommand&) const = default; };
struct SenseBodyCommand { bool operator==(const SenseBodyCommand&) const = default; };
struct SynchSeeCommand { bool operator==(const SynchSeeCommand&) const = default; };
struct GaussianSeeCommand { bool operator==(const GaussianSeeCommand&) const = default; };
struct DoneCommand { bool operator==(const DoneCommand&) const = default; };
/// `(ear (on|off [our|opp|l|r|TEAM] [partial|complete]))`
struct EarCommand {
  enum class Team { All, Our, Opp, Left, Right, Named };
  enum class Mode { Both, Partial, Complete };
  bool on = true;
  Team team = Team::All;
  std::string team_name;  ///< Named
  Mode mode = Mode::Both;
  bool operator==(const EarCommand&) const = default;
};
/// `(clang (ver MIN MAX))`
struct ClangCommand {
  int min = 0, max = 0;
  bool operator==(const ClangCommand&) const = default;
};
/// `(compression LEVEL)`, 0..9
struct CompressionCommand {
  int level = 0;
  bool operator==(const CompressionCommand&) const = default;
};

using PlayerCommand =
    std::variant<InitCommand, ReconnectCommand, ByeCommand, DashCommand, LegDashCommand, TurnCommand,
                 TurnNeckCommand, KickCommand, TackleCommand, CatchCommand, MoveCommand, ChangeViewCommand,
                 SayCommand, PointToCommand, AttentionToCommand, ChangeFocusCommand, ScoreCommand,
                 SenseBodyCommand, SynchSeeCommand, GaussianSeeCommand, DoneCommand, EarCommand, ClangCommand,
                 CompressionCommand>;

/// Reads exactly one command (one top-level list, trailing NUL allowed).
Result<PlayerCommand> parse_player_command(std::string_view text);
/// From an already-read list.
Result<PlayerCommand> player_command_from_sexp(const sexp::Value& list);
/// The command in the form rcssserver accepts (and librcsc sends).
std::string to_string(const PlayerCommand& command);
/// The command's head ("dash", "turn", ...).
std::string_view command_name(const PlayerCommand& command);
/// True for the commands that share the one-per-cycle body slot (dash, turn, kick, tackle, catch, move).
bool is_body_command(const PlayerCommand& command);

/// One top-level expression of a datagram: its source text and the parse result. An unknown or malformed
/// command is an Error here (the server answers `(error illegal_command_form)`); the others still count.
struct ParsedCommand {
  std::string_view text;
  Result<PlayerCommand> command;
};

/// Splits `datagram` (e.g. `(turn 0)(done)`, trailing NUL allowed) into its top-level lists and parses each.
/// Garbage between lists and an unbalanced tail become error entries of their own; never throws.
std::vector<ParsedCommand> parse_commands(std::string_view datagram);

/// Formats several commands into one datagram (no separators, as librcsc does).
std::string to_string(const std::vector<PlayerCommand>& commands);

}  // namespace fs::rcss
