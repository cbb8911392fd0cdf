#include "envs/mpe/env.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace coral::envs::mpe {

Env::Env(std::shared_ptr<const Scenario> scenario)
    : scenario_(std::move(scenario)), worlds_(scenario_->world(), 1) {
  rewards_.assign(static_cast<std::size_t>(num_agents()), 0.0);
  scratch_.assign(static_cast<std::size_t>(scenario_->observation_total()), 0.0f);
}

void Env::reset(std::uint64_t seed) {
  rng_ = core::Rng(seed);
  worlds_.clear(0);
  scenario_->reset(worlds_, 0, rng_);
  scenario_->prepare(worlds_, 0);
  draws_ = nullptr;
  steps_ = 0;
  terminated_ = false;
}

void Env::set_state(const StartState& state) {
  const auto agents = static_cast<std::size_t>(num_agents());
  const auto others = static_cast<std::size_t>(worlds_.entities()) - agents;
  const auto& spec = worlds_.spec();
  const auto comm = agents * static_cast<std::size_t>(spec.dim_c);
  core::require(state.agent_pos.size() == agents && state.agent_vel.size() == agents &&
                    state.other_pos.size() == others,
                "mpe: a state needs " + std::to_string(agents) +
                    " agent positions and velocities and " + std::to_string(others) +
                    " landmark positions");
  core::require(state.agent_c.empty() || state.agent_c.size() == comm,
                "mpe: a state's communication needs " + std::to_string(comm) + " numbers");
  core::require(
      state.ints.empty() || state.ints.size() == static_cast<std::size_t>(spec.memory_ints),
      "mpe: the scenario's memory needs " + std::to_string(spec.memory_ints) + " integers");
  core::require(
      state.reals.empty() || state.reals.size() == static_cast<std::size_t>(spec.memory_reals),
      "mpe: the scenario's memory needs " + std::to_string(spec.memory_reals) + " numbers");
  worlds_.clear(0);
  for (std::size_t i = 0; i < agents; ++i) {
    worlds_.set_position(0, static_cast<int>(i), state.agent_pos[i]);
    worlds_.set_velocity(0, static_cast<int>(i), state.agent_vel[i]);
    if (!state.agent_c.empty())
      worlds_.set_comm(0, static_cast<int>(i),
                       state.agent_c.data() + i * static_cast<std::size_t>(spec.dim_c));
  }
  for (std::size_t j = 0; j < others; ++j)
    worlds_.set_position(0, static_cast<int>(agents + j), state.other_pos[j]);
  std::copy(state.ints.begin(), state.ints.end(), worlds_.ints(0));
  std::copy(state.reals.begin(), state.reals.end(), worlds_.reals(0));
  scenario_->prepare(worlds_, 0);
  steps_ = 0;
  terminated_ = false;
}

void Env::set_curriculum_stage(int stage) {
  worlds_.set_stage(std::clamp(stage, 0, scenario_->stages() - 1));
}

void Env::step(std::span<const int> actions) {
  if (actions.size() != static_cast<std::size_t>(num_agents()))
    throw core::Error("mpe: one action per agent (" + std::to_string(num_agents()) + "), not " +
                      std::to_string(actions.size()));
  check_discrete(actions, worlds_);
  worlds_.set_discrete(0, actions.data());
  finish_step();
}

void Env::step_continuous(std::span<const float> actions) {
  const auto width = static_cast<std::size_t>(worlds_.action_width());
  if (actions.size() != width)
    throw core::Error("mpe: " + std::to_string(width) + " continuous action values (" +
                      scenario_->name() + "'s agents' widths summed), not " +
                      std::to_string(actions.size()));
  worlds_.set_continuous(0, actions.data());
  finish_step();
}

void Env::finish_step() {
  worlds_.step(0);
  RngDraws stream(rng_);
  scenario_->post_step(worlds_, 0, draws_ != nullptr ? *draws_ : stream);
  scenario_->reward(worlds_, 0, rewards_.data());
  ++steps_;
  terminated_ = !truncated() && scenario_->terminal(worlds_, 0);
}

void Env::observe_all(std::span<float> out) const {
  if (out.size() != scratch_.size())
    throw core::Error("mpe: observations need " + std::to_string(scratch_.size()) + " numbers");
  scenario_->observe(worlds_, 0, out.data());
}

void Env::observe(int agent, std::span<float> out) const {
  if (agent < 0 || agent >= num_agents())
    throw core::Error("mpe: no agent " + std::to_string(agent));
  const auto size = static_cast<std::size_t>(observation_size(agent));
  if (out.size() != size)
    throw core::Error("mpe: an observation of " + scenario_->agent_name(agent) + " has " +
                      std::to_string(size) + " numbers");
  scenario_->observe(worlds_, 0, scratch_.data());
  std::copy_n(scratch_.begin() + scenario_->observation_offset(agent), size, out.begin());
}

}  // namespace coral::envs::mpe
