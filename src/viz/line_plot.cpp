#include "fs/viz/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace fs::viz {
namespace {

// matplotlib's "tab10" palette: distinguishable and colour-blind friendlier than pure primaries.
constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                            {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;

// A "nice" tick step (1, 2, 5 x 10^k) giving about `n` intervals over `range`.
double nice_step(double range, int n) {
  const double raw = range / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

std::string tick_label(double v, double step) {
  char buf[32];
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) >= 1e5 || (std::fabs(v) < 1e-3 && v != 0.0))
    std::snprintf(buf, sizeof buf, "%.2g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
  return buf;
}

}  // namespace

Status LinePlotOptions::validate() const {
  if (width_px < 200 || width_px > 8000)
    return Error{"LinePlotOptions.width_px = " + std::to_string(width_px) + ": must be in [200, 8000]"};
  if (height_px < 150 || height_px > 8000)
    return Error{"LinePlotOptions.height_px = " + std::to_string(height_px) + ": must be in [150, 8000]"};
  return ok_status();
}

LinePlot::LinePlot(LinePlotOptions options) : options_(std::move(options)) {
  if (auto st = options_.validate(); !st) throw std::invalid_argument(st.error().message);
}

Status LinePlot::add_series(std::string name, std::vector<double> xs, std::vector<double> ys,
                            std::vector<double> errors) {
  const std::string who = "series '" + name + "': ";
  if (xs.size() != ys.size())
    return Error{who + std::to_string(xs.size()) + " x values but " + std::to_string(ys.size()) + " y values"};
  if (!errors.empty() && errors.size() != ys.size())
    return Error{who + std::to_string(errors.size()) + " error bars for " + std::to_string(ys.size()) + " points"};
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double e = errors.empty() ? 0.0 : errors[i];
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i]) || !std::isfinite(e))
      return Error{who + "point " + std::to_string(i) + " is not finite"};
    if (e < 0) return Error{who + "error bar " + std::to_string(i) + " is negative"};
    if (options_.log_y && ys[i] - e <= 0)
      return Error{who + "point " + std::to_string(i) + " (y - error) is not positive on a log y axis"};
  }
  const Rgb color = kPalette[series_.size() % std::size(kPalette)];
  series_.push_back({std::move(name), std::move(xs), std::move(ys), std::move(errors), color});
  return ok_status();
}

LinePlot::Frame LinePlot::frame() const {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto ty = [&](double y) { return options_.log_y ? std::log10(y) : y; };
  for (const auto& s : series_)
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      const double e = s.errors.empty() ? 0.0 : s.errors[i];
      x0 = std::min(x0, s.xs[i]);
      x1 = std::max(x1, s.xs[i]);
      y0 = std::min(y0, ty(s.ys[i] - e));
      y1 = std::max(y1, ty(s.ys[i] + e));
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double pad_y = 0.05 * (y1 - y0), pad_x = 0.03 * (x1 - x0);
  const int left = 78, right = 20 + (series_.empty() ? 0 : 0), top = options_.title.empty() ? 30 : 48;
  const int bottom = options_.x_label.empty() ? 40 : 60;
  return {x0 - pad_x, x1 + pad_x, y0 - pad_y, y1 + pad_y,
          cv::Rect(left, top, options_.width_px - left - right, options_.height_px - top - bottom)};
}

cv::Point2d LinePlot::data_to_pixel(double x, double y) const {
  const Frame f = frame();
  const double yy = options_.log_y ? std::log10(y) : y;
  return {f.area.x + (x - f.x0) / (f.x1 - f.x0) * f.area.width,
          f.area.y + f.area.height - (yy - f.y0) / (f.y1 - f.y0) * f.area.height};
}

