#pragma once
/// @file
/// Reader of rcssserver's text game logs (`.rcg`, `ULG4`..`ULG6`; rcssserver src/serializermonitor.cpp,
/// src/logger.cpp), as written by rcssserver 19 and by fs::sim::RcgWriter, plain or gzip-compressed.
///
/// Read: `(show ...)` (ball and players; ULG4's `(pm N)` and `(tm ...)` inside the show too), `(playmode T MODE)`,
/// `(team T L R SL SR [...])`, `(msg T BOARD "TEXT")`; `(server_param ...)`, `(player_param ...)` and
/// `(player_type ...)` are kept verbatim without parsing. Other well-formed lines (`(team_graphic ...)`,
/// `(draw ...)`, ...) are counted in RcgLog::skipped_lines. Any malformed line is an error starting with
/// "line N: "; nothing is guessed.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"
#include "fs/rcss/play_mode.h"

namespace fs::rcss {

struct RcgPlayer {
  Side side = Side::Left;
  int unum = 0;                     ///< 1..11
  int type = 0;
  std::uint32_t state = 0;          ///< rcssserver state bits (0 = not on the field)
  Vector2D pos, vel;                ///< global, m and m/cycle
  double body = 0.0, neck = 0.0;    ///< deg (body global, neck relative)
  std::optional<Vector2D> point;    ///< pointed-at global point while pointing
  bool high_quality = true;         ///< (v h|l WIDTH)
  std::optional<double> view_angle; ///< deg, when (v ...) is there
  std::optional<double> stamina;    ///< (s STAMINA EFFORT RECOVERY [CAPACITY]), when there
  double effort = 0.0, recovery = 0.0;
  std::optional<double> capacity;   ///< v5+ (absent in old logs)
  struct Focus {
    Side side = Side::Left;
    int unum = 0;
  };
  std::optional<Focus> focus;       ///< (f SIDE UNUM): the attentionto target
  std::vector<int> counts;          ///< the (c ...) counters as written (11 or 12)
};

struct RcgShow {
  int time = 0;
  PlayMode play_mode = PlayMode::Null;  ///< mode in effect (last play mode before this show, or its (pm N))
  int score_l = 0, score_r = 0;         ///< score in effect (last team record before this show)
  Vector2D ball_pos, ball_vel;
  std::vector<RcgPlayer> players;       ///< in file order (left 1..11, right 1..11); absent slots not listed
};

/// `(team T LEFT RIGHT SL SR [...])` or ULG4's `(tm ...)`: names ("" for `null`) and score from time T on.
struct RcgTeams {
  int time = 0;
  std::string left, right;
  int score_l = 0, score_r = 0;
};

/// `(msg T BOARD "TEXT")`.
struct RcgMessage {
  int time = 0;
  int board = 0;
  std::string text;  ///< without the quotes
};

struct RcgLog {
  int version = 0;                                    ///< N of ULGN
  std::string server_param, player_param;             ///< raw lines ("" when absent)
  std::vector<std::string> player_types;              ///< raw lines
  std::string team_l, team_r;                         ///< the last team record's names ("" for null)
  std::vector<std::pair<int, PlayMode>> play_modes;   ///< every (playmode T MODE); ULG4: every change of (pm N)
  std::vector<RcgTeams> teams;                        ///< every (team ...); ULG4: every change of (tm ...)
  std::vector<RcgMessage> messages;
  std::vector<RcgShow> shows;
  long skipped_lines = 0;                             ///< well-formed lines of other kinds
};

/// Parses a whole log held in memory. Errors start with "line N: ".
Result<RcgLog> parse_rcg(std::string_view text);
/// Parses one `(show ...)` line without the log around it (play mode and score stay at their defaults).
Result<RcgShow> parse_rcg_show(std::string_view line);
/// Reads and parses a .rcg or .rcg.gz file; errors name the path.
Result<RcgLog> read_rcg_file(const std::string& path);

/// The whole contents of `path`, inflated when it is gzip'd (told apart by content, not name; rcssserver writes
/// .rcg.gz when compression is on). A truncated or corrupt gzip stream is an error, not a short text.
Result<std::string> read_maybe_gzipped(const std::string& path);

}  // namespace fs::rcss
