#include "algos/marl/off_policy.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace coral::algos::marl {

MultiAgentReplay::MultiAgentReplay(const rl::BatchSpec& spec, int capacity, bool standardize)
    : capacity(capacity),
      obs(static_cast<std::size_t>(spec.observation_total())),
      state(static_cast<std::size_t>(spec.state_size)),
      agents(static_cast<std::size_t>(spec.agents)),
      masks(spec.continuous ? 0 : agents * static_cast<std::size_t>(spec.max_actions())),
      width(spec.continuous ? static_cast<std::size_t>(spec.action_total()) : 0),
      standardize(standardize) {
  const auto c = static_cast<std::size_t>(capacity);
  o.resize(c * obs);
  o2.resize(c * obs);
  s.resize(c * state);
  s2.resize(c * state);
  r.resize(c * agents);
  terminated.resize(c * agents);
  if (spec.continuous) {
    continuous.resize(c * width);
  } else {
    a.resize(c * agents);
    m2.resize(c * masks);
  }
}

std::size_t MultiAgentReplay::push() {
  const int slot = next;
  next = next + 1 == capacity ? 0 : next + 1;
  size = std::min(size + 1, capacity);
  return static_cast<std::size_t>(slot);
}

double MultiAgentReplay::reward(std::size_t k) const {
  if (!standardize || seen < 2) return r[k];
  const double sd = std::sqrt(squares / (seen - 1));
  return sd > 0 ? (r[k] - mean) / sd : r[k] - mean;
}

void MultiAgentReplay::saw(double x) {
  seen += 1;
  const double d = x - mean;
  mean += d / seen;
  squares += d * (x - mean);
}

void require_fitting_batch(const rl::BatchSpec& spec, const std::string& learner, bool continuous,
                           int envs) {
  if (spec.continuous != continuous)
    throw core::Error(
        learner + ": the batch's actions are " + (spec.continuous ? "continuous" : "discrete"),
        learner + " learns " +
            (continuous ? "continuous actions (continuous_actions=true)"
                        : "discrete actions (continuous_actions=false)"));
  if (spec.envs != envs)
    throw core::Error(learner + ": the batch has " + std::to_string(spec.envs) +
                      " environments, the config's envs is " + std::to_string(envs));
}

void gather_observations(const rl::BatchSpec& spec, const rl::AgentGroup& group, const float* base,
                         std::span<const std::size_t> picks, std::size_t rows,
                         Eigen::MatrixXf& out) {
  const auto m = group.agents.size();
  const auto per_row = static_cast<std::size_t>(spec.observation_total());
  out.resize(group.observation_size, static_cast<Eigen::Index>(rows * m));
  for (std::size_t r = 0; r < rows; ++r) {
    const float* row = base + (picks.empty() ? r : picks[r]) * per_row;
    for (std::size_t j = 0; j < m; ++j)
      std::copy_n(row + spec.observation_offset[static_cast<std::size_t>(group.agents[j])],
                  group.observation_size, out.col(static_cast<Eigen::Index>(r * m + j)).data());
  }
}

void picked_columns(const std::vector<float>& source, std::size_t width,
                    std::span<const std::size_t> picks, Eigen::MatrixXf& out) {
  out.resize(static_cast<Eigen::Index>(width), static_cast<Eigen::Index>(picks.size()));
  for (std::size_t k = 0; k < picks.size(); ++k)
    std::copy_n(source.data() + picks[k] * width, width,
                out.col(static_cast<Eigen::Index>(k)).data());
}

