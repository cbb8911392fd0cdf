#pragma once
/// \file
/// N agents on a rectangle of integer positions must cover N goals (each agent near a different
/// goal) without colliding: the two-agent gridworld of thesis §3.2 (SPEC §3) and the benchmark
/// arena of thesis §5.1 (SPEC §4) are two configurations of this one environment
/// (envs/multigrid/multigrid.h, envs/arena/arena.h), generalised to N agents and any goals.
///
/// Each step the agents move in order (agent 1 first); an action moves `move` units along
/// +x, +y, −x, −y (the thesis' action order, x the first coordinate), and a move that would
/// leave the rectangle is not made. Every agent receives the same team reward: `step_reward`,
/// or `success_reward` (terminal) when every agent is within distance < `success_distance` of a
/// different goal (any assignment), or `collision_reward` (terminal) when two agents are closer
/// than `collision_distance` — the collision check comes last and overrides success. Episodes
/// are capped at `max_steps` (truncation).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "rl/parallel_env.h"
#include "rl/spaces.h"

namespace coral::envs {

/// An integer position (x, y), both 1-based.
struct Point {
  int x = 1;
  int y = 1;
  friend bool operator==(const Point&, const Point&) = default;
};

/// The agents' positions, agent 1 first.
using Positions = std::vector<Point>;

inline double distance(Point a, Point b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

struct CoverageConfig {
  std::string name = "multigrid";
  int width = 30;   ///< x in 1..width
  int height = 30;  ///< y in 1..height
  int move = 1;
  std::vector<Point> goals;
  /// Fixed starts, one per agent. With `random_start`, they are the fallback when a random
  /// start puts an agent on a goal or two agents on one cell (SPEC §4); without fixed starts
  /// such a random start is drawn again.
  std::vector<Point> starts;
  bool random_start = false;
  int num_agents = 2;
  double step_reward = -1.0;
  double success_reward = 10.0;
  double collision_reward = -100.0;
  double success_distance = 2.0;    ///< success when distance < this
  double collision_distance = 1.0;  ///< collision when distance < this (1: the same cell)
  int max_steps = 3000;

  /// Throws `core::Error` naming the field that is wrong.
  void validate() const;
  core::Json to_json() const;
  static CoverageConfig from_json(const core::Json& json);
  /// The largest distance between two positions, √((w−1)² + (h−1)²) (the critic's d_max).
  double max_distance() const;
};

class CoverageWorld {
 public:
  using Observation = Positions;

  explicit CoverageWorld(CoverageConfig config);

  const Positions& reset(std::uint64_t seed) {
    rng_ = core::Rng::stream(seed, "coverage-world");
    return reset();
  }
  const Positions& reset();
  /// Starts an episode from given positions (tests, evaluation from chosen starts).
  const Positions& reset_to(const Positions& positions);

  const rl::ParallelStep<Positions>& step(std::span<const int> actions);

  int num_agents() const { return config_.num_agents; }
  rl::DiscreteSpace action_space(int /*agent*/) const { return {4}; }
  bool contains(const Positions& positions) const;
  int steps() const { return steps_; }
  int max_steps() const { return config_.max_steps; }
  const Positions& positions() const { return step_.observation; }
  const std::vector<Point>& goals() const { return config_.goals; }
  const CoverageConfig& config() const { return config_; }

  /// Whether every agent is within the success distance of a different goal.
  bool covered(const Positions& positions) const;
  /// Whether two agents are closer than the collision distance.
  bool collided(const Positions& positions) const;
  /// Set after each step: how the episode ended (0 running or cut by the cap, 1 success,
  /// −1 collision).
  int outcome() const { return outcome_; }

 private:
  bool valid_start(const Positions& positions) const;

  CoverageConfig config_;
  core::Rng rng_;
  rl::ParallelStep<Positions> step_;
  int steps_ = 0;
  int outcome_ = 0;
  // Scratch for the matching in covered() (no allocation per step).
  mutable std::vector<int> match_of_goal_;
  mutable std::vector<char> visited_;
};

}  // namespace coral::envs
