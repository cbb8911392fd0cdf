#include "apps/arena_view.h"

#include <cmath>

namespace coral::apps {

web::ArenaSnapshot arena_frame(const robots::agents::MissionSnapshot& s, const std::string& what) {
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
  for (std::size_t r = 0; r < s.positions.size(); ++r) {
    frame.robots.push_back({.id = "robot" + std::to_string(r),
                            .x = s.positions[r].x,
                            .y = s.positions[r].y,
                            .heading_degrees = static_cast<double>(s.headings[r]),
                            .state = s.states[r],
                            .agent = "robot" + std::to_string(r) + "@coral",
                            .color = ""});
  }
  return frame;
}

}  // namespace coral::apps
