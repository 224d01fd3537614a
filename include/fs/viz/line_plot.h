#pragma once
/// @file
/// LinePlot: simple x-y line charts to PNG for the paper's experiments ("hidden units vs error", learning
/// curves): axes with ticks, labels, a title, several named series with markers, optional error bars, a legend.
///
///     LinePlot plot(LinePlotOptions{.title = "MSE vs hidden units", .x_label = "hidden", .y_label = "MSE"});
///     auto st = plot.add_series("tanh", {2, 4, 8}, {0.9, 0.5, 0.4});
///     st = plot.save_png("mse.png");

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "fs/common/result.h"
#include "fs/viz/field_canvas.h"

namespace fs::viz {

struct LinePlotOptions {
  int width_px = 800;       ///< image width, pixels
  int height_px = 500;      ///< image height, pixels
  std::string title;        ///< drawn centred on top ("" = none)
  std::string x_label;      ///< under the x axis
  std::string y_label;      ///< left of the y axis (written horizontally above it)
  bool log_y = false;       ///< logarithmic y axis (all y - error must then be > 0)
  bool markers = true;      ///< draw a dot at each point
  /// Error naming the field, value and rule.
  Status validate() const;
};

/// One named series; `errors` empty or one half-width per point.
struct PlotSeries {
  std::string name;
  std::vector<double> xs, ys, errors;
  Rgb color;
};

class LinePlot {
 public:
  /// Throws std::invalid_argument when `options.validate()` fails.
  explicit LinePlot(LinePlotOptions options = {});

  /// Adds a series; error when sizes differ, a value is not finite, an error bar is negative, or (log_y) a
  /// value is not positive. Colours cycle through a 10-colour palette.
  Status add_series(std::string name, std::vector<double> xs, std::vector<double> ys,
                    std::vector<double> errors = {});

  /// Renders the chart (BGR). With no series, draws empty axes over [0, 1].
  cv::Mat render() const;
  /// Renders and writes atomically.
  Status save_png(const std::filesystem::path& path) const;

  /// Pixel position of data point (x, y) in the rendered image (for tests and annotations).
  cv::Point2d data_to_pixel(double x, double y) const;

  const std::vector<PlotSeries>& series() const { return series_; }

 private:
  struct Frame {
    double x0, x1, y0, y1;   // data range (y in log10 when log_y)
    cv::Rect area;           // plot area in pixels
  };
  Frame frame() const;

  LinePlotOptions options_;
  std::vector<PlotSeries> series_;
};

}  // namespace fs::viz
