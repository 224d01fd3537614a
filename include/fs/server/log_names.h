#pragma once
/// @file
/// rcssserver's log file names (src/logger.cpp renameLogs): while the game runs the logs are written as
/// `incomplete.rcg` / `incomplete.rcl` in their directories, and at the end they are renamed to
/// `FIXED_NAME.rcg` (game_log_fixed) or `[DATE]LEFT_GL-vs-RIGHT_GR.rcg` (DATE by log_date_format when
/// game_log_dated; a team that never connected is `null`).

#include <ctime>
#include <string>
#include <string_view>

namespace fs::server {

/// `dir` joined with `name` (dir "" or "./" -> name in the working directory).
std::string join_path(std::string_view dir, std::string_view name);

/// The final base name (without directory), e.g. `20261214043000-BenchL_1-vs-BenchR_0` + `ext`.
std::string final_log_name(bool fixed, std::string_view fixed_name, bool dated, std::string_view date_format,
                           const std::tm& start, std::string_view left, int left_score, std::string_view right,
                           int right_score, std::string_view ext);

}  // namespace fs::server
