#include "algos/marl/ppo_learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "algos/marl/dense_net.h"
#include "algos/marl/off_policy.h"
#include "algos/marl/ppo.h"
#include "core/error.h"
#include "core/rng.h"

namespace coral::algos::marl {

void PpoLearnerConfig::validate() const {
  const core::FieldCheck need(ppo_variant_name(variant));
  need(env_steps >= 1, "env_steps", "must be at least 1");
  need(envs >= 1, "envs", "must be at least 1");
  need(rollout >= 0, "rollout", "must not be negative (0: one episode)");
  need(epochs >= 1 && minibatches >= 1, "epochs and minibatches", "must be at least 1");
  need(actor_lr > 0 && critic_lr > 0, "actor_lr and critic_lr", "must be positive");
  need(clip > 0, "clip", "must be positive");
  need(entropy >= 0, "entropy", "must not be negative");
  need(gamma >= 0 && gamma <= 1 && lambda >= 0 && lambda <= 1, "gamma and lambda",
       "must be in [0, 1]");
  need(hidden >= 1 && layers >= 1, "hidden and layers", "must be at least 1");
}

core::Json PpoLearnerConfig::to_json() const {
  core::Json out = {{"algo", ppo_variant_name(variant)},
                    {"critic", variant == PpoVariant::kMappo ? "global state and agent index"
                                                             : "own observation"},
                    {"env_steps", env_steps},
                    {"envs", envs},
                    {"rollout", rollout},
                    {"epochs", epochs},
                    {"minibatches", minibatches},
                    {"seed", seed}};
  add_to(out);
  return out;
}

namespace {

// One rollout of T steps of E environments, every array [t][env][…].
struct Rollout {
  Rollout(const rl::BatchSpec& spec, int steps)
      : steps(steps),
        obs(static_cast<std::size_t>(steps + 1) * env_numbers(spec, spec.observation_total())),
        state(static_cast<std::size_t>(steps + 1) * env_numbers(spec, spec.state_size)),
        masks(spec.masks ? static_cast<std::size_t>(steps) *
                               env_numbers(spec, spec.agents * spec.max_actions())
                         : 0),
        actions(static_cast<std::size_t>(steps) * env_numbers(spec, spec.agents)),
        logp(actions.size()),
        rewards(actions.size()),
        values(static_cast<std::size_t>(steps + 1) * env_numbers(spec, spec.agents)),
        outputs(values.size()),
        ends(actions.size()),
        advantages(actions.size()),
        returns(actions.size()),
        buffers(spec, false),
        episode(env_numbers(spec, 1), 0.0) {}
  static std::size_t env_numbers(const rl::BatchSpec& spec, int per_env) {
    return static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(per_env);
  }
  int steps;
  std::vector<float> obs, state;
  std::vector<std::uint8_t> masks;
  std::vector<int> actions;
  // values: denormalized, for GAE; outputs: the critic's (normalized) outputs, for value clipping
  std::vector<float> logp, rewards, values, outputs;
  std::vector<std::uint8_t> ends;
  std::vector<float> advantages, returns;
  rl::BatchBuffers buffers;
  std::vector<double> episode;  // per environment: the mean-over-agents return so far
};

class Learner {
 public:
  Learner(const rl::BatchSpec& spec, const PpoLearnerConfig& config)
      : spec_(spec),
        config_(config),
        mappo_(config.variant == PpoVariant::kMappo),
        run_(spec, config.rollout > 0 ? config.rollout : spec.max_steps),
        shuffle_(core::Rng::stream(config.seed, "ppo.minibatches")) {
    core::Rng init = core::Rng::stream(config.seed, "ppo.init");
    for (const auto& g : spec.groups) {
      actors_.emplace_back(
          hidden_layer_sizes(g.observation_size, config.hidden, config.layers, g.actions),
          policy::Activation::kRelu);
      actors_.back().initialize(init, std::sqrt(2.0f), 0.01f);
      critics_.emplace_back(hidden_layer_sizes(critic_inputs(g), config.hidden, config.layers, 1),
                            policy::Activation::kRelu);
      critics_.back().initialize(init, std::sqrt(2.0f), 1.0f);
    }
    for (int e = 0; e < spec.envs; ++e)
      action_rngs_.push_back(
          core::Rng::stream(config.seed, "ppo.actions", static_cast<std::uint64_t>(e)));
    scratch_.resize(static_cast<std::size_t>(3 * spec.max_actions()));
  }

