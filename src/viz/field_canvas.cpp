#include "fs/viz/field_canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fs/viz/file_io.h"

namespace fs::viz {
namespace {

// Field geometry (rcssserver src/field.cpp / param.h constants, metres).
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;
constexpr double kGoalHalfWidth = 14.02 / 2;
constexpr double kGoalDepth = 2.44;
constexpr double kPenaltyLength = 16.5;
constexpr double kPenaltyHalfWidth = 40.32 / 2;
constexpr double kGoalAreaLength = 5.5;
constexpr double kGoalAreaHalfWidth = 18.32 / 2;
constexpr double kCentreRadius = 9.15;
constexpr double kPenaltySpot = 11.0;
constexpr double kCornerRadius = 1.0;

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kOne = 1 << kShift;

Rgb blend(Rgb a, Rgb b, double t) {  // t = 0 -> a, 1 -> b
  auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * t));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace

Status FieldCanvasOptions::validate() const {
  if (!(scale_px_per_m >= 1.0 && scale_px_per_m <= 100.0))
    return Error{"FieldCanvasOptions.scale_px_per_m = " + std::to_string(scale_px_per_m) +
                 ": must be in [1, 100] px/m"};
  if (!(margin_m >= 0.0 && margin_m <= 30.0))
    return Error{"FieldCanvasOptions.margin_m = " + std::to_string(margin_m) + ": must be in [0, 30] m"};
  if (!(player_radius_m > 0.0 && player_radius_m <= 5.0))
    return Error{"FieldCanvasOptions.player_radius_m = " + std::to_string(player_radius_m) +
                 ": must be in (0, 5] m"};
  if (!(ball_radius_m > 0.0 && ball_radius_m <= 5.0))
    return Error{"FieldCanvasOptions.ball_radius_m = " + std::to_string(ball_radius_m) + ": must be in (0, 5] m"};
  if (!(font_scale > 0.0 && font_scale <= 10.0))
    return Error{"FieldCanvasOptions.font_scale = " + std::to_string(font_scale) + ": must be in (0, 10]"};
  return ok_status();
}

FieldCanvas::FieldCanvas(FieldCanvasOptions options) : options_(options) {
  if (auto st = options_.validate(); !st) throw std::invalid_argument(st.error().message);
  const int w = static_cast<int>(std::lround((2 * kHalfLength + 2 * options_.margin_m) * options_.scale_px_per_m));
  const int h = static_cast<int>(std::lround((2 * kHalfWidth + 2 * options_.margin_m) * options_.scale_px_per_m));
  image_ = cv::Mat(h, w, CV_8UC3, options_.grass.bgr());
  if (options_.draw_field) draw_field();
}

cv::Point2d FieldCanvas::to_pixel(const Vector2D& p) const {
  return {(p.x + kHalfLength + options_.margin_m) * options_.scale_px_per_m,
          (p.y + kHalfWidth + options_.margin_m) * options_.scale_px_per_m};
}

Vector2D FieldCanvas::to_field(const cv::Point2d& px) const {
  return {px.x / options_.scale_px_per_m - kHalfLength - options_.margin_m,
          px.y / options_.scale_px_per_m - kHalfWidth - options_.margin_m};
}

cv::Point FieldCanvas::px(const Vector2D& p) const {
  const cv::Point2d d = to_pixel(p);
  // Pixel centres are at integer coordinates in OpenCV; to_pixel's continuous frame has them at +0.5.
  return {static_cast<int>(std::lround((d.x - 0.5) * kOne)), static_cast<int>(std::lround((d.y - 0.5) * kOne))};
}

int FieldCanvas::len_px(double metres) const {
  return static_cast<int>(std::lround(metres * options_.scale_px_per_m * kOne));
}

void FieldCanvas::draw_field() {
  image_.setTo(options_.grass.bgr());
  // Alternating mowing stripes, 10 per half, for a sense of distance.
  const Rgb stripe = blend(options_.grass, {255, 255, 255}, 0.05);
  for (int i = 0; i < 10; i += 2) {
    const double x0 = -kHalfLength + i * (2 * kHalfLength / 10);
    const cv::Point a = px({x0, -kHalfWidth}), b = px({x0 + 2 * kHalfLength / 10, kHalfWidth});
    cv::rectangle(image_, a, b, stripe.bgr(), cv::FILLED, cv::LINE_8, kShift);
  }
  const cv::Scalar c = options_.lines.bgr();
  const int t = std::max(1, static_cast<int>(std::lround(options_.scale_px_per_m / 4)));
  auto line = [&](Vector2D a, Vector2D b) { cv::line(image_, px(a), px(b), c, t, cv::LINE_AA, kShift); };
  auto rect = [&](Vector2D a, Vector2D b) { cv::rectangle(image_, px(a), px(b), c, t, cv::LINE_AA, kShift); };
  rect({-kHalfLength, -kHalfWidth}, {kHalfLength, kHalfWidth});
  line({0, -kHalfWidth}, {0, kHalfWidth});
  cv::circle(image_, px({0, 0}), len_px(kCentreRadius), c, t, cv::LINE_AA, kShift);
  cv::circle(image_, px({0, 0}), len_px(0.3), c, cv::FILLED, cv::LINE_AA, kShift);
  for (int s : {-1, 1}) {
    const double gx = s * kHalfLength;
    rect({gx, -kPenaltyHalfWidth}, {gx - s * kPenaltyLength, kPenaltyHalfWidth});
    rect({gx, -kGoalAreaHalfWidth}, {gx - s * kGoalAreaLength, kGoalAreaHalfWidth});
    cv::circle(image_, px({gx - s * kPenaltySpot, 0}), len_px(0.3), c, cv::FILLED, cv::LINE_AA, kShift);
    // Penalty arc: the part of the 9.15 m circle around the spot outside the penalty area.
    const double half = std::acos((kPenaltyLength - kPenaltySpot) / kCentreRadius) * 180.0 / M_PI;
    const double mid = s > 0 ? 180.0 : 0.0;
    cv::ellipse(image_, px({gx - s * kPenaltySpot, 0}), cv::Size(len_px(kCentreRadius), len_px(kCentreRadius)), 0,
                mid - half, mid + half, c, t, cv::LINE_AA, kShift);
    for (int v : {-1, 1}) {
      const double start = (s > 0 ? (v > 0 ? 180 : 90) : (v > 0 ? 270 : 0));
      cv::ellipse(image_, px({gx, v * kHalfWidth}), cv::Size(len_px(kCornerRadius), len_px(kCornerRadius)), 0,
                  start, start + 90, c, t, cv::LINE_AA, kShift);
    }
    // Goal: the net behind the line, filled darker, posts outlined.
    const cv::Point g0 = px({gx, -kGoalHalfWidth}), g1 = px({gx + s * kGoalDepth, kGoalHalfWidth});
    cv::rectangle(image_, g0, g1, cv::Scalar(60, 60, 60), cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(image_, g0, g1, c, t, cv::LINE_AA, kShift);
  }
}

void FieldCanvas::draw_player(const PlayerMark& p) {
  const Rgb fill = p.color ? *p.color : TeamColors::of(p.side, p.goalie);
  const cv::Point c = px(p.pos);
  const int r = len_px(options_.player_radius_m);
  cv::circle(image_, c, r, fill.bgr(), cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(image_, c, r, cv::Scalar(20, 20, 20), 1, cv::LINE_AA, kShift);
  if (p.body_deg) {
    // The tick starts on the rim so the number inside stays readable.
    const Vector2D rim = p.pos + Vector2D::polar(options_.player_radius_m, *p.body_deg);
    const Vector2D tip = p.pos + Vector2D::polar(options_.player_radius_m * 1.9, *p.body_deg);
    cv::line(image_, px(rim), px(tip), cv::Scalar(20, 20, 20), 2, cv::LINE_AA, kShift);
  }
  if (p.unum > 0) {
    const std::string s = std::to_string(p.unum);
    const double fs = options_.font_scale;
    int base = 0;
    const cv::Size ts = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base);
    const cv::Point2d cd = to_pixel(p.pos);
    cv::putText(image_, s, cv::Point(static_cast<int>(cd.x - ts.width / 2.0), static_cast<int>(cd.y + ts.height / 2.0)),
                cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
}

void FieldCanvas::draw_ball(const Vector2D& pos) {
  const int r = len_px(options_.ball_radius_m);
  cv::circle(image_, px(pos), r, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(image_, px(pos), r, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, kShift);
}

void FieldCanvas::draw_frame(const ShowFrame& frame) {
  for (const auto& p : frame.players) {
    if (!p.enabled()) continue;
    PlayerMark m;
    m.side = p.side;
    m.unum = p.unum;
    m.pos = p.pos;
    if (p.has_body) m.body_deg = p.body_deg;
    m.goalie = p.goalie();
    draw_player(m);
  }
  draw_ball(frame.ball.pos);
}

void FieldCanvas::draw_trace(const std::vector<Vector2D>& pts, const TraceStyle& style) {
  if (pts.empty()) return;
  const std::size_t n = pts.size();
  for (std::size_t i = 1; i < n; ++i) {
    // Fade from 75 % background at the start to the full colour at the end.
    const double age = n > 2 ? 1.0 - static_cast<double>(i - 1) / static_cast<double>(n - 2) : 0.0;
    const Rgb col = style.fade ? blend(style.color, options_.grass, 0.75 * age) : style.color;
    cv::line(image_, px(pts[i - 1]), px(pts[i]), col.bgr(), style.thickness_px, cv::LINE_AA, kShift);
  }
  if (style.end_marks) {
    const int r = len_px(0.5);
    cv::circle(image_, px(pts.front()), r, style.color.bgr(), 1, cv::LINE_AA, kShift);
    cv::circle(image_, px(pts.back()), r, style.color.bgr(), cv::FILLED, cv::LINE_AA, kShift);
  }
}

void FieldCanvas::draw_arrow(const Vector2D& from, const Vector2D& to, Rgb color, int thickness_px) {
  const double len = from.dist(to) * options_.scale_px_per_m;
  const double tip = len > 0 ? std::min(0.4, 10.0 / len) : 0.1;  // head about 10 px long
  cv::arrowedLine(image_, px(from), px(to), color.bgr(), thickness_px, cv::LINE_AA, kShift, tip);
}

void FieldCanvas::draw_line(const Vector2D& from, const Vector2D& to, Rgb color, int thickness_px) {
  cv::line(image_, px(from), px(to), color.bgr(), thickness_px, cv::LINE_AA, kShift);
}

void FieldCanvas::draw_text(const Vector2D& at, const std::string& text, Rgb color) {
  const cv::Point2d d = to_pixel(at);
  draw_text_px(cv::Point(static_cast<int>(d.x), static_cast<int>(d.y)), text, color);
}

void FieldCanvas::draw_text_px(cv::Point at, const std::string& text, Rgb color, double scale) {
  const double fs = scale > 0 ? scale : options_.font_scale;
  cv::putText(image_, text, at, cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image_, text, at, cv::FONT_HERSHEY_SIMPLEX, fs, color.bgr(), 1, cv::LINE_AA);
}

void FieldCanvas::draw_legend(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const double fs = options_.font_scale;
  int base = 0;
  int w = 0;
  const int row = static_cast<int>(std::lround(cv::getTextSize("Ag", cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base).height * 1.9));
  for (const auto& e : entries) w = std::max(w, cv::getTextSize(e.name, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base).width);
  const int box_w = w + row + 16;
  const int box_h = row * static_cast<int>(entries.size()) + 8;
  const cv::Point tl(std::max(0, image_.cols - box_w - 6), 6);
  const cv::Rect box = cv::Rect(tl.x, tl.y, box_w, box_h) & cv::Rect(0, 0, image_.cols, image_.rows);
  if (box.empty()) return;
  cv::Mat roi = image_(box);
  cv::Mat dark(roi.size(), roi.type(), cv::Scalar(25, 25, 25));
  cv::addWeighted(roi, 0.35, dark, 0.65, 0.0, roi);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = tl.y + 4 + row * static_cast<int>(i);
    cv::rectangle(image_, cv::Rect(tl.x + 6, y + row / 4, row / 2, row / 2), entries[i].color.bgr(), cv::FILLED);
    cv::putText(image_, entries[i].name, cv::Point(tl.x + 10 + row, y + row * 3 / 4), cv::FONT_HERSHEY_SIMPLEX, fs,
                cv::Scalar(240, 240, 240), 1, cv::LINE_AA);
  }
}

Status FieldCanvas::save_png(const std::filesystem::path& path) const { return save_png_atomically(image_, path); }

Status save_png_atomically(const cv::Mat& image, const std::filesystem::path& path) {
  std::vector<unsigned char> buf;
  try {
    if (!cv::imencode(".png", image, buf)) return Error{"PNG encoding failed for '" + path.string() + "'"};
  } catch (const cv::Exception& e) {
    return Error{"PNG encoding failed for '" + path.string() + "': " + e.what()};
  }
  return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

}  // namespace fs::viz
