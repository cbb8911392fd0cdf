#include "envs/arena/arena.h"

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

ArenaTask arena_task_from_name(const std::string& name) {
  if (name == "landmarks") return ArenaTask::kLandmarks;
  if (name == "stations") return ArenaTask::kStations;
  throw core::Error("unknown arena task \"" + name + "\"", "use landmarks or stations");
}

std::string arena_task_name(ArenaTask task) {
  return task == ArenaTask::kLandmarks ? "landmarks" : "stations";
}

}  // namespace coral::envs