  Rollout& run() { return run_; }

  // Steps every environment `run_.steps` times from the observations and states in row 0,
  // filling the rollout; returns the mean policy entropy.
  double collect(rl::MultiAgentBatch& batch, PpoLearnerReport& report, double& return_sum) {
    const auto n = static_cast<std::size_t>(spec_.agents);
    const auto envs = static_cast<std::size_t>(spec_.envs);
    double entropy = 0;
    for (int t = 0; t < run_.steps; ++t) {
      const auto at = static_cast<std::size_t>(t);
      if (spec_.masks) batch.action_masks(masks_at(t));
      for (std::size_t g = 0; g < spec_.groups.size(); ++g) entropy += act(g, t);
      evaluate(t);
      rl::BatchStep out = run_.buffers.output();
      out.observations = std::span<float>(run_.obs).subspan(
          (at + 1) * envs * static_cast<std::size_t>(spec_.observation_total()),
          envs * static_cast<std::size_t>(spec_.observation_total()));
      batch.step(std::span<const int>(run_.actions).subspan(at * envs * n, envs * n), out);
      batch.state(std::span<float>(run_.state)
                      .subspan((at + 1) * envs * static_cast<std::size_t>(spec_.state_size),
                               envs * static_cast<std::size_t>(spec_.state_size)));
      for (std::size_t e = 0; e < envs; ++e) {
        double mean = 0;
        bool ended = false;
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t k = e * n + i;
          run_.rewards[at * envs * n + k] = static_cast<float>(run_.buffers.rewards[k]);
          const bool end = run_.buffers.terminations[k] || run_.buffers.truncations[k];
          run_.ends[at * envs * n + k] = end ? 1 : 0;
          ended = ended || end;
          mean += run_.buffers.rewards[k];
        }
        run_.episode[e] += mean / static_cast<double>(n);
        if (ended) {
          return_sum += run_.episode[e];
          ++report.episodes;
          run_.episode[e] = 0;
        }
      }
    }
    evaluate(run_.steps);  // the value after the last step
    return entropy / static_cast<double>(run_.steps * spec_.envs * spec_.agents);
  }

  // GAE per agent stream, the value targets folded into the normalization, advantages
  // normalized.
  void advantages() {
    const int streams = spec_.envs * spec_.agents;
    gae(run_.steps, streams, run_.rewards, run_.values, run_.ends, config_.gamma, config_.lambda,
        run_.advantages, run_.returns);
    norm_.update(run_.returns);
    normalize_advantages(run_.advantages);
  }

  // The epochs: each group's actor and critic on the rollout's samples of its agents.
  void optimize() {
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      gather_group(g);
      const auto count = static_cast<int>(samples_.size());
      order_.resize(samples_.size());
      for (int epoch = 0; epoch < config_.epochs; ++epoch) {
        for (int k = 0; k < count; ++k) order_[static_cast<std::size_t>(k)] = k;
        if (config_.minibatches > 1) shuffle_order(order_, shuffle_);
        for (int mb = 0; mb < config_.minibatches; ++mb) {
          const int begin = count * mb / config_.minibatches;
          const int end = count * (mb + 1) / config_.minibatches;
          step_actor(g, begin, end);
          step_critic(g, begin, end);
        }
      }
    }
  }

  std::vector<policy::SharedActorPolicy> actors() const {
    std::vector<policy::SharedActorPolicy> out;
    for (const auto& net : actors_)
      out.emplace_back(net.to_mlp(), policy::SharedActorPolicy::Rule::kGreedy);
    return out;
  }

