#pragma once
// PNG line plots of CSV curves, drawn by gnuplot (installed by scripts/install-deps.sh).
// A missing gnuplot is not fatal: the CSV is the result, the PNG a view of it.
#include <string>
#include <vector>

namespace rockdem::io {

struct PlotSeries {
  int x_column;  ///< 1-based CSV column
  int y_column;
  std::string title;
  bool right_axis = false;  ///< plot against the y2 axis
  /// Optional gnuplot `using` expressions replacing the scaled columns, e.g. "($1 < 0.1 ? $2 :
  /// 1/0)".
  std::string x_expression, y_expression;
  bool points = false;  ///< draw points instead of lines
};

struct PlotSpec {
  std::string csv_path;
  std::string png_path;
  std::string title;
  std::string x_label, y_label, y2_label;
  double x_scale = 1.0, y_scale = 1.0, y2_scale = 1.0;  ///< multiply data for display units
  bool equal_axes = false;       ///< same scale on x and y (maps of positions)
  std::string x_range, y_range;  ///< gnuplot ranges such as "-10:10" (display units); empty: auto
  std::vector<PlotSeries> series;
};

/// Returns false (and leaves no PNG) if gnuplot is unavailable or fails.
bool plot_csv(const PlotSpec& spec);

}  // namespace rockdem::io
