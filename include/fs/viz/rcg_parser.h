#pragma once
/// @file
/// Reader of rcssserver's text game logs (.rcg, "ULG4", "ULG5", "ULG6"; rcssserver src/serializermonitor.cpp,
/// src/logger.cpp), as written by rcssserver 19 and by the project's fs_server.
///
/// Used lines: `(show T ...)`, `(playmode T MODE)`, `(team T L R SL SR [...])`, `(msg T BOARD "TEXT")`.
/// Skipped (counted in GameLog::skipped_lines): `(server_param ...)`, `(player_param ...)`, `(player_type ...)`,
/// `(team_graphic ...)` and other well-formed lines of unknown kind. Any malformed line is an error naming the
/// line number; nothing is guessed.

#include <filesystem>
#include <string_view>

#include "fs/common/result.h"
#include "fs/viz/game_log.h"

namespace fs::viz {

class RcgParser {
 public:
  /// Parses the whole text of a log. Error messages start with "line N: ".
  static Result<GameLog> parse(std::string_view text);

  /// Parses one `(show ...)` line body (the list already read) into `frame`; exposed for tests and fuzzing.
  static Result<ShowFrame> parse_show_line(std::string_view line);
};

/// Reads and parses a .rcg or .rcg.gz file; error messages start with the path.
Result<GameLog> load_rcg(const std::filesystem::path& path);

}  // namespace fs::viz