cv::Mat LinePlot::render() const {
  cv::Mat img(options_.height_px, options_.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  const Frame f = frame();
  const cv::Scalar ink(40, 40, 40), grid(225, 225, 225);
  int base = 0;
  // Ticks and grid.
  const double xs = nice_step(f.x1 - f.x0, 6);
  for (double v = std::ceil(f.x0 / xs) * xs; v <= f.x1 + xs * 1e-9; v += xs) {
    const int px = static_cast<int>(std::lround(f.area.x + (v - f.x0) / (f.x1 - f.x0) * f.area.width));
    cv::line(img, {px, f.area.y}, {px, f.area.y + f.area.height}, grid, 1);
    cv::line(img, {px, f.area.y + f.area.height}, {px, f.area.y + f.area.height + 5}, ink, 1);
    const std::string s = tick_label(v, xs);
    const cv::Size ts = cv::getTextSize(s, kFont, kFontScale, 1, &base);
    cv::putText(img, s, {px - ts.width / 2, f.area.y + f.area.height + 8 + ts.height}, kFont, kFontScale, ink, 1,
                cv::LINE_AA);
  }
  const double ys = nice_step(f.y1 - f.y0, 5);
  for (double v = std::ceil(f.y0 / ys) * ys; v <= f.y1 + ys * 1e-9; v += ys) {
    const int py = static_cast<int>(std::lround(f.area.y + f.area.height - (v - f.y0) / (f.y1 - f.y0) * f.area.height));
    cv::line(img, {f.area.x, py}, {f.area.x + f.area.width, py}, grid, 1);
    cv::line(img, {f.area.x - 5, py}, {f.area.x, py}, ink, 1);
    const std::string s = options_.log_y ? tick_label(std::pow(10.0, v), std::pow(10.0, v) / 10) : tick_label(v, ys);
    const cv::Size ts = cv::getTextSize(s, kFont, kFontScale, 1, &base);
    cv::putText(img, s, {f.area.x - 8 - ts.width, py + ts.height / 2}, kFont, kFontScale, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, f.area, ink, 1);
  // Series: error bars, lines, markers.
  for (const auto& s : series_) {
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      const cv::Point2d p = data_to_pixel(s.xs[i], s.ys[i]);
      pts.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
      if (!s.errors.empty() && s.errors[i] > 0) {
        const cv::Point2d a = data_to_pixel(s.xs[i], s.ys[i] - s.errors[i]);
        const cv::Point2d b = data_to_pixel(s.xs[i], s.ys[i] + s.errors[i]);
        const int x = pts.back().x;
        cv::line(img, {x, int(std::lround(a.y))}, {x, int(std::lround(b.y))}, s.color.bgr(), 1, cv::LINE_AA);
        cv::line(img, {x - 4, int(std::lround(a.y))}, {x + 4, int(std::lround(a.y))}, s.color.bgr(), 1);
        cv::line(img, {x - 4, int(std::lround(b.y))}, {x + 4, int(std::lround(b.y))}, s.color.bgr(), 1);
      }
    }
    if (pts.size() >= 2) cv::polylines(img, pts, false, s.color.bgr(), 2, cv::LINE_AA);
    if (options_.markers)
      for (const auto& p : pts) cv::circle(img, p, 4, s.color.bgr(), cv::FILLED, cv::LINE_AA);
  }
  // Labels and title.
  if (!options_.title.empty()) {
    const cv::Size ts = cv::getTextSize(options_.title, kFont, 0.6, 1, &base);
    cv::putText(img, options_.title, {(options_.width_px - ts.width) / 2, 28}, kFont, 0.6, ink, 1, cv::LINE_AA);
  }
  if (!options_.x_label.empty()) {
    const cv::Size ts = cv::getTextSize(options_.x_label, kFont, 0.5, 1, &base);
    cv::putText(img, options_.x_label, {f.area.x + (f.area.width - ts.width) / 2, options_.height_px - 12}, kFont,
                0.5, ink, 1, cv::LINE_AA);
  }
  if (!options_.y_label.empty())
    cv::putText(img, options_.y_label, {8, f.area.y - 10}, kFont, 0.5, ink, 1, cv::LINE_AA);
  // Legend, top right inside the plot area.
  if (!series_.empty()) {
    int w = 0;
    for (const auto& s : series_) w = std::max(w, cv::getTextSize(s.name, kFont, kFontScale, 1, &base).width);
    const int row = 20;
    const cv::Rect box(f.area.x + f.area.width - w - 44, f.area.y + 8, w + 36,
                       row * static_cast<int>(series_.size()) + 8);
    cv::rectangle(img, box, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::rectangle(img, box, cv::Scalar(180, 180, 180), 1);
    for (std::size_t i = 0; i < series_.size(); ++i) {
      const int y = box.y + 4 + row * static_cast<int>(i) + row / 2;
      cv::line(img, {box.x + 6, y}, {box.x + 24, y}, series_[i].color.bgr(), 2, cv::LINE_AA);
      cv::putText(img, series_[i].name, {box.x + 30, y + 5}, kFont, kFontScale, ink, 1, cv::LINE_AA);
    }
  }
  return img;
}

Status LinePlot::save_png(const std::filesystem::path& path) const { return save_png_atomically(render(), path); }

}  // namespace fs::viz
