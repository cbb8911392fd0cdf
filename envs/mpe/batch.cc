#include "envs/mpe/batch.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace coral::envs::mpe {

namespace {

int pool_size(int threads, int envs) {
  core::require(threads >= 1 && threads <= 1024,
                "mpe batch: threads must be 1 to 1024, not " + std::to_string(threads));
  return std::min(threads, envs);  // a thread without an environment would only wait
}

}  // namespace

Batch::Batch(std::shared_ptr<const Scenario> scenario, int envs, std::uint64_t seed, int threads)
    : scenario_(std::move(scenario)),
      spec_(batch_spec(*scenario_, envs)),
      worlds_(scenario_->world(), envs),
      per_env_(scenario_->observation_total()),
      pool_(pool_size(threads, envs)) {
  seeds_.reserve(static_cast<std::size_t>(envs));
  for (int e = 0; e < envs; ++e)
    seeds_.push_back(core::Rng::stream(seed, "mpe.batch", static_cast<std::uint64_t>(e)));
  draws_.assign(static_cast<std::size_t>(envs), core::Rng(0));
  steps_.assign(static_cast<std::size_t>(envs), 0);
  episodes_.assign(static_cast<std::size_t>(envs), 0);
}

BatchBuffers::BatchBuffers(const Batch& batch, bool final)
    : rl::BatchBuffers(batch.spec(), final) {}

rl::BatchSpec batch_spec(const Scenario& scenario, int envs) {
  rl::BatchSpec spec;
  spec.envs = envs;
  spec.agents = scenario.agents();
  const ActionLayout layout = action_layout(scenario.world());
  for (int i = 0; i < spec.agents; ++i) {
    const std::string name = role(scenario.agent_name(i));
    if (spec.groups.empty() || spec.groups.back().name != name) {
      rl::AgentGroup group;
      group.name = name;
      group.team = adversary_role(name) ? 1 : 0;
      group.observation_size = scenario.observation_size(i);
      group.actions = layout.discrete[static_cast<std::size_t>(i)];
      group.action_width =
          scenario.continuous_actions() ? layout.width[static_cast<std::size_t>(i)] : 0;
      spec.groups.push_back(group);
    }
    spec.groups.back().agents.push_back(i);
    spec.observation_offset.push_back(scenario.observation_offset(i));
  }
  spec.observation_offset.push_back(scenario.observation_total());
  spec.state_size = scenario.observation_total();
  spec.max_steps = scenario.max_cycles();
  spec.continuous = scenario.continuous_actions();
  return spec;
}

void Batch::state(std::span<float> out) const {
  core::require(out.size() == observation_count(),
                "mpe batch: the state buffer needs " + std::to_string(observation_count()) +
                    " floats, not " + std::to_string(out.size()));
  const auto per_env = static_cast<std::size_t>(per_env_);
  for (int e = 0; e < envs(); ++e)
    scenario_->observe(worlds_, e, out.data() + per_env * static_cast<std::size_t>(e));
}

std::vector<std::uint64_t> Batch::episode_seeds(std::uint64_t seed, int e, int count) {
  core::Rng stream = core::Rng::stream(seed, "mpe.batch", static_cast<std::uint64_t>(e));
  std::vector<std::uint64_t> out;
  for (int k = 0; k < count; ++k) out.push_back(stream.next());
  return out;
}

std::size_t Batch::observation_count() const {
  return static_cast<std::size_t>(envs()) * static_cast<std::size_t>(per_env_);
}

void Batch::set_curriculum_stage(int stage) {
  worlds_.set_stage(std::clamp(stage, 0, scenario_->stages() - 1));
}

void Batch::begin_episode(int e) {
  const auto k = static_cast<std::size_t>(e);
  draws_[k] = core::Rng(seeds_[k].next());
  worlds_.clear(e);
  scenario_->reset(worlds_, e, draws_[k]);
  scenario_->prepare(worlds_, e);
  steps_[k] = 0;
  ++episodes_[k];
}

void Batch::reset(std::span<float> observations) {
  core::require(observations.size() == observation_count(),
                "mpe batch: the observation buffer needs " + std::to_string(observation_count()) +
                    " floats, not " + std::to_string(observations.size()));
  const auto per_env = static_cast<std::size_t>(per_env_);
  pool_.run([&](int part) {
    const auto [begin, end] = core::WorkerPool::range(envs(), pool_.threads(), part);
    for (int e = begin; e < end; ++e) {
      begin_episode(e);
      scenario_->observe(worlds_, e, observations.data() + per_env * static_cast<std::size_t>(e));
    }
  });
}

