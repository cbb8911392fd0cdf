#include "apps/fleet_task.h"

#include <charconv>
#include <cmath>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "envs/arena/arena.h"
#include "policy/policy_file.h"

namespace coral::apps {

std::shared_ptr<const policy::FleetPolicy> load_fleet_policy(const std::string& path) {
  if (!path.empty())
    return std::make_shared<policy::FleetPolicy>(
        policy::read_fleet_policy(policy::read_policy_file(path)));
  const std::string source = "the built-in fleet policy (data/policies/fleet_assigned.json)";
  core::Json json;
  try {
    json = core::Json::parse(embedded_fleet_policy());
  } catch (const std::exception& e) {
    throw core::Error(source + " is not JSON: " + e.what(), "rebuild coral");
  }
  return std::make_shared<policy::FleetPolicy>(
      policy::read_fleet_policy(policy::policy_from_json(json, source)));
}

robots::agents::SharedTasks thesis_shared_tasks(const std::string& path, int robots) {
  robots::agents::SharedTasks tasks;
  tasks.policy = load_fleet_policy(path);
  auto points = [robots](envs::ArenaTask task) {
    std::vector<policy::XY> out;
    for (const auto& g : envs::arena_for(task, robots).goals) out.push_back({1.0 * g.x, 1.0 * g.y});
    return out;
  };
  tasks.landmarks = points(envs::ArenaTask::kLandmarks);
  tasks.stations = points(envs::ArenaTask::kStations);
  return tasks;
}

robots::agents::FleetTask::Kill parse_kill(const std::string& text, int robots) {
  const auto at = text.find('@');
  auto bad = [&](const std::string& why) {
    return CLI::ValidationError(
        "--kill", "\"" + text + "\": " + why + " (give ROBOT@SECONDS, e.g. robot3@5)");
  };
  if (at == std::string::npos) throw bad("no '@'");
  std::string robot = text.substr(0, at);
  if (robot.rfind("robot", 0) == 0) robot = robot.substr(5);
  int index = -1;
  const auto [end, error] = std::from_chars(robot.data(), robot.data() + robot.size(), index);
  if (robot.empty() || error != std::errc() || end != robot.data() + robot.size())
    throw bad("\"" + text.substr(0, at) + "\" is not a robot (robotK or K)");
  if (index < 0 || index >= robots)
    throw bad("there is no robot " + std::to_string(index) + ": the fleet has robots 0 … " +
              std::to_string(robots - 1));
  const std::string when = text.substr(at + 1);
  double seconds = -1;
  const auto [tail, e2] = std::from_chars(when.data(), when.data() + when.size(), seconds);
  if (when.empty() || e2 != std::errc() || tail != when.data() + when.size() ||
      !std::isfinite(seconds) || seconds < 0)
    throw bad("\"" + when + "\" is not a time in seconds ≥ 0");
  return {index, seconds};
}

void set_fleet_task(robots::agents::MissionConfig& config,
                    std::shared_ptr<const policy::FleetPolicy> policy, int goals,
                    const std::vector<std::string>& kills) {
  const auto& spec = policy->spec();
  // Goals far enough apart that a robot holding its goal never bars the last move onto the
  // next one with the platform's shield (2 × success distance + its clearance), starts a
  // collision distance and a move apart.
  const robots::agents::FleetRobotConfig robot;
  const double clearance = spec.collision_distance + spec.move + robot.shield.margin;
  auto layout = robots::agents::draw_fleet_layout(
      config.robots, goals, config.seed, 2 * spec.success_distance + clearance + 2,
      spec.collision_distance + 2 * spec.move, 10, spec.side);
  robots::agents::FleetTask task;
  task.goals = layout.goals;
  task.policy = std::move(policy);
  task.robot = robot;
  for (const auto& k : kills) task.kills.push_back(parse_kill(k, config.robots));
  config.starts = layout.starts;
  config.fleet = std::move(task);
}

}  // namespace coral::apps
