#include "envs/mpe/env.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace coral::envs::mpe {

Env::Env(std::shared_ptr<const Scenario> scenario)
    : scenario_(std::move(scenario)), worlds_(scenario_->world(), 1) {
  rewards_.assign(static_cast<std::size_t>(num_agents()), 0.0);
  scratch_.assign(
      static_cast<std::size_t>(num_agents()) * static_cast<std::size_t>(observation_size()), 0.0f);
}

void Env::reset(std::uint64_t seed) {
  core::Rng rng(seed);
  for (int m = 0; m < worlds_.entities(); ++m) worlds_.set_velocity(0, m, {});
  scenario_->reset(worlds_, 0, rng);
  steps_ = 0;
}

void Env::set_state(std::span<const Vec2> agent_pos, std::span<const Vec2> agent_vel,
                    std::span<const Vec2> other_pos) {
  const auto agents = static_cast<std::size_t>(num_agents());
  const auto others = static_cast<std::size_t>(worlds_.entities()) - agents;
  core::require(
      agent_pos.size() == agents && agent_vel.size() == agents && other_pos.size() == others,
      "mpe: a state needs " + std::to_string(agents) + " agent positions and velocities and " +
          std::to_string(others) + " landmark positions");
  for (std::size_t i = 0; i < agents; ++i) {
    worlds_.set_position(0, static_cast<int>(i), agent_pos[i]);
    worlds_.set_velocity(0, static_cast<int>(i), agent_vel[i]);
  }
  for (std::size_t j = 0; j < others; ++j) {
    worlds_.set_position(0, static_cast<int>(agents + j), other_pos[j]);
    worlds_.set_velocity(0, static_cast<int>(agents + j), {});
  }
  steps_ = 0;
}

void Env::step(std::span<const int> actions) {
  if (actions.size() != static_cast<std::size_t>(num_agents()))
    throw core::Error("mpe: one action per agent (" + std::to_string(num_agents()) + "), not " +
                      std::to_string(actions.size()));
  check_discrete(actions, num_agents());
  worlds_.set_discrete(0, actions.data());
  finish_step();
}

void Env::step_continuous(std::span<const float> actions) {
  if (actions.size() != 5 * static_cast<std::size_t>(num_agents()))
    throw core::Error("mpe: five action values per agent (" + std::to_string(5 * num_agents()) +
                      "), not " + std::to_string(actions.size()));
  worlds_.set_continuous(0, actions.data());
  finish_step();
}

void Env::finish_step() {
  worlds_.step(0);
  scenario_->reward(worlds_, 0, rewards_.data());
  ++steps_;
}

void Env::observe_all(std::span<float> out) const {
  if (out.size() != scratch_.size())
    throw core::Error("mpe: observations need " + std::to_string(scratch_.size()) + " numbers");
  scenario_->observe(worlds_, 0, out.data());
}

void Env::observe(int agent, std::span<float> out) const {
  const auto size = static_cast<std::size_t>(observation_size());
  if (agent < 0 || agent >= num_agents())
    throw core::Error("mpe: no agent " + std::to_string(agent));
  if (out.size() != size)
    throw core::Error("mpe: an observation has " + std::to_string(size) + " numbers");
  scenario_->observe(worlds_, 0, scratch_.data());
  std::copy_n(
      scratch_.begin() + static_cast<std::ptrdiff_t>(size * static_cast<std::size_t>(agent)), size,
      out.begin());
}

}  // namespace coral::envs::mpe
