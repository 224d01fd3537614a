#pragma once
/// @file
/// Reader of the simulator's CSV trace (fs_sim): header
/// `cycle,time,playmode,score_l,score_r,ball_x,ball_y,l1_x,l1_y,...,l11_x,l11_y,r1_x,...,r11_y`, one row per
/// cycle, empty cells for absent players. Columns are found by name, so extra or reordered columns are fine;
/// `time`, `playmode` and the scores are optional. Frames take the game time (`time`, as the .rcg's show time
/// and the overlay's cycle) when the column exists, else `cycle` (fs_sim's step counter, stoppages included). The trace has no body directions (PlayerState::has_body =
/// false) and no goalie flag.

#include <filesystem>
#include <string_view>

#include "fs/common/result.h"
#include "fs/viz/game_log.h"

namespace fs::viz {

/// Parses a whole trace; errors start with "line N: ".
Result<GameLog> parse_trace_csv(std::string_view text);

/// Loads a game from `path`: a text .rcg (ULG4..6, gzip'd or not) or a CSV trace, told apart by content.
Result<GameLog> load_game(const std::filesystem::path& path);

}  // namespace fs::viz