namespace {

// The loop's buffers: the batch's outputs and each environment's episode so far.
struct Rollout {
  explicit Rollout(const rl::BatchSpec& spec)
      : buffers(spec),
        next_obs(buffers.observations.size()),
        state(static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(spec.state_size)),
        next_state(state.size()),
        final_state(state.size()),
        masks(static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(spec.agents) *
              static_cast<std::size_t>(spec.max_actions())),
        next_masks(masks.size()),
        actions(spec.continuous ? 0 : rewards_size(spec)),
        continuous(spec.continuous ? static_cast<std::size_t>(spec.envs) *
                                         static_cast<std::size_t>(spec.action_total())
                                   : 0),
        returns(static_cast<std::size_t>(spec.envs), 0.0) {}
  static std::size_t rewards_size(const rl::BatchSpec& spec) {
    return static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(spec.agents);
  }
  rl::BatchBuffers buffers;
  std::vector<float> next_obs, state, next_state, final_state;
  std::vector<std::uint8_t> masks, next_masks;
  std::vector<int> actions;
  std::vector<float> continuous;
  std::vector<double> returns;  // per environment: the episode's mean-over-agents return so far
};

// Stores every environment's transition of the step just made (a truncation as an end, unless
// `bootstrap`).
void store(const rl::BatchSpec& spec, Rollout& run, bool bootstrap, MultiAgentReplay& replay) {
  const auto n = static_cast<std::size_t>(spec.agents);
  const auto obs = replay.obs, state = replay.state, masks = replay.masks, width = replay.width;
  const auto& out = run.buffers;
  for (std::size_t e = 0; e < static_cast<std::size_t>(spec.envs); ++e) {
    bool ended = false;
    for (std::size_t i = 0; i < n; ++i)
      ended = ended || out.terminations[e * n + i] || out.truncations[e * n + i];
    const std::size_t slot = replay.push();
    std::copy_n(out.observations.data() + e * obs, obs, replay.o.data() + slot * obs);
    const auto& next = ended ? out.final_observations : run.next_obs;
    std::copy_n(next.data() + e * obs, obs, replay.o2.data() + slot * obs);
    std::copy_n(run.state.data() + e * state, state, replay.s.data() + slot * state);
    const auto& next_state = ended ? run.final_state : run.next_state;
    std::copy_n(next_state.data() + e * state, state, replay.s2.data() + slot * state);
    if (spec.continuous) {
      std::copy_n(run.continuous.data() + e * width, width,
                  replay.continuous.data() + slot * width);
    } else {
      std::copy_n(run.next_masks.data() + e * masks, masks, replay.m2.data() + slot * masks);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!spec.continuous) replay.a[slot * n + i] = run.actions[e * n + i];
      replay.r[slot * n + i] = static_cast<float>(out.rewards[e * n + i]);
      replay.saw(replay.r[slot * n + i]);
      replay.terminated[slot * n + i] =
          out.terminations[e * n + i] || (!bootstrap && out.truncations[e * n + i]);
    }
  }
}

// Adds the episodes that ended this step to `progress` (return_sum their returns).
void count_returns(const rl::BatchSpec& spec, Rollout& run, OffPolicyProgress& progress,
                   double& return_sum) {
  const auto n = static_cast<std::size_t>(spec.agents);
  for (std::size_t e = 0; e < static_cast<std::size_t>(spec.envs); ++e) {
    double mean = 0;
    bool ended = false;
    for (std::size_t i = 0; i < n; ++i) {
      mean += run.buffers.rewards[e * n + i];
      ended = ended || run.buffers.terminations[e * n + i] || run.buffers.truncations[e * n + i];
    }
    run.returns[e] += mean / static_cast<double>(n);
    if (ended) {
      return_sum += run.returns[e];
      ++progress.episodes;
      run.returns[e] = 0;
    }
  }
}

}  // namespace

void run_off_policy(rl::MultiAgentBatch& batch, const OffPolicySchedule& schedule,
                    OffPolicyLearner& learner, MultiAgentReplay& replay) {
  const auto started = std::chrono::steady_clock::now();
  const rl::BatchSpec& spec = batch.spec();
  Rollout run(spec);
  batch.reset(run.buffers.observations);
  batch.state(run.state);
  batch.action_masks(run.masks);
  OffPolicyProgress pending;
  double return_sum = 0, update_seconds = 0;
  long long steps = 0;
  auto report = [&] {
    pending.env_steps = steps;
    pending.mean_return = pending.episodes > 0 ? return_sum / pending.episodes : 0.0;
    pending.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    pending.update_seconds = update_seconds;
    learner.report(pending);
    pending = OffPolicyProgress{};
    return_sum = 0;
  };
  while (steps < schedule.env_steps) {
    learner.act(steps, run.buffers.observations, run.state, run.masks, run.actions, run.continuous);
    // The step writes the next observations beside the current ones, which the replay keeps.
    rl::BatchStep out = run.buffers.output();
    out.observations = run.next_obs;
    out.final_states = run.final_state;
    if (spec.continuous) {
      batch.step_continuous(run.continuous, out);
    } else {
      batch.step(run.actions, out);
    }
    batch.state(run.next_state);
    batch.action_masks(run.next_masks);
    store(spec, run, schedule.bootstrap_truncation, replay);
    count_returns(spec, run, pending, return_sum);
    std::swap(run.buffers.observations, run.next_obs);
    std::swap(run.state, run.next_state);
    std::swap(run.masks, run.next_masks);
    const long long before = steps;
    steps += spec.envs;
    if (replay.size >= schedule.batch && replay.size >= schedule.warmup) {
      const auto before_update = std::chrono::steady_clock::now();
      learner.update(replay);
      update_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - before_update).count();
    }
    if (steps / schedule.report_every != before / schedule.report_every ||
        steps >= schedule.env_steps)
      report();
  }
}

}  // namespace coral::algos::marl
