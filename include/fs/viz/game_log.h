#pragma once
/// @file
/// A replayable game: what an rcssserver monitor/game log (.rcg) or the simulator's CSV trace says about each
/// cycle. Plain data; parsers live in rcg_parser.h and trace_csv.h.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fs/common/vector2d.h"

namespace fs::viz {

/// rcssserver's player state bits (src/types.h, `PlayerState`), as written in hex in show lines.
namespace player_state {
inline constexpr std::uint32_t kDisable = 0x0;       ///< not connected
inline constexpr std::uint32_t kStand = 0x1;         ///< on the field
inline constexpr std::uint32_t kKick = 0x2;          ///< kicked this cycle
inline constexpr std::uint32_t kGoalie = 0x8;        ///< the team's goalie
inline constexpr std::uint32_t kCatch = 0x10;        ///< catch this cycle
inline constexpr std::uint32_t kTackle = 0x1000;     ///< tackling
inline constexpr std::uint32_t kYellowCard = 0x40000;
inline constexpr std::uint32_t kRedCard = 0x80000;
}  // namespace player_state

/// The ball in one cycle (global frame, metres, metres/cycle).
struct BallState {
  Vector2D pos;
  Vector2D vel;
};

/// One player in one cycle, global frame (metres, degrees, see BRIEF "Coordinates").
struct PlayerState {
  char side = 'l';                       ///< 'l' or 'r'
  int unum = 0;                          ///< uniform number 1..11
  int type = 0;                          ///< heterogeneous player type id
  std::uint32_t state = 0;               ///< player_state bit mask; 0 = not connected
  Vector2D pos;                          ///< metres
  Vector2D vel;                          ///< metres/cycle
  double body_deg = 0.0;                 ///< global body direction, degrees
  double neck_deg = 0.0;                 ///< neck angle relative to the body, degrees
  bool has_body = true;                  ///< false when the source (CSV trace) has no body direction
  std::optional<Vector2D> point;         ///< pointed-at global point (metres) while pointing
  std::optional<double> view_width_deg;  ///< view cone width
  bool view_high = true;                 ///< view quality high
  std::optional<double> stamina;         ///< stamina (s first value)
  std::optional<char> focus_side;        ///< attention-to target side
  std::optional<int> focus_unum;         ///< attention-to target unum

  bool enabled() const { return state != player_state::kDisable; }
  bool goalie() const { return (state & player_state::kGoalie) != 0; }
  bool kicking() const { return (state & player_state::kKick) != 0; }
};

/// One (show ...) line: the world at cycle `cycle`. Several frames may share a cycle (stoppages).
struct ShowFrame {
  int cycle = 0;
  BallState ball;
  std::vector<PlayerState> players;  ///< in log order; absent players are not listed

  /// The player (side, unum) or nullptr.
  const PlayerState* find(char side, int unum) const {
    for (const auto& p : players)
      if (p.side == side && p.unum == unum) return &p;
    return nullptr;
  }
};

/// `(playmode T MODE)`: from cycle T on the mode is MODE (rcssserver wire name).
struct PlayModeChange {
  int cycle = 0;
  std::string mode;
};

/// `(team T LEFT RIGHT SL SR [PL_SCORE PL_MISS PR_SCORE PR_MISS])`.
struct TeamChange {
  int cycle = 0;
  std::string left = "null";
  std::string right = "null";
  int score_l = 0;
  int score_r = 0;
};

/// `(msg T BOARD "TEXT")`.
struct BoardMessage {
  int cycle = 0;
  int board = 0;
  std::string text;
};

/// A whole game, in the order of the source.
struct GameLog {
  int version = 0;  ///< 4, 5 or 6 for ULGn logs; 0 for a CSV trace
  std::vector<ShowFrame> frames;
  std::vector<PlayModeChange> playmodes;
  std::vector<TeamChange> teams;
  std::vector<BoardMessage> messages;
  long skipped_lines = 0;  ///< well-formed lines of kinds the viewer does not use (server_param, ...)

  /// Index of the first frame with cycle >= `cycle` (the last frame if none), nullopt when there are no frames.
  std::optional<std::size_t> frame_index_at(int cycle) const;
  /// The play mode in force at `cycle` ("" when none was logged yet).
  std::string playmode_at(int cycle) const;
  /// Team names and score in force at `cycle` (defaults when none was logged yet).
  TeamChange team_at(int cycle) const;
};

}  // namespace fs::viz
