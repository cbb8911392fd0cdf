// The trajectory picture at 64 robots (issue 26): 64 distinct colours, neighbours in number far
// apart; the picture sized for the team; a killed robot's black × where it stopped and the orange
// ring of a goal allocated again, read back from the PNG.

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "viz/trajectory.h"

namespace coral::viz {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(TrajectoryFigure, SixtyFourRobotsHaveDistinctColours) {
  double nearest = 1e9, nearest_neighbour = 1e9;
  for (int a = 0; a < 64; ++a) {
    for (int b = a + 1; b < 64; ++b)
      nearest = std::min(nearest, distance(robot_colour(a), robot_colour(b)));
    if (a > 0)
      nearest_neighbour =
          std::min(nearest_neighbour, distance(robot_colour(a - 1), robot_colour(a)));
    for (double c : robot_colour(a)) EXPECT_TRUE(c >= 0 && c <= 1);
  }
  EXPECT_GT(nearest, 0.02);
  EXPECT_GT(nearest_neighbour, 0.3);
}

TEST(TrajectoryFigure, KilledRobotsAndGoalsAllocatedAgainAreMarked) {
  TrajectoryFigure f;
  f.title = "64 robots";
  std::vector<std::pair<double, double>> goals;
  for (int k = 0; k < 64; ++k) {
    const double x = 40 + 45 * (k % 8), y = 40 + 45 * (k / 8);
    f.paths.push_back({{x, y}, {x + 10, y}, {x + 10, y + 10}});
    goals.push_back({x + 20, y + 20});
  }
  f.goals = {{"goal", goals}};
  f.killed = {11};
  f.reallocated_goals = {20};
  f.takeover_robots = {21};
  const auto file = std::filesystem::temp_directory_path() / "coral_trajectory_test.png";
  render_trajectories(file, f);
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int width = cairo_image_surface_get_width(s), stride = cairo_image_surface_get_stride(s);
  EXPECT_EQ(width, 900);  // 800 px of arena from 17 robots on, and the margins
  const unsigned char* data = cairo_image_surface_get_data(s);
  // Pixel (x, y) of the picture as (red, green, blue), 0 … 255.
  auto pixel = [&](int x, int y) {
    const auto* p = data + y * stride + 4 * x;  // ARGB32, little-endian: B G R A
    return std::array<int, 3>{p[2], p[1], p[0]};
  };
  const double scale = 2.0;  // 800 px for 400 units
  auto px = [&](double x) { return static_cast<int>(std::lround(50 + x * scale)); };
  auto py = [&](double y) { return static_cast<int>(std::lround(50 + (400 - y) * scale)); };
  const auto end = f.paths[11].back();
  const auto dark = pixel(px(end.first), py(end.second));  // the middle of the black ×
  EXPECT_LT(dark[0] + dark[1] + dark[2], 120) << dark[0] << " " << dark[1] << " " << dark[2];
  // The orange ring around goal 20, 5 units + 5 px from its centre.
  int orange = 0;
  const auto goal = goals[20];
  for (int a = 0; a < 360; a += 10) {
    const double r = 5 * scale + 5;
    const auto c =
        pixel(px(goal.first) + static_cast<int>(std::lround(r * std::cos(a * M_PI / 180))),
              py(goal.second) + static_cast<int>(std::lround(r * std::sin(a * M_PI / 180))));
    orange += c[0] > 200 && c[1] > 100 && c[1] < 180 && c[2] < 60;
  }
  EXPECT_GT(orange, 20);
  cairo_surface_destroy(s);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace coral::viz
