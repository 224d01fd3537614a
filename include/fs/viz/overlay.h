#pragma once
/// @file
/// The player's per-cycle debug overlay (written by fs_player, one CSV per player, merged here). Format:
/// header `cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader`, one row per player per cycle;
/// side l|r; target in rcssserver's global frame (metres); target, mark_side, mark_unum and leader may be empty
/// (none). `leader` is the unum of the same team's player this one follows in the modular scheme.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"

namespace fs::viz {

/// One player's overlay in one cycle.
struct OverlayRow {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  std::string context;              ///< active context name ("" when none)
  std::optional<Vector2D> target;   ///< formation target, global frame, metres
  std::optional<char> mark_side;    ///< side of the marked opponent
  std::optional<int> mark_unum;     ///< unum of the marked opponent
  std::optional<int> leader;        ///< unum of the leader (same side)
};

/// All overlay rows of a game, sorted by (cycle, side, unum); one row per key (a later file overrides).
class OverlayTable {
 public:
  /// Adds the rows of one CSV text; `source` names it in errors ("FILE: line N: ...").
  Status add_csv(std::string_view text, std::string_view source);
  /// Reads and adds one overlay file.
  Status add_file(const std::filesystem::path& path);

  const std::vector<OverlayRow>& rows() const { return rows_; }
  bool empty() const { return rows_.empty(); }
  /// Rows that replaced an earlier row with the same (cycle, side, unum).
  long replaced_rows() const { return replaced_; }
  /// The rows of one cycle (sorted by side, unum).
  std::vector<OverlayRow> at_cycle(int cycle) const;

 private:
  std::vector<OverlayRow> rows_;
  long replaced_ = 0;
};

}  // namespace fs::viz
