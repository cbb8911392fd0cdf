#include "envs/multigrid/multigrid.h"

#include <cmath>
#include <numbers>

namespace coral::envs {

CoverageConfig thesis_multigrid() {
  CoverageConfig c;
  c.name = "multigrid";
  c.width = 30;
  c.height = 30;
  c.move = 1;
  c.num_agents = 2;
  c.starts = {{7, 7}, {7, 21}};
  c.goals = {{14, 14}, {21, 14}};
  c.random_start = false;
  c.step_reward = -1.0;
  c.success_reward = 10.0;
  c.collision_reward = -100.0;
  c.success_distance = 2.0;
  c.collision_distance = 1.0;
  c.max_steps = 3000;
  return c;
}

CoverageConfig multigrid(int num_agents, int rows, int cols) {
  CoverageConfig c = thesis_multigrid();
  c.width = rows;
  c.height = cols;
  c.num_agents = num_agents;
  c.starts.clear();
  c.random_start = true;
  c.goals.clear();
  const double cx = (rows + 1) / 2.0, cy = (cols + 1) / 2.0, radius = std::min(rows, cols) / 4.0;
  for (int k = 0; k < num_agents; ++k) {
    const double angle = 2 * std::numbers::pi * k / num_agents;
    c.goals.push_back({static_cast<int>(std::lround(cx + radius * std::cos(angle))),
                       static_cast<int>(std::lround(cy + radius * std::sin(angle)))});
  }
  c.validate();
  return c;
}

}  // namespace coral::envs
