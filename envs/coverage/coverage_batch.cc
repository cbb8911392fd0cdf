#include "envs/coverage/coverage_batch.h"

#include <string>

#include "core/error.h"

namespace coral::envs {

namespace {

constexpr int kActions = 4;

// 1 / (side − 1): a length in the observation's units (1 for a side of one cell).
float unit(int side) { return side > 1 ? 1.0f / static_cast<float>(side - 1) : 1.0f; }

rl::BatchSpec coverage_spec(const CoverageConfig& config, int envs) {
  rl::BatchSpec spec;
  spec.envs = envs;
  spec.agents = config.num_agents;
  const int goals = static_cast<int>(config.goals.size());
  rl::AgentGroup agents;
  agents.name = "agent";
  agents.observation_size = 2 + 2 * goals + 2 * (config.num_agents - 1);
  agents.actions = kActions;
  for (int i = 0; i <= config.num_agents; ++i) {
    if (i < config.num_agents) agents.agents.push_back(i);
    spec.observation_offset.push_back(i * agents.observation_size);
  }
  spec.groups.push_back(agents);
  spec.state_size = 2 * config.num_agents + 2 * goals;
  spec.max_steps = config.max_steps;
  return spec;
}

void require_size(std::size_t got, std::size_t want, const std::string& name, const char* what) {
  if (got != want)
    throw core::Error(name + ": the " + what + " buffer needs " + std::to_string(want) +
                      " numbers, not " + std::to_string(got));
}

}  // namespace

CoverageBatch::CoverageBatch(const CoverageConfig& config, int envs, std::uint64_t seed)
    : config_(config), seed_(seed) {
  config_.validate();
  core::require(envs >= 1, config_.name + ": a batch needs at least 1 environment");
  worlds_.reserve(static_cast<std::size_t>(envs));
  for (int e = 0; e < envs; ++e) worlds_.emplace_back(config_);
  spec_ = coverage_spec(config_, envs);
  sx_ = unit(config_.width);
  sy_ = unit(config_.height);
}

void CoverageBatch::observe(int e, float* out) const {
  const Positions& p = worlds_[static_cast<std::size_t>(e)].positions();
  for (int i = 0; i < config_.num_agents; ++i) {
    const Point me = p[static_cast<std::size_t>(i)];
    *out++ = static_cast<float>(me.x - 1) * sx_;
    *out++ = static_cast<float>(me.y - 1) * sy_;
    for (const Point g : config_.goals) {
      *out++ = static_cast<float>(g.x - me.x) * sx_;
      *out++ = static_cast<float>(g.y - me.y) * sy_;
    }
    for (int q = 0; q < config_.num_agents; ++q) {
      if (q == i) continue;
      *out++ = static_cast<float>(p[static_cast<std::size_t>(q)].x - me.x) * sx_;
      *out++ = static_cast<float>(p[static_cast<std::size_t>(q)].y - me.y) * sy_;
    }
  }
}

void CoverageBatch::reset(std::span<float> observations) {
  const auto per_env = static_cast<std::size_t>(spec_.observation_total());
  require_size(observations.size(), worlds_.size() * per_env, config_.name, "observation");
  for (std::size_t e = 0; e < worlds_.size(); ++e) {
    if (started_) {
      worlds_[e].reset();
    } else {
      worlds_[e].reset(core::Rng::stream(seed_, "coverage.batch", e).next());
    }
    observe(static_cast<int>(e), observations.data() + per_env * e);
  }
  started_ = true;
}

void CoverageBatch::step(std::span<const int> actions, const rl::BatchStep& out) {
  const auto n = static_cast<std::size_t>(spec_.agents);
  const auto per_env = static_cast<std::size_t>(spec_.observation_total());
  const std::size_t flags = worlds_.size() * n;
  require_size(actions.size(), flags, config_.name, "action");
  require_size(out.observations.size(), worlds_.size() * per_env, config_.name, "observation");
  require_size(out.rewards.size(), flags, config_.name, "reward");
  require_size(out.terminations.size(), flags, config_.name, "termination");
  require_size(out.truncations.size(), flags, config_.name, "truncation");
  if (!out.final_observations.empty())
    require_size(out.final_observations.size(), worlds_.size() * per_env, config_.name,
                 "final observation");
  const auto state_size = static_cast<std::size_t>(spec_.state_size);
  if (!out.final_states.empty())
    require_size(out.final_states.size(), worlds_.size() * state_size, config_.name, "final state");
  for (std::size_t k = 0; k < flags; ++k)
    if (actions[k] < 0 || actions[k] >= kActions)
      throw core::Error(config_.name + ": action " + std::to_string(actions[k]) + " of agent " +
                            std::to_string(k % n) + " in environment " + std::to_string(k / n),
                        "actions are 0…3 (+x, +y, −x, −y)");
  for (std::size_t e = 0; e < worlds_.size(); ++e) {
    const auto& result = worlds_[e].step(actions.subspan(e * n, n));
    const bool ended = result.done();
    for (std::size_t i = 0; i < n; ++i) {
      out.rewards[e * n + i] = result.rewards[i];
      out.terminations[e * n + i] = result.terminated[i] ? 1 : 0;
      out.truncations[e * n + i] = result.truncated[i] ? 1 : 0;
    }
    if (ended && !out.final_observations.empty())
      observe(static_cast<int>(e), out.final_observations.data() + per_env * e);
    if (ended && !out.final_states.empty()) state_of(e, out.final_states.data() + state_size * e);
    if (ended) worlds_[e].reset();
    observe(static_cast<int>(e), out.observations.data() + per_env * e);
  }
}

void CoverageBatch::step_continuous(std::span<const float>, const rl::BatchStep&) {
  throw core::Error(config_.name + ": the agents' actions are discrete (0…3)",
                    "step with one action per agent");
}

void CoverageBatch::state_of(std::size_t e, float* o) const {
  for (const Point p : worlds_[e].positions()) {
    *o++ = static_cast<float>(p.x - 1) * sx_;
    *o++ = static_cast<float>(p.y - 1) * sy_;
  }
  for (const Point g : config_.goals) {
    *o++ = static_cast<float>(g.x - 1) * sx_;
    *o++ = static_cast<float>(g.y - 1) * sy_;
  }
}

void CoverageBatch::state(std::span<float> out) const {
  const auto size = static_cast<std::size_t>(spec_.state_size);
  require_size(out.size(), worlds_.size() * size, config_.name, "state");
  for (std::size_t e = 0; e < worlds_.size(); ++e) state_of(e, out.data() + size * e);
}

}  // namespace coral::envs
