#pragma once
/// \file
/// Episodes of simple_spread with a given policy, and what the field reports of them: the mean
/// per-agent return over the episode (25 steps) and the share of landmarks occupied at its end
/// (the closest agent within 0.1), with the two parts of the return: collisions and distances.

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/rng.h"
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
/// Chooses the world's continuous action (world().action_width() numbers, each in [0, 1]) for a
/// scenario with continuous_actions.
using ContinuousPolicy = std::function<void(const Env& env, std::span<float> actions)>;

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

/// What `play_scenario` measured, for any scenario: each agent's mean return per episode and the
/// mean episode length (shorter than max_cycles where the scenario terminates).
struct ScenarioPlayResult {
  int episodes = 0;
  std::vector<double> returns;  ///< per agent
  double steps = 0;
};

/// The first episode of a `play_scenario`, for drawing it: every entity's position per frame
/// (reset, then each step; NaN where the scenario hides it), its size and colour, and what each
/// agent says per frame (the index of its loudest word, −1 for silence).
struct SceneTrace {
  std::vector<std::vector<Vec2>> entities;  ///< per frame, per entity
  std::vector<std::vector<int>> words;      ///< per frame, per agent
  std::vector<double> sizes;
  std::vector<std::vector<Colour>> colours;  ///< per frame, per entity
  std::vector<double> returns;               ///< per frame, the mean per-agent return so far
};

/// Plays `episodes` episodes of `scenario` (discrete actions), episode k reset with a seed drawn
/// from `seed`; records the first one into `trace` when given.
ScenarioPlayResult play_scenario(std::shared_ptr<const Scenario> scenario,
                                 const DiscretePolicy& policy, int episodes, std::uint64_t seed,
                                 SceneTrace* trace = nullptr);

/// The same with continuous actions (a scenario with continuous_actions; throws core::Error for
/// one without, and play_scenario of a DiscretePolicy for one with).
ScenarioPlayResult play_scenario(std::shared_ptr<const Scenario> scenario,
                                 const ContinuousPolicy& policy, int episodes, std::uint64_t seed,
                                 SceneTrace* trace = nullptr);

/// Uniform random discrete actions, each agent over its own choices.
DiscretePolicy random_policy(core::Rng& rng);
/// A discrete policy on a scenario with continuous_actions: each agent's choice as the one-hot
/// continuous action that moves and speaks the same (movement k → number k, word w → the word's
/// number w: the same forces and communication to the bit, world.h).
ContinuousPolicy one_hot_policy(const Scenario& scenario, DiscretePolicy discrete);
/// Uniform random continuous actions, every number in [0, 1].
ContinuousPolicy random_continuous_policy(core::Rng& rng);

/// Each role's mean return per agent per episode, by role name.
std::map<std::string, double> returns_per_role(const Scenario& scenario,
                                               const ScenarioPlayResult& result);

}  // namespace coral::envs::mpe
