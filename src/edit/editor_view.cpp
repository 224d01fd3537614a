#include "fs/edit/editor_view.h"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgproc.hpp>

namespace fs::edit {
namespace {

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, cv::Scalar color) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

void draw_help(cv::Mat& img) {
  std::vector<const KeyBinding*> rows;
  for (const KeyBinding& b : key_map())
    if (!b.keys.empty()) rows.push_back(&b);
  const int row = 19, w = 420, h = row * static_cast<int>(rows.size() + 1) + 14;
  const cv::Rect box = cv::Rect((img.cols - w) / 2, 60, w, h) & cv::Rect(0, 0, img.cols, img.rows);
  cv::Mat roi = img(box);
  cv::Mat dark(roi.size(), roi.type(), cv::Scalar(20, 20, 20));
  cv::addWeighted(roi, 0.2, dark, 0.8, 0.0, roi);
  text(img, "fs_edit keys (mouse: drag the ball or a player)", {box.x + 12, box.y + 20}, 0.48, cv::Scalar(120, 230, 255));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int y = box.y + 20 + row * static_cast<int>(i + 1);
    text(img, rows[i]->keys, {box.x + 12, y}, 0.48, cv::Scalar(120, 230, 255));
    text(img, rows[i]->help, {box.x + 100, y}, 0.48, cv::Scalar(240, 240, 240));
  }
}

}  // namespace

EditorView::EditorView(viz::FieldCanvasOptions options) : field_([&] {
    options.draw_field = false;
    return options;
  }()) {}

viz::FieldCanvas EditorView::draw_field(const learn::Snapshot& s, const Preview& preview, bool show_preview,
                                        const std::string& snapshot_label) const {
  viz::FieldCanvasOptions o = field_.options();
  o.draw_field = true;
  viz::FieldCanvas canvas(o);
  std::vector<viz::LegendEntry> legend = {{snapshot_label, viz::TeamColors::kLeft}};
  if (show_preview) {
    if (const auto t = preview.delaunay(s.ball)) {
      const double a = 0.9;  // cross half-size, metres
      for (int i = 0; i < learn::kNumAgents; ++i) {
        const Vector2D p = (*t)[i];
        canvas.draw_line(p + Vector2D{-a, -a}, p + Vector2D{a, a}, kDelaunayColor, 2);
        canvas.draw_line(p + Vector2D{-a, a}, p + Vector2D{a, -a}, kDelaunayColor, 2);
        canvas.draw_text(p + Vector2D{a, -a}, std::to_string(i + 1), kDelaunayColor);
      }
      legend.push_back({"Delaunay of " + std::to_string(preview.delaunay_samples()) + " rows", kDelaunayColor});
    }
    if (const auto t = preview.nets(s.ball)) {
      for (int i = 0; i < learn::kNumAgents; ++i)
        canvas.draw_player({.side = 'r', .unum = i + 1, .pos = (*t)[i], .body_deg = {}, .goalie = false, .color = kNetsColor});
      legend.push_back({"nets: " + preview.nets_name(), kNetsColor});
    }
  }
  for (int i = 0; i < learn::kNumAgents; ++i)
    canvas.draw_player({.side = 'l', .unum = i + 1, .pos = s.players[i], .body_deg = {}, .goalie = i == 0, .color = {}});
  canvas.draw_ball(s.ball);
  canvas.draw_legend(legend);
  return canvas;
}

cv::Mat EditorView::render_snapshot(const learn::Snapshot& s, const Preview& preview, const std::string& caption) const {
  const viz::FieldCanvas canvas = draw_field(s, preview, true, "snapshot");
  cv::Mat img(height_px(), width_px(), CV_8UC3, cv::Scalar(32, 32, 32));
  canvas.image().copyTo(img(cv::Rect(0, 0, canvas.width_px(), canvas.height_px())));
  char ball[48];
  std::snprintf(ball, sizeof ball, "ball (%.1f, %.1f)", s.ball.x, s.ball.y);
  text(img, caption + "  " + ball, {8, canvas.height_px() + 18}, 0.5, cv::Scalar(235, 235, 235));
  return img;
}

cv::Mat EditorView::render(const Session& session, const Preview& preview) const {
  const viz::FieldCanvasOptions o = field_.options();
  const learn::Snapshot s = session.shown();
  const viz::FieldCanvas canvas = draw_field(s, preview, session.preview_shown(), "snapshot: drag ball and players");

  cv::Mat img(height_px(), width_px(), CV_8UC3, cv::Scalar(32, 32, 32));
  canvas.image().copyTo(img(cv::Rect(0, 0, canvas.width_px(), canvas.height_px())));
  if (const Hit& d = session.dragging(); d.kind != Hit::kNone) {
    const Vector2D at = d.kind == Hit::kBall ? s.ball : s.players[d.unum - 1];
    const double r = (d.kind == Hit::kBall ? o.ball_radius_m : o.player_radius_m) + 0.5;
    cv::circle(img, canvas.to_pixel(at), static_cast<int>(r * o.scale_px_per_m), cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
  if (session.help_shown()) draw_help(img);

  // Status bar: what is open, where the cursor is, what is not saved; then the last message.
  const learn::SnapshotEditor& ed = session.editor();
  const std::string file = std::filesystem::path(session.document().save_path()).filename().string();
  const std::string row = ed.cursor() < 0 ? "no row" : "row " + std::to_string(ed.cursor() + 1) + "/" + std::to_string(ed.rows());
  char ball[48];
  std::snprintf(ball, sizeof ball, "ball (%.1f, %.1f)", s.ball.x, s.ball.y);
  std::string flags;
  if (session.unstored()) flags += "  [edited: a adds, r replaces]";
  if (session.dirty()) flags += "  [unsaved]";
  const int y0 = canvas.height_px();
  text(img, file + "  " + row + "  " + ball + flags, {8, y0 + 18}, 0.5, cv::Scalar(235, 235, 235));
  text(img, session.message(), {8, y0 + 38}, 0.45, cv::Scalar(140, 220, 255));
  text(img, "h: help", {img.cols - 70, y0 + 18}, 0.5, cv::Scalar(160, 160, 160));
  return img;
}

}  // namespace fs::edit