 private:
  struct Sample {
    int t, e, agent, index;  // index: the agent's place in its group (the one-hot's)
  };

  int critic_inputs(const rl::AgentGroup& g) const {
    if (!mappo_) return g.observation_size;
    return spec_.state_size + (g.agents.size() > 1 ? static_cast<int>(g.agents.size()) : 0);
  }
  std::span<std::uint8_t> masks_at(int t) {
    const auto per = static_cast<std::size_t>(spec_.envs * spec_.agents * spec_.max_actions());
    return std::span<std::uint8_t>(run_.masks).subspan(static_cast<std::size_t>(t) * per, per);
  }
  const float* obs_row(int t) const {
    return run_.obs.data() +
           static_cast<std::size_t>(t) * Rollout::env_numbers(spec_, spec_.observation_total());
  }

  // The critic input of agent j (place j of its group) of environment e at step t, into `col`.
  template <class Column>
  void critic_column(std::size_t g, int t, int e, std::size_t j, Column col) const {
    const auto& group = spec_.groups[g];
    if (!mappo_) {
      const float* src =
          obs_row(t) + static_cast<std::size_t>(
                           e * spec_.observation_total() +
                           spec_.observation_offset[static_cast<std::size_t>(group.agents[j])]);
      std::copy_n(src, group.observation_size, col.data());
      return;
    }
    const float* s = run_.state.data() +
                     static_cast<std::size_t>(t) * Rollout::env_numbers(spec_, spec_.state_size) +
                     static_cast<std::size_t>(e * spec_.state_size);
    std::copy_n(s, spec_.state_size, col.data());
    if (group.agents.size() > 1) {
      col.tail(static_cast<Eigen::Index>(group.agents.size())).setZero();
      col(spec_.state_size + static_cast<Eigen::Index>(j)) = 1.0f;
    }
  }

