#include "envs/arena/arena.h"

#include <cmath>

namespace coral::envs {

CoverageConfig thesis_arena(ArenaTask task) {
  CoverageConfig c;
  c.name = "arena-" + arena_task_name(task);
  c.width = 400;
  c.height = 400;
  c.move = 4;
  c.num_agents = 2;
  const std::vector<Point> stations = {{100, 100}, {100, 300}};
  const std::vector<Point> landmarks = {{200, 200}, {300, 200}};
  c.goals = task == ArenaTask::kLandmarks ? landmarks : stations;
  c.starts = stations;  // the fallback of a bad random start
  c.random_start = true;
  c.step_reward = -0.1;
  c.success_reward = 100.0;
  c.collision_reward = -1000.0;
  c.success_distance = 5.0;
  c.collision_distance = 10.0;
  c.max_steps = 3000;
  return c;
}

CoverageConfig arena_for(ArenaTask task, int robots) {
  CoverageConfig config = thesis_arena(task);
  if (robots == 2) return config;
  config.num_agents = robots;
  std::vector<Point> landmarks, stations;
  if (robots < 5) {
    for (int k = 0; k < robots; ++k) {
      const double f = robots > 1 ? static_cast<double>(k) / (robots - 1) : 0.5;
      landmarks.push_back({static_cast<int>(std::lround(200 + 100 * f)), 200});
      stations.push_back({100, static_cast<int>(std::lround(100 + 200 * f))});
    }
  } else {
    const int s = kArenaGridSpacing, columns = static_cast<int>(std::ceil(std::sqrt(robots)));
    const int rows = (robots + columns - 1) / columns;
    const int x0 = (config.width - ((columns - 1) * s + s / 2)) / 2;
    const int y0 = (config.height - ((rows - 1) * s + s / 2)) / 2;
    for (int k = 0; k < robots; ++k) {
      const Point station{x0 + (k % columns) * s, y0 + (k / columns) * s};
      stations.push_back(station);
      landmarks.push_back({station.x + s / 2, station.y + s / 2});
    }
  }
  config.goals = task == ArenaTask::kLandmarks ? landmarks : stations;
  config.starts = stations;
  config.validate();
  return config;
}

ArenaTask arena_task_from_name(const std::string& name) {
  if (name == "landmarks") return ArenaTask::kLandmarks;
  if (name == "stations") return ArenaTask::kStations;
  throw core::Error("unknown arena task \"" + name + "\"", "use landmarks or stations");
}

std::string arena_task_name(ArenaTask task) {
  return task == ArenaTask::kLandmarks ? "landmarks" : "stations";
}

}  // namespace coral::envs
