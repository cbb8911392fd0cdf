#include "envs/gridworld/gridworld.h"

#include <cmath>
#include <string>

namespace coral::envs {

namespace {
constexpr int kDi[kNumActions] = {1, 0, -1, 0};
constexpr int kDj[kNumActions] = {0, 1, 0, -1};

void check_cell(const GridWorldConfig& c, const Cell& cell, const std::string& name) {
  if (cell.i < 1 || cell.i > c.rows || cell.j < 1 || cell.j > c.cols) {
    throw core::Error("gridworld " + name + " (" + std::to_string(cell.i) + "," +
                          std::to_string(cell.j) + ") lies outside the " + std::to_string(c.rows) +
                          "x" + std::to_string(c.cols) + " grid",
                      "cells are 1-based (i, j)");
  }
}

std::uint64_t probability_threshold(double p) {
  if (p >= 1.0) return ~std::uint64_t{0};
  return static_cast<std::uint64_t>(std::ldexp(p, 64));
}

core::Json cell_json(const Cell& c) { return core::Json::array({c.i, c.j}); }
Cell cell_from(const core::Json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() || !j[1].is_number_integer()) {
    throw core::Error("gridworld config field \"" + field + "\" must be [i, j]");
  }
  return {j[0].get<int>(), j[1].get<int>()};
}
}  // namespace

void GridWorldConfig::validate() const {
  if (rows < 2 || cols < 2) throw core::Error("gridworld size must be at least 2x2");
  if (rows * static_cast<long long>(cols) > 100'000'000) {
    throw core::Error("gridworld of " + std::to_string(rows) + "x" + std::to_string(cols) +
                      " is too large (at most 10^8 cells)");
  }
  check_cell(*this, start, "start");
  check_cell(*this, goal, "goal");
  check_cell(*this, obstacle, "obstacle");
  if (goal == obstacle) throw core::Error("gridworld goal and obstacle are the same cell");
  if (!random_start && (start == goal || start == obstacle)) {
    throw core::Error("gridworld start is a terminal cell");
  }
  if (!(slip >= 0.0 && slip <= 1.0)) throw core::Error("gridworld slip must lie in [0, 1]");
  if (max_steps < 1) throw core::Error("gridworld max_steps must be at least 1");
}

core::Json GridWorldConfig::to_json() const {
  return {{"rows", rows},
          {"cols", cols},
          {"start", cell_json(start)},
          {"goal", cell_json(goal)},
          {"obstacle", cell_json(obstacle)},
          {"goal_reward", goal_reward},
          {"obstacle_reward", obstacle_reward},
          {"step_reward", step_reward},
          {"slip", slip},
          {"max_steps", max_steps},
          {"random_start", random_start}};
}

GridWorldConfig GridWorldConfig::from_json(const core::Json& json) {
  const std::string ctx = "gridworld config";
  GridWorldConfig c;
  c.rows = core::get_field_or<int>(json, "rows", ctx, c.rows);
  c.cols = core::get_field_or<int>(json, "cols", ctx, c.cols);
  if (json.contains("start")) c.start = cell_from(json["start"], "start");
  if (json.contains("goal")) c.goal = cell_from(json["goal"], "goal");
  if (json.contains("obstacle")) c.obstacle = cell_from(json["obstacle"], "obstacle");
  c.goal_reward = core::get_field_or<double>(json, "goal_reward", ctx, c.goal_reward);
  c.obstacle_reward = core::get_field_or<double>(json, "obstacle_reward", ctx, c.obstacle_reward);
  c.step_reward = core::get_field_or<double>(json, "step_reward", ctx, c.step_reward);
  c.slip = core::get_field_or<double>(json, "slip", ctx, c.slip);
  c.max_steps = core::get_field_or<int>(json, "max_steps", ctx, c.max_steps);
  c.random_start = core::get_field_or<bool>(json, "random_start", ctx, c.random_start);
  c.validate();
  return c;
}

GridWorldConfig GridWorldConfig::scaled(int factor) const {
  GridWorldConfig c = *this;
  c.rows *= factor;
  c.cols *= factor;
  c.start = {start.i * factor, start.j * factor};
  c.goal = {goal.i * factor, goal.j * factor};
  c.obstacle = {obstacle.i * factor, obstacle.j * factor};
  c.max_steps *= factor;
  return c;
}

GridWorld::GridWorld(const GridWorldConfig& config) : config_(config) {
  config_.validate();
  const int n = num_states();
  next_.resize(4 * static_cast<std::size_t>(n));
  reward_.assign(n, config_.step_reward);
  terminal_.assign(n, 0);
  for (int s = 0; s < n; ++s) {
    const Cell c = cell_of(s);
    for (int d = 0; d < kNumActions; ++d) {
      const Cell to{c.i + kDi[d], c.j + kDj[d]};
      const bool inside = to.i >= 1 && to.i <= config_.rows && to.j >= 1 && to.j <= config_.cols;
      next_[4 * s + d] = inside ? state_of(to) : s;
    }
  }
  reward_[goal_state()] = config_.goal_reward;
  reward_[obstacle_state()] = config_.obstacle_reward;
  terminal_[goal_state()] = 1;
  terminal_[obstacle_state()] = 1;
  non_terminal_.reserve(n - 2);
  for (int s = 0; s < n; ++s) {
    if (!terminal_[s]) non_terminal_.push_back(s);
  }
  start_state_ = state_of(config_.start);
  intended_threshold_ = probability_threshold(1.0 - config_.slip);
  side_threshold_ = probability_threshold(1.0 - config_.slip / 2);
  state_ = start_state_;
}

double GridWorld::direction_probability(int k) const {
  switch (k & 3) {
    case 0:
      return 1.0 - config_.slip;
    case 1:
    case 3:
      return config_.slip / 2;
    default:
      return 0.0;
  }
}

GridWorldModel::GridWorldModel(const GridWorld& world) : num_states_(world.num_states()) {
  terminal_.resize(num_states_);
  offsets_.reserve(static_cast<std::size_t>(num_states_) * kNumActions + 1);
  outcomes_.reserve(static_cast<std::size_t>(num_states_) * kNumActions * 3);
  offsets_.push_back(0);
  for (int s = 0; s < num_states_; ++s) {
    terminal_[s] = world.is_terminal(s);
    for (int a = 0; a < kNumActions; ++a) {
      if (!terminal_[s]) {
        for (int k : {0, 1, 3}) {
          const double p = world.direction_probability(k);
          if (p <= 0.0) continue;
          const int next = world.neighbour(s, (a + k) & 3);
          outcomes_.push_back({p, next, world.reward_on_entering(next), world.is_terminal(next)});
        }
      }
      offsets_.push_back(static_cast<int>(outcomes_.size()));
    }
  }
}

std::string action_name(int action) {
  static const char* names[kNumActions] = {"+i", "+j", "-i", "-j"};
  return names[action & 3];
}

char action_arrow(int action) {
  static const char arrows[kNumActions] = {'v', '>', '^', '<'};
  return arrows[action & 3];
}

}  // namespace coral::envs