  // Group g's actions at step t for every environment; returns their summed entropy.
  double act(std::size_t g, int t) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto envs = static_cast<std::size_t>(spec_.envs);
    gather_observations(spec_, group, obs_row(t), {}, envs, inputs_);
    logits_ = actors_[g].forward(inputs_);
    if (spec_.masks) mask_logits(g, t, logits_, 0);
    chosen_.resize(envs * m);
    logp_.resize(envs * m);
    double entropy = 0;
    sample_step(logits_.data(), group.actions, static_cast<int>(envs * m), static_cast<int>(m),
                action_rngs_, scratch_, chosen_, logp_, entropy);
    const auto n = static_cast<std::size_t>(spec_.agents);
    const auto base = static_cast<std::size_t>(t) * envs * n;
    for (std::size_t e = 0; e < envs; ++e)
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t k = base + e * n + static_cast<std::size_t>(group.agents[j]);
        run_.actions[k] = chosen_[e * m + j];
        run_.logp[k] = logp_[e * m + j];
      }
    return entropy;
  }

  // Disallowed actions' logits set far below (their probability 0), columns from `first` on
  // being environment e's agents of group g at step t in order.
  void mask_logits(std::size_t g, int t, Eigen::MatrixXf& logits, Eigen::Index first) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto stride = static_cast<std::size_t>(spec_.max_actions());
    const auto n = static_cast<std::size_t>(spec_.agents);
    const std::uint8_t* masks = masks_at(t).data();
    for (std::size_t e = 0; e < static_cast<std::size_t>(spec_.envs); ++e)
      for (std::size_t j = 0; j < m; ++j)
        for (Eigen::Index a = 0; a < group.actions; ++a)
          if (!masks[(e * n + static_cast<std::size_t>(group.agents[j])) * stride +
                     static_cast<std::size_t>(a)])
            logits(a, first + static_cast<Eigen::Index>(e * m + j)) = -1e9f;
  }

  // Every agent's value at step t (denormalized into values, the critic's output into outputs).
  void evaluate(int t) {
    const auto n = static_cast<std::size_t>(spec_.agents);
    const auto envs = static_cast<std::size_t>(spec_.envs);
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      const auto& group = spec_.groups[g];
      const auto m = group.agents.size();
      critic_in_.resize(critic_inputs(group), static_cast<Eigen::Index>(envs * m));
      for (std::size_t e = 0; e < envs; ++e)
        for (std::size_t j = 0; j < m; ++j)
          critic_column(g, t, static_cast<int>(e), j,
                        critic_in_.col(static_cast<Eigen::Index>(e * m + j)));
      const Eigen::MatrixXf& v = critics_[g].forward(critic_in_);
      for (std::size_t e = 0; e < envs; ++e)
        for (std::size_t j = 0; j < m; ++j) {
          const std::size_t k = static_cast<std::size_t>(t) * envs * n + e * n +
                                static_cast<std::size_t>(group.agents[j]);
          const float out = v(0, static_cast<Eigen::Index>(e * m + j));
          run_.outputs[k] = out;
          run_.values[k] = norm_.denormalize(out);
        }
    }
  }

  // Group g's samples of the rollout, their actor and critic inputs as columns.
  void gather_group(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    samples_.clear();
    for (int t = 0; t < run_.steps; ++t)
      for (int e = 0; e < spec_.envs; ++e)
        for (std::size_t j = 0; j < m; ++j)
          samples_.push_back({t, e, group.agents[j], static_cast<int>(j)});
    const auto count = static_cast<Eigen::Index>(samples_.size());
    all_obs_.resize(group.observation_size, count);
    all_critic_.resize(critic_inputs(group), count);
    for (Eigen::Index c = 0; c < count; ++c) {
      const Sample& s = samples_[static_cast<std::size_t>(c)];
      const float* src =
          obs_row(s.t) +
          static_cast<std::size_t>(s.e * spec_.observation_total() +
                                   spec_.observation_offset[static_cast<std::size_t>(s.agent)]);
      std::copy_n(src, group.observation_size, all_obs_.col(c).data());
      critic_column(g, s.t, s.e, static_cast<std::size_t>(s.index), all_critic_.col(c));
    }
  }

  std::size_t flat(const Sample& s) const {
    return (static_cast<std::size_t>(s.t) * static_cast<std::size_t>(spec_.envs) +
            static_cast<std::size_t>(s.e)) *
               static_cast<std::size_t>(spec_.agents) +
           static_cast<std::size_t>(s.agent);
  }

  void step_actor(std::size_t g, int begin, int end) {
    const auto& group = spec_.groups[g];
    const auto cols = static_cast<Eigen::Index>(end - begin);
    mb_inputs_.resize(all_obs_.rows(), cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      mb_inputs_.col(c) = all_obs_.col(order_[static_cast<std::size_t>(begin + c)]);
    logits_ = actors_[g].forward(mb_inputs_);
    if (spec_.masks)
      for (Eigen::Index c = 0; c < cols; ++c) {
        const Sample& s =
            samples_[static_cast<std::size_t>(order_[static_cast<std::size_t>(begin + c)])];
        const std::uint8_t* mask =
            masks_at(s.t).data() + (static_cast<std::size_t>(s.e * spec_.agents + s.agent)) *
                                       static_cast<std::size_t>(spec_.max_actions());
        for (Eigen::Index a = 0; a < group.actions; ++a)
          if (!mask[a]) logits_(a, c) = -1e9f;
      }
    gradient_.resize(group.actions, cols);
    const auto a = static_cast<std::size_t>(group.actions);
    const std::span<float> scratch(scratch_);
    for (Eigen::Index c = 0; c < cols; ++c) {
      const Sample& s =
          samples_[static_cast<std::size_t>(order_[static_cast<std::size_t>(begin + c)])];
      const std::size_t k = flat(s);
      actor_logit_gradient({logits_.col(c).data(), a}, run_.actions[k], run_.logp[k],
                           run_.advantages[k], config_.clip, config_.entropy,
                           1.0f / static_cast<float>(cols), scratch.first(a), scratch.subspan(a, a),
                           scratch.subspan(2 * a, a), gradient_.col(c).data());
    }
    actors_[g].backward(gradient_);
    actors_[g].adam_step(config_.actor_lr, config_.max_grad_norm);
  }

  void step_critic(std::size_t g, int begin, int end) {
    const auto cols = static_cast<Eigen::Index>(end - begin);
    mb_inputs_.resize(all_critic_.rows(), cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      mb_inputs_.col(c) = all_critic_.col(order_[static_cast<std::size_t>(begin + c)]);
    const Eigen::MatrixXf& v = critics_[g].forward(mb_inputs_);
    gradient_.resize(1, cols);
    for (Eigen::Index c = 0; c < cols; ++c) {
      const Sample& s =
          samples_[static_cast<std::size_t>(order_[static_cast<std::size_t>(begin + c)])];
      const std::size_t k = flat(s);
      const Huber h = clipped_value_loss(v(0, c), run_.outputs[k], norm_.normalize(run_.returns[k]),
                                         config_.value_clip, config_.huber_delta);
      gradient_(0, c) = h.derivative / static_cast<float>(cols);
    }
    critics_[g].backward(gradient_);
    critics_[g].adam_step(config_.critic_lr, config_.max_grad_norm);
  }

  const rl::BatchSpec& spec_;
  const PpoLearnerConfig& config_;
  bool mappo_;
  Rollout run_;
  std::vector<DenseNet> actors_, critics_;
  std::vector<core::Rng> action_rngs_;
  core::Rng shuffle_;
  ValueNorm norm_;
  std::vector<float> scratch_, logp_;
  std::vector<int> chosen_, order_;
  std::vector<Sample> samples_;
  Eigen::MatrixXf inputs_, logits_, critic_in_, all_obs_, all_critic_, mb_inputs_, gradient_;
};

}  // namespace

