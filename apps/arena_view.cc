#include "apps/arena_view.h"

#include <cmath>

namespace coral::apps {

namespace {

// Every robot with its agent's state (and, in the fleet, the goal it was allocated).
void add_robots(web::ArenaSnapshot& frame, const robots::agents::MissionSnapshot& s) {
  for (std::size_t r = 0; r < s.positions.size(); ++r) {
    const int goal = r < s.goal_of.size() ? s.goal_of[r] : -1;
    frame.robots.push_back({.id = "robot" + std::to_string(r),
                            .x = s.positions[r].x,
                            .y = s.positions[r].y,
                            .heading_degrees = static_cast<double>(s.headings[r]),
                            .state = s.states[r],
                            .agent = "robot" + std::to_string(r) + "@coral",
                            .color = "",
                            .goal = goal >= 0 ? "goal" + std::to_string(goal) : "",
                            .took_over = r < s.took_over.size() && s.took_over[r] != 0});
  }
}

// The fleet's frame: its goals (covered by any robot), each robot with its allocated goal.
web::ArenaSnapshot fleet_frame(const robots::agents::MissionSnapshot& s, const std::string& what) {
  web::ArenaSnapshot frame;
  frame.bounds = {0, 0, 400, 400};
  int covered_goals = 0;
  for (std::size_t k = 0; k < s.landmarks.size(); ++k) {
    bool covered = false;
    for (const auto& p : s.positions)
      covered = covered || std::hypot(p.x - s.landmarks[k].x, p.y - s.landmarks[k].y) < 5;
    covered_goals += covered;
    frame.goals.push_back({.id = "goal" + std::to_string(k),
                           .x = s.landmarks[k].x,
                           .y = s.landmarks[k].y,
                           .radius = 5,
                           .covered = covered});
  }
  frame.title = what + ": the fleet, " + std::to_string(covered_goals) + " of " +
                std::to_string(s.landmarks.size()) +
                " goals held, t = " + std::to_string(static_cast<int>(s.time)) + " s";
  add_robots(frame, s);
  return frame;
}

}  // namespace

web::ArenaSnapshot arena_frame(const robots::agents::MissionSnapshot& s, const std::string& what) {
  if (s.fleet) return fleet_frame(s, what);
  web::ArenaSnapshot frame;
  bool returning = false;
  for (const auto& state : s.states) returning = returning || state == "TO_STATION";
  frame.title = what + ": " + (returning ? "back to the stations" : "to the landmarks") +
                ", t = " + std::to_string(static_cast<int>(s.time)) + " s";
  frame.bounds = {0, 0, 400, 400};
  auto add_goals = [&](const std::vector<robots::sim::Vec2>& goals, const std::string& name) {
    for (std::size_t k = 0; k < goals.size(); ++k) {
      bool covered = false;  // SPEC §4: a robot within distance < 5
      for (const auto& p : s.positions)
        covered = covered || std::hypot(p.x - goals[k].x, p.y - goals[k].y) < 5;
      frame.goals.push_back({.id = name + "-" + std::to_string(k + 1),
                             .x = goals[k].x,
                             .y = goals[k].y,
                             .radius = 5,
                             .covered = covered});
    }
  };
  add_goals(s.landmarks, "landmark");
  add_goals(s.stations, "station");
  add_robots(frame, s);
  return frame;
}

}  // namespace coral::apps
