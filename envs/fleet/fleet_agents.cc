#include "envs/fleet/fleet_agents.h"

#include <string>

#include "core/error.h"

namespace coral::envs::fleet {

namespace {

rl::BatchSpec fleet_spec(const FleetConfig& config, int envs) {
  rl::BatchSpec spec;
  spec.envs = envs;
  spec.agents = config.robots;
  rl::AgentGroup robots;
  robots.name = "robot";
  robots.observation_size = config.observation_size();
  robots.actions = FleetConfig::kActions;
  for (int i = 0; i < config.robots; ++i) {
    robots.agents.push_back(i);
    spec.observation_offset.push_back(i * robots.observation_size);
  }
  spec.observation_offset.push_back(config.robots * robots.observation_size);
  spec.groups.push_back(robots);
  spec.state_size = FleetBatch::kTeamFeatures;
  spec.max_steps = config.max_steps;
  return spec;
}

void require_size(std::size_t got, std::size_t want, const char* what) {
  if (got != want)
    throw core::Error("fleet arena: the " + std::string(what) + " buffer needs " +
                      std::to_string(want) + " numbers, not " + std::to_string(got));
}

}  // namespace

FleetAgents::FleetAgents(FleetConfig config, int envs, std::uint64_t seed)
    : batch_(config, envs, seed),
      spec_(fleet_spec(batch_.config(), envs)),
      rewards_(static_cast<std::size_t>(envs) * static_cast<std::size_t>(config.robots)),
      ends_(static_cast<std::size_t>(envs)),
      outcomes_(static_cast<std::size_t>(envs), Outcome::kRunning),
      lengths_(static_cast<std::size_t>(envs)) {}

void FleetAgents::reset(std::span<float> observations) {
  require_size(observations.size(),
               static_cast<std::size_t>(spec_.envs) * spec_.observation_total(), "observation");
  batch_.reset(observations);
}

void FleetAgents::step(std::span<const int> actions, const rl::BatchStep& out) {
  const std::size_t obs = static_cast<std::size_t>(spec_.envs) * spec_.observation_total();
  require_size(out.observations.size(), obs, "observation");
  require_size(out.rewards.size(), rewards_.size(), "reward");
  require_size(out.terminations.size(), rewards_.size(), "termination");
  require_size(out.truncations.size(), rewards_.size(), "truncation");
  if (!out.final_observations.empty())
    require_size(out.final_observations.size(), obs, "final observation");
  if (!out.final_states.empty())
    require_size(out.final_states.size(),
                 static_cast<std::size_t>(spec_.envs) * FleetBatch::kTeamFeatures, "final state");
  batch_.step(actions, {out.observations, rewards_, ends_, outcomes_, lengths_,
                        out.final_observations, out.final_states});
  const auto n = static_cast<std::size_t>(spec_.agents);
  for (std::size_t k = 0; k < rewards_.size(); ++k) {
    const Outcome outcome = outcomes_[k / n];
    out.rewards[k] = rewards_[k];
    out.terminations[k] = outcome == Outcome::kSuccess || outcome == Outcome::kCollision;
    out.truncations[k] = outcome == Outcome::kTimeout;
  }
}

void FleetAgents::step_continuous(std::span<const float>, const rl::BatchStep&) {
  throw core::Error("fleet arena: the robots' actions are discrete (0…4)",
                    "step with one action per robot");
}

void FleetAgents::state(std::span<float> out) const {
  const auto size = static_cast<std::size_t>(spec_.state_size);
  require_size(out.size(), static_cast<std::size_t>(spec_.envs) * size, "state");
  for (int e = 0; e < spec_.envs; ++e)
    batch_.team_features(e, out.subspan(static_cast<std::size_t>(e) * size, size));
}

}  // namespace coral::envs::fleet
