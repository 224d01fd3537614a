#pragma once
/// @file
/// Line plots straight from a CSV table (e.g. an experiment's results: `activation,hidden,mse,mse_std`), for
/// `fs_view plot` and scripts. Each y column is a series, or, with a group column, each distinct group value
/// is a series of the (single) y column. Points are sorted by x within a series.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/viz/line_plot.h"

namespace fs::viz {

struct PlotTableSpec {
  std::string x;                    ///< x column (numbers)
  std::vector<std::string> ys;      ///< y column(s) (numbers); at least one
  std::optional<std::string> err;   ///< error-bar column (half-widths), only with a single y
  std::optional<std::string> group; ///< series per distinct value of this column, only with a single y
  LinePlotOptions plot;             ///< size, title, labels (x/y labels default to the column names), log_y
};

/// Builds the plot; errors name the file line and column ("line 4: expected a finite number for mse, got ''").
Result<LinePlot> plot_csv_table(std::string_view csv, const PlotTableSpec& spec);

}  // namespace fs::viz
