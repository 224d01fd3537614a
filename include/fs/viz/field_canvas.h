#pragma once
/// @file
/// FieldCanvas: a picture of the soccer field (105 x 68 m, rcssserver geometry) onto which players, the ball,
/// traces, arrows and labels are drawn in rcssserver's global frame (metres; +x to the right goal, +y down),
/// then saved as PNG. OpenCV (core, imgproc, imgcodecs) does the rasterising.
///
///     FieldCanvas canvas(FieldCanvasOptions{});
///     canvas.draw_player({.side = 'l', .unum = 1, .pos = {-50, 0}, .body_deg = 0, .goalie = true});
///     canvas.draw_ball({0, 0});
///     auto st = canvas.save_png("out.png");

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"
#include "fs/viz/game_log.h"

namespace fs::viz {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  cv::Scalar bgr() const { return cv::Scalar(b, g, r); }
};

/// The project's team colours (left yellow, right red; goalies distinct), shared with the HTML viewer.
struct TeamColors {
  static constexpr Rgb kLeft{240, 200, 20};
  static constexpr Rgb kLeftGoalie{60, 220, 120};
  static constexpr Rgb kRight{220, 40, 50};
  static constexpr Rgb kRightGoalie{170, 60, 220};
  static Rgb of(char side, bool goalie) {
    return side == 'l' ? (goalie ? kLeftGoalie : kLeft) : (goalie ? kRightGoalie : kRight);
  }
};

/// Geometry and look of a FieldCanvas.
struct FieldCanvasOptions {
  double scale_px_per_m = 8.0;    ///< pixels per metre (default picture 920 x 624 px)
  double margin_m = 5.0;          ///< grass drawn beyond the touch and goal lines, metres
  bool draw_field = true;         ///< paint grass and lines on construction
  Rgb grass{40, 140, 50};         ///< field colour
  Rgb lines{245, 245, 245};       ///< line colour
  double player_radius_m = 1.1;   ///< drawn player radius, metres (larger than the real 0.3 m, to be seen)
  double ball_radius_m = 0.6;     ///< drawn ball radius, metres
  double font_scale = 0.45;       ///< OpenCV Hershey font scale for numbers and labels

  /// Error naming the field, value and rule when an option is out of range.
  Status validate() const;
};

/// One player to draw.
struct PlayerMark {
  char side = 'l';                      ///< 'l' or 'r'
  int unum = 0;                         ///< drawn inside the circle (0: no number)
  Vector2D pos;                         ///< global frame, metres
  std::optional<double> body_deg;       ///< body direction tick, degrees (none: no tick)
  bool goalie = false;                  ///< goalie colour
  std::optional<Rgb> color;             ///< overrides the team colour
};

/// How a trace (one agent's path) is drawn.
struct TraceStyle {
  Rgb color{255, 255, 255};
  int thickness_px = 2;
  bool fade = true;         ///< older segments are blended toward the background
  bool end_marks = true;    ///< hollow circle at the start, filled dot at the end
};

/// One legend row.
struct LegendEntry {
  std::string name;
  Rgb color;
};

class FieldCanvas {
 public:
  /// Throws std::invalid_argument when `options.validate()` fails (a programming error at a boundary).
  explicit FieldCanvas(FieldCanvasOptions options = {});

  /// Pixel position (sub-pixel) of a point of the global frame.
  cv::Point2d to_pixel(const Vector2D& p) const;
  /// The point of the global frame at a (sub-pixel) picture position: the inverse of to_pixel. The centre of
  /// pixel (i, j) is at (i + 0.5, j + 0.5).
  Vector2D to_field(const cv::Point2d& px) const;
  int width_px() const { return image_.cols; }
  int height_px() const { return image_.rows; }

  /// Paints grass, touch and goal lines, halfway line, centre circle and spot, penalty and goal areas,
  /// penalty spots and arcs, and the goals (rcssserver geometry: goal width 14.02 m, penalty area 16.5 x 40.32,
  /// goal area 5.5 x 18.32, centre circle radius 9.15). Called by the constructor when draw_field.
  void draw_field();
  void draw_player(const PlayerMark& player);
  void draw_ball(const Vector2D& pos);
  /// Draws every enabled player and the ball of `frame`.
  void draw_frame(const ShowFrame& frame);
  /// Polyline through `points` (in order); fewer than 2 points draw only the marks.
  void draw_trace(const std::vector<Vector2D>& points, const TraceStyle& style);
  void draw_arrow(const Vector2D& from, const Vector2D& to, Rgb color, int thickness_px = 2);
  void draw_line(const Vector2D& from, const Vector2D& to, Rgb color, int thickness_px = 1);
  /// Text with its baseline-left corner at `at` (global frame), with a dark outline for contrast.
  void draw_text(const Vector2D& at, const std::string& text, Rgb color = {255, 255, 255});
  /// Text at a pixel position (e.g. a caption in the top margin).
  void draw_text_px(cv::Point at, const std::string& text, Rgb color = {255, 255, 255}, double scale = 0.0);
  /// Legend box in the top-right corner.
  void draw_legend(const std::vector<LegendEntry>& entries);

  const cv::Mat& image() const { return image_; }  ///< BGR, 8-bit
  const FieldCanvasOptions& options() const { return options_; }
  /// Encodes PNG and writes it atomically (temp + rename).
  Status save_png(const std::filesystem::path& path) const;

 private:
  cv::Point px(const Vector2D& p) const;  // fixed-point with kShift fractional bits
  int len_px(double metres) const;        // same fixed-point scale

  FieldCanvasOptions options_;
  cv::Mat image_;
};

/// Encodes `image` (BGR or gray, 8-bit) as PNG and writes it atomically.
Status save_png_atomically(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace fs::viz
