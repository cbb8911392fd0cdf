#include "envs/mpe/team_batch.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "envs/mpe/batch.h"

namespace coral::envs::mpe {

namespace {

// The learning roles' groups of the scenario's batch spec, their agents renumbered.
rl::BatchSpec learners_spec(const Scenario& scenario, const std::set<std::string>& learning,
                            int envs, std::vector<int>& learners) {
  const rl::BatchSpec full = batch_spec(scenario, envs);
  std::set<std::string> roles;
  for (const auto& g : full.groups) roles.insert(g.name);
  std::string known;
  for (const auto& r : roles) known += (known.empty() ? "" : ", ") + r;
  for (const auto& r : learning)
    if (!roles.contains(r))
      throw core::Error(scenario.name() + " has no role " + r, "its roles: " + known);
  if (learning.empty() || learning.size() == roles.size())
    throw core::Error("mpe team batch: " + std::to_string(learning.size()) + " of " +
                          scenario.name() + "'s " + std::to_string(roles.size()) + " roles learn",
                      "an opponent plays some roles, the learners the others");
  rl::BatchSpec spec = full;
  spec.groups.clear();
  spec.observation_offset = {0};
  for (const auto& g : full.groups) {
    if (!learning.contains(g.name)) continue;
    rl::AgentGroup group = g;
    group.agents.clear();
    for (const int i : g.agents) {
      group.agents.push_back(static_cast<int>(learners.size()));
      learners.push_back(i);
      spec.observation_offset.push_back(spec.observation_offset.back() + g.observation_size);
    }
    spec.groups.push_back(group);
  }
  spec.agents = static_cast<int>(learners.size());
  return spec;
}

}  // namespace

TeamBatch::TeamBatch(std::shared_ptr<const Scenario> scenario,
                     const std::set<std::string>& learning, const Opponent& opponent, int envs,
                     std::uint64_t seed)
    : scenario_(std::move(scenario)),
      spec_(learners_spec(*scenario_, learning, envs, learners_)),
      layout_(action_layout(scenario_->world())),
      actions_(static_cast<std::size_t>(scenario_->agents())),
      numbers_(static_cast<std::size_t>(layout_.offset.back())),
      all_(static_cast<std::size_t>(scenario_->observation_total())) {
  core::require(envs >= 1, "mpe team batch: envs must be at least 1");
  for (int i = 0; i <= scenario_->agents(); ++i)
    full_offset_.push_back(scenario_->observation_offset(i));
  const bool continuous = scenario_->continuous_actions();
  for (int e = 0; e < envs; ++e) {
    envs_.emplace_back(scenario_);
    seeds_.push_back(core::Rng::stream(seed, "mpe.team", static_cast<std::uint64_t>(e)));
    if (!continuous) {
      discrete_.push_back(opponent.discrete());
    } else {
      continuous_.push_back(opponent.continuous ? opponent.continuous()
                                                : one_hot_policy(*scenario_, opponent.discrete()));
    }
  }
}

void TeamBatch::observe(int e, float* out) const {
  envs_[static_cast<std::size_t>(e)].observe_all(all_);
  learners_part(out);
}

void TeamBatch::learners_part(float* out) const {
  for (std::size_t j = 0; j < learners_.size(); ++j) {
    const auto i = static_cast<std::size_t>(learners_[j]);
    std::copy(all_.begin() + full_offset_[i], all_.begin() + full_offset_[i + 1],
              out + spec_.observation_offset[j]);
  }
}

void TeamBatch::reset(std::span<float> observations) {
  core::require(
      observations.size() == static_cast<std::size_t>(spec_.envs * spec_.observation_total()),
      "mpe team batch: the observation buffer needs " +
          std::to_string(spec_.envs * spec_.observation_total()) + " floats");
  for (int e = 0; e < spec_.envs; ++e) {
    envs_[static_cast<std::size_t>(e)].reset(seeds_[static_cast<std::size_t>(e)].next());
    observe(e, observations.data() + static_cast<std::size_t>(e * spec_.observation_total()));
  }
}

void TeamBatch::finish(int e, const rl::BatchStep& out) {
  Env& env = envs_[static_cast<std::size_t>(e)];
  const auto n = learners_.size();
  const bool ended = env.done();
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = static_cast<std::size_t>(e) * n + j;
    out.rewards[k] = env.rewards()[static_cast<std::size_t>(learners_[j])];
    out.terminations[k] = env.terminated() ? 1 : 0;
    out.truncations[k] = !env.terminated() && env.truncated() ? 1 : 0;
  }
  const auto per_env = static_cast<std::size_t>(spec_.observation_total());
  if (ended && (!out.final_observations.empty() || !out.final_states.empty())) {
    env.observe_all(all_);  // the final state, once for both
    if (!out.final_observations.empty())
      learners_part(out.final_observations.data() + static_cast<std::size_t>(e) * per_env);
    if (!out.final_states.empty())
      std::copy(all_.begin(), all_.end(),
                out.final_states.begin() + static_cast<std::ptrdiff_t>(e * all_.size()));
  }
  if (ended) env.reset(seeds_[static_cast<std::size_t>(e)].next());
  observe(e, out.observations.data() + static_cast<std::size_t>(e) * per_env);
}

