#pragma once
/// @file
/// Reader for text `.rcg` game logs, versions 4-6 (`ULG4`..`ULG6`), as written by rcssserver 19 and by
/// fs::sim::RcgWriter: keeps the show lines (ball and players), play mode and team/score changes and msg lines;
/// parameter lines are kept verbatim. Errors name the line number and what was expected.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"
#include "fs/rcss/play_mode.h"

namespace fs::sim {

struct RcgPlayer {
  rcss::Side side = rcss::Side::Left;
  int unum = 0;
  int type = 0;
  std::uint32_t state = 0;          ///< rcssserver state bits (0 = not on the field)
  Vector2D pos, vel;                ///< global, m and m/cycle
  double body = 0.0, neck = 0.0;    ///< deg (body global, neck relative)
  std::optional<Vector2D> point;    ///< pointed-at global point while pointing
  bool high_quality = true;
  double view_angle = 0.0;          ///< deg
  double stamina = 0.0, effort = 0.0, recovery = 0.0;
  std::optional<double> capacity;   ///< v5+ (absent in old logs)
  std::vector<int> counts;          ///< the (c ...) counters as written (11 or 12)
};

struct RcgShow {
  int time = 0;
  rcss::PlayMode play_mode = rcss::PlayMode::Null;  ///< mode in effect (last (playmode) line before this show)
  int score_l = 0, score_r = 0;                     ///< last (team) line before this show
  Vector2D ball_pos, ball_vel;
  std::vector<RcgPlayer> players;                   ///< in file order (left 1..11, right 1..11)
};

struct RcgLog {
  int version = 0;                                        ///< N of ULGN
  std::string server_param, player_param;                 ///< raw lines ("" when absent)
  std::vector<std::string> player_types;                  ///< raw lines
  std::string team_l, team_r;                             ///< last (team) names ("" for null)
  std::vector<std::pair<int, rcss::PlayMode>> play_modes; ///< every (playmode T MODE)
  std::vector<std::pair<int, std::string>> messages;      ///< (msg T BOARD "TEXT"): time and text
  std::vector<RcgShow> shows;
};

/// Parses a whole log held in memory.
Result<RcgLog> parse_rcg(std::string_view text);
/// Reads and parses a file (.rcg; gzip-compressed logs are not supported).
Result<RcgLog> read_rcg_file(const std::string& path);

}  // namespace fs::sim
