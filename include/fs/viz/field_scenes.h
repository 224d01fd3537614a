#pragma once
/// @file
/// Ready-made field pictures for fs_view and the experiments: one cycle of a game (with the player overlay when
/// given) and everyone's paths over a cycle range.

#include "fs/common/result.h"
#include "fs/viz/field_canvas.h"
#include "fs/viz/game_log.h"
#include "fs/viz/overlay.h"

namespace fs::viz {

/// The frame at `cycle` (first frame with cycle >= `cycle`): field, players, ball, a caption (cycle, play mode,
/// teams and score) and a legend; with `overlay`, each player's target (arrow), marking (magenta line) and
/// leader edge (blue line). Error when the log has no frames.
Result<FieldCanvas> render_cycle_picture(const GameLog& log, int cycle, const OverlayTable* overlay,
                                         const FieldCanvasOptions& options = {});

/// Every player's and the ball's path over cycles [from, to] (inclusive), fading toward the start, with start
/// and end marks and the final positions drawn as players. Error when no frame lies in the range.
Result<FieldCanvas> render_traces_picture(const GameLog& log, int from, int to,
                                          const FieldCanvasOptions& options = {});

}  // namespace fs::viz