void TeamBatch::check_output(const rl::BatchStep& out) const {
  const auto envs = static_cast<std::size_t>(spec_.envs);
  const auto obs = envs * static_cast<std::size_t>(spec_.observation_total());
  const auto flags = envs * learners_.size();
  auto need = [](bool ok, const std::string& what, std::size_t size) {
    core::require(
        ok, "mpe team batch: the " + what + " buffer needs " + std::to_string(size) + " numbers");
  };
  need(out.observations.size() == obs, "observation", obs);
  need(out.final_observations.empty() || out.final_observations.size() == obs, "final observation",
       obs);
  need(out.rewards.size() == flags, "reward", flags);
  need(out.terminations.size() == flags && out.truncations.size() == flags, "flag", flags);
  need(out.final_states.empty() || out.final_states.size() == envs * all_.size(), "final state",
       envs * all_.size());
}

void TeamBatch::step(std::span<const int> actions, const rl::BatchStep& out) {
  check_output(out);
  core::require(!scenario_->continuous_actions(),
                "mpe team batch: " + scenario_->name() + " takes continuous actions");
  const auto n = learners_.size();
  core::require(actions.size() == static_cast<std::size_t>(spec_.envs) * n,
                "mpe team batch: " + std::to_string(actions.size()) + " actions, not envs × " +
                    std::to_string(n) + " learning agents");
  for (std::size_t k = 0; k < actions.size(); ++k) {  // every one checked before anything moves
    const int choices = spec_.group_of(static_cast<int>(k % n)).actions;
    if (actions[k] < 0 || actions[k] >= choices)
      throw core::Error("mpe team batch: environment " + std::to_string(k / n) + ", " +
                        scenario_->agent_name(learners_[k % n]) + ": action " +
                        std::to_string(actions[k]) + " is not in 0.." +
                        std::to_string(choices - 1));
  }
  for (int e = 0; e < spec_.envs; ++e) {
    Env& env = envs_[static_cast<std::size_t>(e)];
    discrete_[static_cast<std::size_t>(e)](env, actions_);
    for (std::size_t j = 0; j < n; ++j)
      actions_[static_cast<std::size_t>(learners_[j])] =
          actions[static_cast<std::size_t>(e) * n + j];
    env.step(actions_);
    finish(e, out);
  }
}

void TeamBatch::step_continuous(std::span<const float> actions, const rl::BatchStep& out) {
  check_output(out);
  core::require(scenario_->continuous_actions(),
                "mpe team batch: " + scenario_->name() + " takes discrete actions");
  const auto width = static_cast<std::size_t>(spec_.action_total());
  core::require(actions.size() == static_cast<std::size_t>(spec_.envs) * width,
                "mpe team batch: " + std::to_string(actions.size()) +
                    " continuous action values, not envs × " + std::to_string(width));
  for (int e = 0; e < spec_.envs; ++e) {
    Env& env = envs_[static_cast<std::size_t>(e)];
    continuous_[static_cast<std::size_t>(e)](env, numbers_);
    const float* given = actions.data() + static_cast<std::size_t>(e) * width;
    for (const int i : learners_) {
      const auto at = static_cast<std::size_t>(i);
      std::copy_n(given, layout_.width[at], numbers_.begin() + layout_.offset[at]);
      given += layout_.width[at];
    }
    env.step_continuous(numbers_);
    finish(e, out);
  }
}

void TeamBatch::state(std::span<float> out) const {
  core::require(out.size() == static_cast<std::size_t>(spec_.envs) * all_.size(),
                "mpe team batch: the state buffer needs " +
                    std::to_string(static_cast<std::size_t>(spec_.envs) * all_.size()) + " floats");
  for (int e = 0; e < spec_.envs; ++e)
    envs_[static_cast<std::size_t>(e)].observe_all(
        out.subspan(static_cast<std::size_t>(e) * all_.size(), all_.size()));
}

}  // namespace coral::envs::mpe