PpoLearnerResult train_ppo_learner(rl::MultiAgentBatch& batch, const PpoLearnerConfig& config,
                                   const std::function<void(const PpoLearnerReport&)>& on_report) {
  config.validate();
  const rl::BatchSpec& spec = batch.spec();
  require_fitting_batch(spec, ppo_variant_name(config.variant), false, config.envs);
  const auto started = std::chrono::steady_clock::now();
  auto since = [](auto from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
  };
  Learner learner(spec, config);
  Rollout& run = learner.run();
  const auto obs_per = Rollout::env_numbers(spec, spec.observation_total());
  const auto state_per = Rollout::env_numbers(spec, spec.state_size);
  batch.reset(std::span<float>(run.obs).first(obs_per));
  batch.state(std::span<float>(run.state).first(state_per));
  PpoLearnerResult result;
  double update_seconds = 0;
  long long steps = 0;
  for (int u = 1; steps < config.env_steps; ++u) {
    PpoLearnerReport report;
    double return_sum = 0;
    report.entropy = learner.collect(batch, report, return_sum);
    steps += static_cast<long long>(run.steps) * spec.envs;
    const auto before = std::chrono::steady_clock::now();
    learner.advantages();
    learner.optimize();
    update_seconds += since(before);
    // The next rollout starts where this one ended.
    std::copy(run.obs.end() - static_cast<std::ptrdiff_t>(obs_per), run.obs.end(), run.obs.begin());
    std::copy(run.state.end() - static_cast<std::ptrdiff_t>(state_per), run.state.end(),
              run.state.begin());
    report.update = u;
    report.env_steps = steps;
    report.mean_return = report.episodes > 0 ? return_sum / report.episodes : 0.0;
    report.seconds = since(started);
    report.update_seconds = update_seconds;
    result.reports.push_back(report);
    if (on_report) on_report(report);
  }
  result.actors = learner.actors();
  return result;
}

}  // namespace coral::algos::marl
