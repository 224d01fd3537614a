#pragma once
/// @file
/// rcssserver's text game logs (.rcg, .rcg.gz; "ULG4", "ULG5", "ULG6") as the viewer's GameLog. The reading is
/// fs::rcss's (rcss/rcg_reader.h: what is read, what is skipped, the errors); this adds the viewer's view of it.
/// GameLog::skipped_lines counts the lines the viewer does not use: the parameter lines and the reader's skipped
/// ones (`(team_graphic ...)`, `(draw ...)`, ...).

#include <filesystem>
#include <string_view>

#include "fs/common/result.h"
#include "fs/viz/game_log.h"

namespace fs::viz {

class RcgParser {
 public:
  /// Parses the whole text of a log. Error messages start with "line N: ".
  static Result<GameLog> parse(std::string_view text);

  /// Parses one `(show ...)` line; exposed for tests and fuzzing.
  static Result<ShowFrame> parse_show_line(std::string_view line);
};

/// Reads and parses a .rcg or .rcg.gz file; error messages name the path.
Result<GameLog> load_rcg(const std::filesystem::path& path);

}  // namespace fs::viz
