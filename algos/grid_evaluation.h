#pragma once
/// \file
/// Evaluation of a fixed action rule on the gridworld: success and obstacle rates, steps, and how
/// close the trajectories pass to the obstacle (the thesis' Sarsa-versus-Q-learning finding).

#include <cmath>
#include <cstdint>
#include <functional>

#include "core/rng.h"
#include "envs/gridworld/gridworld.h"

namespace coral::algos {

struct GridEvaluation {
  int episodes = 0;
  double success_rate = 0.0;        ///< reached the goal
  double obstacle_rate = 0.0;       ///< entered the obstacle
  double timeout_rate = 0.0;        ///< cut by the cap
  double mean_steps = 0.0;          ///< over all episodes
  double mean_steps_to_goal = 0.0;  ///< over successful episodes (0 if none)
  /// Mean over episodes of the smallest Euclidean distance between agent and obstacle.
  double mean_closest_obstacle_distance = 0.0;
  std::vector<int> steps;     ///< per episode
  std::vector<int> outcomes;  ///< per episode: 1 goal, −1 obstacle, 0 cap
};

/// Runs `episodes` episodes from the world's start cell, choosing actions with
/// `choose(state, rng)`.
inline GridEvaluation evaluate_on_grid(envs::GridWorld& world, int episodes, std::uint64_t seed,
                                       const std::function<int(int, core::Rng&)>& choose) {
  GridEvaluation result;
  result.episodes = episodes;
  core::Rng rng = core::Rng::stream(seed, "evaluation-policy");
  const envs::Cell obstacle = world.config().obstacle;
  auto distance = [&](int state) {
    const envs::Cell c = world.cell_of(state);
    return std::hypot(c.i - obstacle.i, c.j - obstacle.j);
  };
  const std::uint64_t env_seed = core::Rng::stream(seed, "evaluation-env").next();
  double steps_to_goal = 0;
  int goals = 0, obstacles = 0;
  for (int e = 0; e < episodes; ++e) {
    int state = e == 0 ? world.reset(env_seed) : world.reset();
    double closest = distance(state);
    int outcome = 0;
    for (;;) {
      const auto step = world.step(choose(state, rng));
      state = step.observation;
      closest = std::min(closest, distance(state));
      if (step.terminated) {
        outcome = state == world.goal_state() ? 1 : -1;
        break;
      }
      if (step.truncated) break;
    }
    result.steps.push_back(world.steps());
    result.outcomes.push_back(outcome);
    result.mean_steps += world.steps();
    result.mean_closest_obstacle_distance += closest;
    if (outcome == 1) {
      ++goals;
      steps_to_goal += world.steps();
    }
    obstacles += outcome == -1;
  }
  if (episodes > 0) {
    result.success_rate = static_cast<double>(goals) / episodes;
    result.obstacle_rate = static_cast<double>(obstacles) / episodes;
    result.timeout_rate = 1.0 - result.success_rate - result.obstacle_rate;
    result.mean_steps /= episodes;
    result.mean_closest_obstacle_distance /= episodes;
  }
  result.mean_steps_to_goal = goals ? steps_to_goal / goals : 0.0;
  return result;
}

}  // namespace coral::algos
