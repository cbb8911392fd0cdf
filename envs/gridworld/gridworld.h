#pragma once
/// \file
/// The single-agent stochastic gridworld of the thesis §2.2 (SPEC §2): a rows × cols grid of
/// cells (i, j), 1-based, i the first coordinate (the row of the thesis' tables). Entering the
/// goal gives +1 and ends the episode, entering the obstacle gives −1 and ends it, every other
/// step gives 0. An action moves as intended with probability 1 − slip and to each perpendicular
/// side with probability slip/2; a move off the grid leaves the agent in place. Episodes are
/// capped at `max_steps` (truncation, not termination).
///
/// Actions (thesis order): 0 = +i, 1 = +j, 2 = −i, 3 = −j. States are `(i−1)·cols + (j−1)`.

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "rl/env.h"
#include "rl/spaces.h"
#include "rl/tabular_model.h"

namespace coral::envs {

/// A grid cell, 1-based.
struct Cell {
  int i = 1;
  int j = 1;
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// Configuration; the defaults are the thesis' gridworld.
struct GridWorldConfig {
  int rows = 30;
  int cols = 30;
  Cell start{5, 5};
  Cell goal{25, 25};
  Cell obstacle{15, 15};
  double goal_reward = 1.0;
  double obstacle_reward = -1.0;
  double step_reward = 0.0;
  /// Probability that the move goes sideways (half to each side); the thesis' 0.2.
  double slip = 0.2;
  int max_steps = 3000;
  /// Start each episode from a uniformly random non-terminal cell instead of `start`.
  bool random_start = false;

  /// Throws `core::Error` naming the field that is out of range.
  void validate() const;
  core::Json to_json() const;
  static GridWorldConfig from_json(const core::Json& json);
  /// The thesis' transfer setting: grid, start, goal, obstacle and cap scaled by `factor`.
  GridWorldConfig scaled(int factor) const;
};

/// The action names used in printed policies: +i, +j, −i, −j.
inline constexpr int kNumActions = 4;

class GridWorld {
 public:
  using Observation = int;
  using Action = int;

  explicit GridWorld(const GridWorldConfig& config = {});

  /// Seeds the environment's stream and starts an episode.
  int reset(std::uint64_t seed) {
    rng_ = core::Rng::stream(seed, "gridworld");
    return reset();
  }
  /// Starts the next episode on the current stream.
  int reset() {
    steps_ = 0;
    state_ = config_.random_start ? non_terminal_[rng_.below(non_terminal_.size())] : start_state_;
    return state_;
  }
  /// Starts an episode in a given non-terminal state.
  int reset_to(int state) {
    steps_ = 0;
    state_ = state;
    return state_;
  }

  rl::Step<int> step(int action) {
    const std::uint64_t r = rng_.next();
    const int direction = r < intended_threshold_ ? action
                          : r < side_threshold_   ? (action + 1) & 3
                                                  : (action + 3) & 3;
    state_ = next_[4 * state_ + direction];
    ++steps_;
    const bool terminated = terminal_[state_] != 0;
    return {state_, reward_[state_], terminated, !terminated && steps_ >= config_.max_steps};
  }

  rl::DiscreteSpace observation_space() const { return {num_states()}; }
  rl::DiscreteSpace action_space() const { return {kNumActions}; }
  int steps() const { return steps_; }
  int max_steps() const { return config_.max_steps; }
  int state() const { return state_; }

  const GridWorldConfig& config() const { return config_; }
  int rows() const { return config_.rows; }
  int cols() const { return config_.cols; }
  int num_states() const { return config_.rows * config_.cols; }
  int state_of(Cell cell) const { return (cell.i - 1) * config_.cols + (cell.j - 1); }
  Cell cell_of(int state) const { return {state / config_.cols + 1, state % config_.cols + 1}; }
  bool is_terminal(int state) const { return terminal_[state] != 0; }
  int goal_state() const { return state_of(config_.goal); }
  int obstacle_state() const { return state_of(config_.obstacle); }
  int start_state() const { return start_state_; }
  /// The reward for entering `state`.
  double reward_on_entering(int state) const { return reward_[state]; }
  /// The cell reached by moving in `direction` (0..3) from `state`, deterministically.
  int neighbour(int state, int direction) const { return next_[4 * state + direction]; }
  /// Probability that action a moves in direction (a+k) mod 4, for k = 0..3.
  double direction_probability(int k) const;

 private:
  GridWorldConfig config_;
  std::vector<int> next_;       // 4 per state
  std::vector<double> reward_;  // reward on entering
  std::vector<std::uint8_t> terminal_;
  std::vector<int> non_terminal_;
  int start_state_ = 0;
  std::uint64_t intended_threshold_ = 0;
  std::uint64_t side_threshold_ = 0;
  core::Rng rng_;
  int state_ = 0;
  int steps_ = 0;
};

/// p(s', r | s, a) of a gridworld, for dynamic programming: up to three outcomes per (s, a)
/// (intended, and the two sides), listed in that order.
class GridWorldModel final : public rl::TabularModel {
 public:
  explicit GridWorldModel(const GridWorld& world);
  int num_states() const override { return num_states_; }
  int num_actions() const override { return kNumActions; }
  bool is_terminal(int state) const override { return terminal_[state] != 0; }
  std::span<const rl::Transition> transitions(int state, int action) const override {
    const int index = state * kNumActions + action;
    return {outcomes_.data() + offsets_[index], outcomes_.data() + offsets_[index + 1]};
  }

 private:
  int num_states_;
  std::vector<std::uint8_t> terminal_;
  std::vector<int> offsets_;
  std::vector<rl::Transition> outcomes_;
};

/// The thesis' name of an action: "+i", "+j", "-i", "-j".
std::string action_name(int action);

/// The arrow of an action in a map printed with rows i top to bottom and columns j left to
/// right (the layout of the thesis' tables): +i "v", +j ">", -i "^", -j "<".
char action_arrow(int action);

}  // namespace coral::envs
