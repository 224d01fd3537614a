#pragma once
/// @file
/// EditorView: the picture fs_edit's window shows, drawn into an image (no window): the field (fs_viz
/// FieldCanvas), the preview of the nets (light-blue discs) and of Delaunay (orange crosses) for the shown
/// ball, the snapshot's 11 numbered players and the ball on top, a legend, the help overlay, and below the
/// field a status bar (file, row/count, edited and unsaved flags, ball, last message). Also maps window
/// pixels back to field metres for the mouse.

#include <string>

#include <opencv2/core.hpp>

#include "fs/edit/preview.h"
#include "fs/edit/session.h"
#include "fs/viz/field_canvas.h"

namespace fs::edit {

class EditorView {
 public:
  static constexpr int kStatusBarPx = 46;
  static constexpr viz::Rgb kNetsColor{120, 180, 255};
  static constexpr viz::Rgb kDelaunayColor{255, 140, 0};

  explicit EditorView(viz::FieldCanvasOptions options = {});

  int width_px() const { return field_.width_px(); }
  int height_px() const { return field_.height_px() + kStatusBarPx; }
  /// Field point (metres) under the centre of window pixel (x, y).
  Vector2D to_field(int x, int y) const { return field_.to_field({x + 0.5, y + 0.5}); }
  /// Window pixel (sub-pixel) of a field point.
  cv::Point2d to_pixel(Vector2D p) const { return field_.to_pixel(p); }

  /// The whole window picture (BGR, width_px() x height_px()).
  cv::Mat render(const Session& session, const Preview& preview) const;
  /// The same field picture for one snapshot with the preview at its ball (nets and Delaunay when `preview`
  /// has them) and `caption` plus the ball in the status bar: fs_edit's scripted `--render`.
  cv::Mat render_snapshot(const learn::Snapshot& s, const Preview& preview, const std::string& caption) const;

 private:
  viz::FieldCanvas draw_field(const learn::Snapshot& s, const Preview& preview, bool show_preview,
                              const std::string& snapshot_label) const;
  viz::FieldCanvas field_;  // geometry only; render() draws on a fresh canvas
};

}  // namespace fs::edit
