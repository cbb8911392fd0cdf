#pragma once
/// \file
/// A picture of robot trajectories in the arena: one coloured path per robot from its start
/// (a circle) to its end (a filled disc), with the goals drawn as labelled crosses. Plain data
/// in, so that viz/ depends on nothing but core.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace coral::viz {

/// What to draw.
struct TrajectoryFigure {
  std::string title;
  double arena_width = 400.0, arena_height = 400.0;
  /// One polyline of (x, y) arena points per robot.
  std::vector<std::vector<std::pair<double, double>>> paths;
  std::vector<std::string> path_labels;  ///< legend, one per path (may be empty)
  /// Named goal sets, e.g. {"landmark", points}, {"station", points}.
  std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> goals;
};

/// Writes the figure to `path` (.png or .svg); throws core::Error naming the file on failure.
void render_trajectories(const std::filesystem::path& path, const TrajectoryFigure& figure);

}  // namespace coral::viz
