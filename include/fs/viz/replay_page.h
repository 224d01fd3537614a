#pragma once
/// @file
/// The browser replay viewer: the game as JSON ("fs_view/1") and the self-contained HTML page (template from
/// tools/viewer/, embedded into the binary at build time) that replays it with plain JS + canvas, no network.
///
/// JSON layout (compact arrays, positions rounded to 1 mm, angles to 0.1 deg):
///   { "format": "fs_view/1", "source": NAME, "version": ULG version (0 = CSV trace),
///     "frames":    [[cycle, ball_x, ball_y, [[side (0 = l, 1 = r), unum, x, y, body_deg|null, state, type], ...]], ...],
///     "playmodes": [[cycle, mode], ...], "teams": [[cycle, left, right, score_l, score_r], ...],
///     "messages":  [[cycle, board, text], ...],
///     "overlay":   null | { "CYCLE": [[side "l"|"r", unum, context, target_x|null, target_y|null,
///                                      mark_side|null, mark_unum|null, leader|null], ...], ... } }
/// Players with state 0 (not connected) are left out.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fs/viz/game_log.h"
#include "fs/viz/overlay.h"

namespace fs::viz {

class ReplayPage {
 public:
  /// The game (and overlay, if any and non-empty) as the viewer's JSON.
  static nlohmann::json game_json(const GameLog& log, const OverlayTable* overlay, std::string_view source);

  /// The complete HTML page with `game` embedded; `game` null makes the page fetch "data.json" from its server.
  static std::string html(const nlohmann::json& game, std::string_view title);
};

}  // namespace fs::viz
