#pragma once
/// \file
/// Episodes of simple_spread with a given policy, and what the field reports of them: the mean
/// per-agent return over the episode (25 steps) and the share of landmarks occupied at its end
/// (the closest agent within 0.1), with the two parts of the return: collisions and distances.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "envs/mpe/env.h"
#include "envs/mpe/simple_spread.h"

namespace coral::envs::mpe {

/// What `play` measured.
struct PlayResult {
  int episodes = 0;
  double mean_return = 0.0;  ///< per agent, per episode
  double occupied = 0.0;     ///< landmarks occupied at the end, 0..1
  /// Per agent, per episode: the other agents it touched, summed over the steps (simple_spread's
  /// local reward is −1 for each, so the mean return is −(local_ratio·this + (1 − local_ratio)·
  /// the summed landmark distances)).
  double collisions = 0.0;
  double final_distance = 0.0;  ///< per landmark, at the end: the distance of its closest agent
};

/// Chooses every agent's discrete action (0..4) for the state `env` is in.
using DiscretePolicy = std::function<void(const Env& env, std::span<int> actions)>;

/// The first episode of a `play`, for drawing it: the agents' positions after the reset and
/// after every step, the landmarks, the team's return (per agent) so far at each of them.
struct EpisodeTrace {
  std::vector<std::vector<Vec2>> agents;  ///< per frame (reset, then each step), per agent
  std::vector<Vec2> landmarks;
  std::vector<double> returns;  ///< per frame, the mean per-agent return so far
};

/// Plays `episodes` episodes, episode k reset with a seed drawn from `seed`; records the first
/// one into `trace` when given.
PlayResult play(const SpreadConfig& config, const DiscretePolicy& policy, int episodes,
                std::uint64_t seed, EpisodeTrace* trace = nullptr);

}  // namespace coral::envs::mpe
