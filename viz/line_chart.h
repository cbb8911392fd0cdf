#pragma once
/// \file
/// Line charts with error bars (the thesis' Fig 3.2: the mean ± standard deviation of the
/// return per block of episodes, one curve per method), to PNG or SVG.

#include <filesystem>
#include <string>
#include <vector>

namespace coral::viz {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> error;  ///< half-height of the error bar per point (empty: none)
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  /// Clip the y axis to [y_min, y_max] when y_min < y_max (bars beyond are cut at the edge).
  double y_min = 0.0, y_max = 0.0;
};

/// Writes `chart` to `path` (.png or .svg); throws `core::Error` on a bad extension or I/O error.
void write_line_chart(const LineChart& chart, const std::filesystem::path& path);

}  // namespace coral::viz
