#pragma once
/// \file
/// A picture of robot trajectories in the arena, readable from 2 to 64 robots (issue 26): one
/// path per robot from its start (a ring) to its end (a filled disc with the robot's number
/// beside it), each robot its own colour (hues spread by the golden angle, lightness alternating,
/// so that neighbours in number differ); the goal sets as crosses in the success radius, one
/// colour a set; a killed robot's end drawn as a black × where it stopped; a goal allocated again
/// drawn with an orange ring, and the path of the robot that took it over thick and dashed. The
/// legend says what the marks mean (one entry a kind of mark, never one a robot). The picture
/// grows with the team (500 px of arena up to 16 robots, 800 px from 17). Plain data in, so that
/// viz/ depends on nothing but core.

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace coral::viz {

/// What to draw.
struct TrajectoryFigure {
  std::string title;
  double arena_width = 400.0, arena_height = 400.0;
  /// One polyline of (x, y) arena points per robot (robot k's number is k).
  std::vector<std::vector<std::pair<double, double>>> paths;
  /// Named goal sets, e.g. {"landmark", points}, {"station", points}.
  std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> goals;
  /// Robots whose container was killed (their path ends where they stopped).
  std::vector<int> killed;
  /// Goals of the first set allocated again after a robot was lost, and the robots that took
  /// them over.
  std::vector<int> reallocated_goals, takeover_robots;
};

/// Writes the figure to `path` (.png or .svg); throws core::Error naming the file on failure.
void render_trajectories(const std::filesystem::path& path, const TrajectoryFigure& figure);

/// Robot k's colour (red, green, blue in 0 … 1): 64 distinct ones.
std::array<double, 3> robot_colour(int k);

}  // namespace coral::viz
