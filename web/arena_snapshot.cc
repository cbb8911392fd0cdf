#include "web/arena_snapshot.h"

namespace coral::web {

nlohmann::json to_json(const ArenaSnapshot& snapshot) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& robot : snapshot.robots) {
    nlohmann::json r = {{"id", robot.id},       {"x", robot.x},         {"y", robot.y},
                        {"state", robot.state}, {"agent", robot.agent}, {"color", robot.color}};
    if (robot.heading_degrees) r["heading"] = *robot.heading_degrees;
    if (!robot.goal.empty()) r["goal"] = robot.goal;
    if (robot.took_over) r["took_over"] = true;
    robots.push_back(std::move(r));
  }
  nlohmann::json goals = nlohmann::json::array();
  for (const auto& goal : snapshot.goals) {
    goals.push_back({{"id", goal.id},
                     {"x", goal.x},
                     {"y", goal.y},
                     {"radius", goal.radius},
                     {"covered", goal.covered}});
  }
  const auto& b = snapshot.bounds;
  return {
      {"title", snapshot.title},
      {"bounds", {{"min_x", b.min_x}, {"min_y", b.min_y}, {"max_x", b.max_x}, {"max_y", b.max_y}}},
      {"robots", std::move(robots)},
      {"goals", std::move(goals)}};
}

}  // namespace coral::web
