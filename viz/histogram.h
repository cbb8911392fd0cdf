#pragma once
/// \file
/// A histogram drawn with cairo to PNG or SVG (by the file's extension): the distribution of
/// the steps to the goal over evaluation episodes (the thesis' Figs 2.10, 2.12, 2.13).

#include <filesystem>
#include <string>
#include <vector>

namespace coral::viz {

struct Histogram {
  std::vector<double> values;  ///< one per sample (e.g. steps of each successful episode)
  int bins = 30;
  std::string title;
  std::string x_label = "steps to the goal";
  std::string y_label = "fraction of episodes";
  /// Samples not shown (e.g. episodes that never reached the goal), stated under the title.
  int left_out = 0;
};

/// Writes `histogram` to `path` (.png or .svg); throws `core::Error` naming the problem.
void write_histogram(const Histogram& histogram, const std::filesystem::path& path);

}  // namespace coral::viz
