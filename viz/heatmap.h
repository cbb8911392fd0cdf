#pragma once
/// \file
/// Figures drawn with cairo, to PNG or SVG (chosen by the file's extension): a value heat map of
/// a grid with one arrow per cell (the analogue of the thesis' Figs 2.3–2.9).

#include <filesystem>
#include <string>
#include <vector>

#include "viz/figure.h"

namespace coral::viz {

/// A rows × cols grid to draw; row 0 is drawn at the top (the layout of the thesis' tables).
struct GridPicture {
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< row-major; drawn as colours (empty: no colours)
  std::vector<int> arrows;     ///< row-major action per cell, −1 for none (empty: no arrows)
  /// Direction of each action on the picture as (d_row, d_col): the gridworld's +i, +j, −i, −j.
  std::vector<std::pair<int, int>> action_directions = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::vector<std::pair<int, std::string>> labels;  ///< cell index → text (e.g. "G", "X")
  std::string title;
  std::string row_axis = "i";
  std::string col_axis = "j";
};

/// Writes `picture` to `path` (.png or .svg); throws `core::Error` for another extension or an
/// I/O failure.
void write_grid_picture(const GridPicture& picture, const std::filesystem::path& path);

}  // namespace coral::viz