template <class F>
void Batch::for_each_chunk(F&& fn) {
  if (pool_.threads() == 1) {
    fn(0, envs());
    return;
  }
  // Chunks of at least 16 environments, about 4 per thread, each thread first stepping its own
  // share (the same environments step after step, in its cache) and then helping with the
  // others' (core::WorkerPool::for_each_chunk). Which thread steps an environment changes no
  // number.
  const int chunk = std::max(16, envs() / (pool_.threads() * 4));
  const int chunks = (envs() + chunk - 1) / chunk;
  pool_.for_each_chunk(chunks, [&](int c) { fn(c * chunk, std::min(envs(), (c + 1) * chunk)); });
}

void Batch::check_output(const BatchOutput& out) const {
  const auto flags = static_cast<std::size_t>(envs()) * static_cast<std::size_t>(agents());
  auto need = [](std::size_t got, std::size_t want, const char* what) {
    if (got != want)
      throw core::Error("mpe batch: the " + std::string(what) + " buffer needs " +
                        std::to_string(want) + " numbers, not " + std::to_string(got));
  };
  need(out.observations.size(), observation_count(), "observation");
  need(out.rewards.size(), flags, "reward");
  need(out.terminations.size(), flags, "termination");
  need(out.truncations.size(), flags, "truncation");
  if (!out.final_observations.empty())
    need(out.final_observations.size(), observation_count(), "final observation");
  if (!out.final_states.empty()) need(out.final_states.size(), observation_count(), "final state");
}

void Batch::step(std::span<const int> actions, const BatchOutput& out) {
  const auto flags = static_cast<std::size_t>(envs()) * static_cast<std::size_t>(agents());
  if (actions.size() != flags)  // (a message built only when it is needed: no allocation)
    throw core::Error("mpe batch: " + std::to_string(flags) +
                      " discrete actions (envs × agents), not " + std::to_string(actions.size()));
  check_output(out);
  check_discrete(actions, worlds_);
  for_each_chunk([&](int begin, int end) { step_range(begin, end, actions.data(), nullptr, out); });
}

void Batch::step_continuous(std::span<const float> actions, const BatchOutput& out) {
  const auto count =
      static_cast<std::size_t>(envs()) * static_cast<std::size_t>(worlds_.action_width());
  if (actions.size() != count)
    throw core::Error("mpe batch: " + std::to_string(count) + " continuous action values (envs × " +
                      std::to_string(worlds_.action_width()) + "), not " +
                      std::to_string(actions.size()));
  check_output(out);
  for_each_chunk([&](int begin, int end) { step_range(begin, end, nullptr, actions.data(), out); });
}

void Batch::step_range(int begin, int end, const int* discrete, const float* continuous,
                       const BatchOutput& out) {
  const auto n = static_cast<std::size_t>(agents());
  const auto per_env = static_cast<std::size_t>(per_env_);
  const auto width = static_cast<std::size_t>(worlds_.action_width());
  const int max_cycles = scenario_->max_cycles();
  for (int e = begin; e < end; ++e) {
    const auto k = static_cast<std::size_t>(e);
    if (discrete != nullptr) {
      worlds_.set_discrete(e, discrete + n * k);
    } else {
      worlds_.set_continuous(e, continuous + width * k);
    }
    worlds_.step(e);
    RngDraws draws(draws_[k]);
    scenario_->post_step(worlds_, e, draws);
    scenario_->reward(worlds_, e, out.rewards.data() + n * k);
    const bool truncated = ++steps_[k] >= max_cycles;
    const bool terminated = !truncated && scenario_->terminal(worlds_, e);
    const bool ended = truncated || terminated;
    std::fill_n(out.terminations.data() + n * k, n, static_cast<std::uint8_t>(terminated));
    std::fill_n(out.truncations.data() + n * k, n, static_cast<std::uint8_t>(truncated));
    float* obs = out.observations.data() + per_env * k;
    if (ended) {
      if (!out.final_observations.empty())
        scenario_->observe(worlds_, e, out.final_observations.data() + per_env * k);
      if (!out.final_states.empty())  // the state: every agent's observation
        scenario_->observe(worlds_, e, out.final_states.data() + per_env * k);
      begin_episode(e);
    }
    scenario_->observe(worlds_, e, obs);
  }
}

}  // namespace coral::envs::mpe
