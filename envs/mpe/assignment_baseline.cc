#include "envs/mpe/assignment_baseline.h"

#include <cmath>

#include "core/error.h"

namespace coral::envs::mpe {

int AssignmentBaseline::landmark_of(int agent) const {
  if (agent < 0 || static_cast<std::size_t>(agent) >= landmark_of_.size())
    throw core::Error("assignment baseline: no landmark assigned to agent " +
                          std::to_string(agent) + " (" + std::to_string(landmark_of_.size()) +
                          " agents assigned)",
                      "ask after the baseline has chosen actions for a reset state");
  return landmark_of_[static_cast<std::size_t>(agent)];
}

void AssignmentBaseline::operator()(const Env& env, std::span<int> actions) {
  const int n = env.num_agents();
  const WorldSpec& spec = env.world().spec();
  const int landmarks = spec.entities.size() > static_cast<std::size_t>(n)
                            ? static_cast<int>(spec.entities.size()) - n
                            : 0;
  if (landmarks < n)
    throw core::Error("assignment baseline: " + std::to_string(n) + " agents but " +
                          std::to_string(landmarks) + " landmarks",
                      "it plays simple_spread, one landmark per agent");
  if (actions.size() != static_cast<std::size_t>(n))
    throw core::Error("assignment baseline: one action per agent (" + std::to_string(n) +
                      "), not " + std::to_string(actions.size()));
  if (env.steps() == 0 || landmark_of_.size() != static_cast<std::size_t>(n)) {
    costs_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(landmarks));
    for (int i = 0; i < n; ++i) {
      const Vec2 p = env.position(i);
      for (int j = 0; j < landmarks; ++j) {
        const Vec2 l = env.position(n + j);
        costs_[static_cast<std::size_t>(i * landmarks + j)] = std::hypot(p.x - l.x, p.y - l.y);
      }
    }
    landmark_of_ = solver_.solve(costs_, n, landmarks).column_of_row;
  }
  const double dt = spec.dt, keep = 1 - spec.damping;
  for (int i = 0; i < n; ++i) {
    const EntitySpec& agent = spec.entities[static_cast<std::size_t>(i)];
    const Vec2 goal = env.position(n + landmark_of_[static_cast<std::size_t>(i)]);
    const Vec2 p0 = env.position(i), v0 = env.velocity(i);
    int best = 0;
    double best_distance = 0;
    for (int a = 0; a < 5; ++a) {
      const double ax = kDiscreteUx[a] * agent.accel / agent.mass * dt,
                   ay = kDiscreteUy[a] * agent.accel / agent.mass * dt;
      Vec2 p = p0, v = v0;
      for (int s = 0; s < kLookahead; ++s) {  // the action now, then coasting
        p = {p.x + v.x * dt, p.y + v.y * dt};
        v = s == 0 ? Vec2{v.x * keep + ax, v.y * keep + ay} : Vec2{v.x * keep, v.y * keep};
      }
      const double d = std::hypot(p.x - goal.x, p.y - goal.y);
      if (a == 0 || d < best_distance) {
        best = a;
        best_distance = d;
      }
    }
    actions[static_cast<std::size_t>(i)] = best;
  }
}

}  // namespace coral::envs::mpe
