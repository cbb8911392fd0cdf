#include "algos/marl/value_decomposition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "algos/marl/dense_net.h"
#include "algos/marl/qmix_mixer.h"
#include "core/error.h"
#include "core/rng.h"

namespace coral::algos::marl {

ValueMixer value_mixer_from_name(const std::string& name) {
  if (name == "iql") return ValueMixer::kIndependent;
  if (name == "vdn") return ValueMixer::kSum;
  if (name == "qmix") return ValueMixer::kQmix;
  throw core::Error("unknown value-based algorithm \"" + name + "\"", "use iql, vdn or qmix");
}

std::string value_mixer_name(ValueMixer mixer) {
  return mixer == ValueMixer::kIndependent ? "iql" : mixer == ValueMixer::kSum ? "vdn" : "qmix";
}

void ValueDecompositionConfig::validate() const {
  const std::string name = value_mixer_name(mixer);
  auto need = [&](bool ok, const std::string& field, const std::string& rule) {
    if (!ok) throw core::Error(name + ": " + field + " " + rule);
  };
  need(env_steps >= 1, "env_steps", "must be at least 1");
  need(envs >= 1, "envs", "must be at least 1");
  need(batch >= 1, "batch", "must be at least 1");
  need(buffer >= batch, "buffer", "must hold at least one minibatch (batch)");
  need(warmup >= 0, "warmup", "must not be negative");
  need(lr > 0, "lr", "must be positive");
  need(gamma >= 0 && gamma <= 1, "gamma", "must be in [0, 1]");
  need(epsilon_start >= 0 && epsilon_start <= 1 && epsilon_end >= 0 && epsilon_end <= 1,
       "epsilon_start and epsilon_end", "must be in [0, 1]");
  need(epsilon_steps >= 1, "epsilon_steps", "must be at least 1");
  need(target_interval >= 1, "target_interval", "must be at least 1");
  need(hidden >= 1 && layers >= 1, "hidden and layers", "must be at least 1");
  need(mixing_embed >= 1 && hyper_embed >= 1, "mixing_embed and hyper_embed", "must be at least 1");
  need(report_every >= 1, "report_every", "must be at least 1");
}

core::Json ValueDecompositionConfig::to_json() const {
  return {{"algo", value_mixer_name(mixer)},
          {"env_steps", env_steps},
          {"envs", envs},
          {"buffer", buffer},
          {"batch", batch},
          {"warmup", warmup},
          {"lr", lr},
          {"gamma", gamma},
          {"max_grad_norm", max_grad_norm},
          {"epsilon_start", epsilon_start},
          {"epsilon_end", epsilon_end},
          {"epsilon_steps", epsilon_steps},
          {"target_interval", target_interval},
          {"hidden", hidden},
          {"layers", layers},
          {"activation", "relu"},
          {"mixing_embed", mixing_embed},
          {"hyper_embed", hyper_embed},
          {"double_q", double_q},
          {"standardize_rewards", standardize_rewards},
          {"bootstrap_truncation", bootstrap_truncation},
          {"seed", seed}};
}

namespace {

// The last `capacity` transitions, in arrays allocated once. Slot k holds one environment's
// step: the observations before and after (the final observation where the episode ended), the
// global states likewise, the actions, rewards, terminations, and the masks after.
struct Transitions {
  Transitions(const rl::BatchSpec& spec, int capacity)
      : capacity(capacity),
        obs(static_cast<std::size_t>(spec.observation_total())),
        state(static_cast<std::size_t>(spec.state_size)),
        agents(static_cast<std::size_t>(spec.agents)),
        masks(agents * static_cast<std::size_t>(spec.max_actions())) {
    const auto c = static_cast<std::size_t>(capacity);
    o.resize(c * obs);
    o2.resize(c * obs);
    s.resize(c * state);
    s2.resize(c * state);
    a.resize(c * agents);
    r.resize(c * agents);
    terminated.resize(c * agents);
    m2.resize(c * masks);
  }
  // The slot the next transition goes to (the oldest once full).
  std::size_t push() {
    const int slot = next;
    next = next + 1 == capacity ? 0 : next + 1;
    size = std::min(size + 1, capacity);
    return static_cast<std::size_t>(slot);
  }
  // Reward k as the updates read it: standardized by the running mean and deviation of every
  // reward stored so far (when `standardize`).
  double reward(std::size_t k) const {
    if (!standardize || seen < 2) return r[k];
    const double sd = std::sqrt(squares / (seen - 1));
    return sd > 0 ? (r[k] - mean) / sd : r[k] - mean;
  }
  void saw(double x) {  // Welford's running moments
    seen += 1;
    const double d = x - mean;
    mean += d / seen;
    squares += d * (x - mean);
  }
  int capacity, size = 0, next = 0;
  std::size_t obs, state, agents, masks;
  bool standardize = false;
  double seen = 0, mean = 0, squares = 0;
  std::vector<float> o, o2, s, s2, r;
  std::vector<int> a;
  std::vector<std::uint8_t> terminated, m2;
};

// The best allowed action of column `col` of q (actions × columns), the first on ties.
int best_allowed(const Eigen::MatrixXf& q, Eigen::Index col, const std::uint8_t* mask) {
  int best = -1;
  for (Eigen::Index k = 0; k < q.rows(); ++k)
    if (mask[k] && (best < 0 || q(k, col) > q(best, col))) best = static_cast<int>(k);
  return best < 0 ? 0 : best;
}

class Learner {
 public:
  Learner(const rl::BatchSpec& spec, const ValueDecompositionConfig& config)
      : spec_(spec), config_(config), replay_(spec, config.buffer) {
    replay_.standardize = config.standardize_rewards;
    core::Rng init = core::Rng::stream(config.seed, "value.init");
    for (const auto& g : spec.groups) {
      const auto sizes =
          hidden_layer_sizes(g.observation_size, config.hidden, config.layers, g.actions);
      online_.emplace_back(sizes, policy::Activation::kRelu);
      online_.back().initialize(init, std::sqrt(2.0f), 1.0f);
      target_.emplace_back(sizes, policy::Activation::kRelu);
      target_.back().copy_parameters_from(online_.back());
      acting_.emplace_back(sizes, policy::Activation::kRelu);
      acting_.back().copy_parameters_from(online_.back());
    }
    if (config.mixer == ValueMixer::kQmix) {
      mixer_ = std::make_unique<QmixMixer>(spec.agents, spec.state_size, config.mixing_embed,
                                           config.hyper_embed);
      mixer_->initialize(init);
      target_mixer_ = std::make_unique<QmixMixer>(spec.agents, spec.state_size, config.mixing_embed,
                                                  config.hyper_embed);
      target_mixer_->copy_parameters_from(*mixer_);
    }
    for (auto& net : online_) trained_.push_back(&net);
    if (mixer_)
      for (DenseNet* net : mixer_->networks()) trained_.push_back(net);
  }

  Transitions& replay() { return replay_; }

  // ε-greedy actions for every environment's agents from their observations and masks.
  void act(const std::vector<float>& obs, const std::vector<std::uint8_t>& masks, double epsilon,
           core::Rng& rng, std::vector<int>& actions) {
    const auto n = static_cast<std::size_t>(spec_.agents);
    const auto stride = static_cast<std::size_t>(spec_.max_actions());
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      const auto& group = spec_.groups[g];
      const auto per_env = static_cast<std::size_t>(spec_.observation_total());
      gather([&obs, per_env](std::size_t e) { return obs.data() + e * per_env; }, group,
             static_cast<std::size_t>(spec_.envs), acting_inputs_);
      const Eigen::MatrixXf& q = acting_[g].forward(acting_inputs_);
      for (int e = 0; e < spec_.envs; ++e)
        for (std::size_t j = 0; j < group.agents.size(); ++j) {
          const auto agent = static_cast<std::size_t>(group.agents[j]);
          const std::size_t k = static_cast<std::size_t>(e) * n + agent;
          const std::uint8_t* mask = masks.data() + k * stride;
          const auto col =
              static_cast<Eigen::Index>(static_cast<std::size_t>(e) * group.agents.size() + j);
          const double u = rng.uniform();
          actions[k] =
              u < epsilon ? random_allowed(mask, group.actions, rng) : best_allowed(q, col, mask);
        }
    }
  }

  // One minibatch update; returns its loss.
  double update(core::Rng& rng) {
    const auto b = static_cast<std::size_t>(config_.batch);
    picks_.resize(b);
    for (auto& p : picks_)
      p = static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(replay_.size)));
    const auto n = static_cast<Eigen::Index>(spec_.agents);
    q_.resize(n, static_cast<Eigen::Index>(b));
    q2_.resize(n, static_cast<Eigen::Index>(b));
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) evaluate_group(g);
    const double loss = config_.mixer == ValueMixer::kQmix  ? mix_qmix()
                        : config_.mixer == ValueMixer::kSum ? mix_sum()
                                                            : mix_independent();
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) backward_group(g);
    step_optimizer();
    for (std::size_t g = 0; g < online_.size(); ++g) acting_[g].copy_parameters_from(online_[g]);
    if (++updates_ % config_.target_interval == 0) {
      for (std::size_t g = 0; g < online_.size(); ++g) target_[g].copy_parameters_from(online_[g]);
      if (mixer_) target_mixer_->copy_parameters_from(*mixer_);
    }
    return loss;
  }

  long long updates() const { return updates_; }

  std::vector<policy::SharedActorPolicy> actors() const {
    std::vector<policy::SharedActorPolicy> out;
    for (const auto& net : online_)
      out.emplace_back(net.to_mlp(), policy::SharedActorPolicy::Rule::kGreedy);
    return out;
  }

 private:
  static int random_allowed(const std::uint8_t* mask, int actions, core::Rng& rng) {
    int allowed = 0;
    for (int k = 0; k < actions; ++k) allowed += mask[k] ? 1 : 0;
    int pick = allowed > 0 ? rng.uniform_int(0, allowed - 1) : 0;
    for (int k = 0; k < actions; ++k)
      if (mask[k] && pick-- == 0) return k;
    return 0;
  }

  // The group's agents' observations of `rows` rows ([observation_total] numbers each, row r at
  // row(r)) into columns (row r, the group's j-th agent at column r·m + j).
  template <class Row>
  void gather(Row row, const rl::AgentGroup& group, std::size_t rows, Eigen::MatrixXf& out) const {
    const auto m = group.agents.size();
    out.resize(group.observation_size, static_cast<Eigen::Index>(rows * m));
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t j = 0; j < m; ++j) {
        const float* src =
            row(r) + spec_.observation_offset[static_cast<std::size_t>(group.agents[j])];
        std::copy_n(src, group.observation_size,
                    out.col(static_cast<Eigen::Index>(r * m + j)).data());
      }
  }

  // The minibatch's observations before (o) or after (o2) its steps, as gather's rows.
  auto picked(const std::vector<float>& observations) const {
    return [this, &observations](std::size_t k) {
      return observations.data() + picks_[k] * replay_.obs;
    };
  }

  // The minibatch's rows of a [slot][width] array as the columns of `out`, in pick order.
  void picked_columns(const std::vector<float>& source, std::size_t width,
                      Eigen::MatrixXf& out) const {
    out.resize(static_cast<Eigen::Index>(width), static_cast<Eigen::Index>(picks_.size()));
    for (std::size_t k = 0; k < picks_.size(); ++k)
      std::copy_n(source.data() + picks_[k] * width, width,
                  out.col(static_cast<Eigen::Index>(k)).data());
  }

  // Group g's chosen Q (q_) and the target's value of the next step (q2_) for the minibatch.
  void evaluate_group(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto stride = static_cast<std::size_t>(spec_.max_actions());
    gather(picked(replay_.o2), group, picks_.size(), next_inputs_);
    const Eigen::MatrixXf& online_next = online_[g].forward(next_inputs_);
    choice_.resize(picks_.size() * m);
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const std::uint8_t* mask = replay_.m2.data() + picks_[k] * replay_.masks +
                                   static_cast<std::size_t>(group.agents[j]) * stride;
        choice_[k * m + j] = best_allowed(online_next, static_cast<Eigen::Index>(k * m + j), mask);
      }
    const Eigen::MatrixXf& target_next = target_[g].forward(next_inputs_);
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto col = static_cast<Eigen::Index>(k * m + j);
        const std::uint8_t* mask = replay_.m2.data() + picks_[k] * replay_.masks +
                                   static_cast<std::size_t>(group.agents[j]) * stride;
        const int a = config_.double_q ? choice_[k * m + j] : best_allowed(target_next, col, mask);
        q2_(group.agents[j], static_cast<Eigen::Index>(k)) = target_next(a, col);
      }
    gather(picked(replay_.o), group, picks_.size(), inputs_);
    const Eigen::MatrixXf& q = online_[g].forward(inputs_);
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto agent = static_cast<std::size_t>(group.agents[j]);
        const int a = replay_.a[picks_[k] * replay_.agents + agent];
        q_(group.agents[j], static_cast<Eigen::Index>(k)) =
            q(a, static_cast<Eigen::Index>(k * m + j));
      }
    // forward(inputs_) stays this group's online network's last pass: backward_group's.
  }

  // The team's numbers of pick k: mean reward, whether the episode terminated.
  double team_reward(std::size_t k) const {
    double sum = 0;
    for (std::size_t i = 0; i < replay_.agents; ++i)
      sum += replay_.reward(picks_[k] * replay_.agents + i);
    return sum / static_cast<double>(replay_.agents);
  }
  bool team_terminated(std::size_t k) const {
    for (std::size_t i = 0; i < replay_.agents; ++i)
      if (replay_.terminated[picks_[k] * replay_.agents + i]) return true;
    return false;
  }

  double mix_independent() {
    const auto b = static_cast<Eigen::Index>(picks_.size());
    dq_.resize(q_.rows(), b);
    double loss = 0;
    const double scale = 2.0 / static_cast<double>(q_.rows() * b);
    for (Eigen::Index k = 0; k < b; ++k)
      for (Eigen::Index i = 0; i < q_.rows(); ++i) {
        const std::size_t t =
            picks_[static_cast<std::size_t>(k)] * replay_.agents + static_cast<std::size_t>(i);
        const double y =
            replay_.reward(t) + config_.gamma * (replay_.terminated[t] ? 0.0 : q2_(i, k));
        const double d = q_(i, k) - y;
        loss += d * d;
        dq_(i, k) = static_cast<float>(scale * d);
      }
    return loss / static_cast<double>(q_.rows() * b);
  }

  double mix_sum() {
    const auto b = static_cast<Eigen::Index>(picks_.size());
    dq_.resize(q_.rows(), b);
    double loss = 0;
    for (Eigen::Index k = 0; k < b; ++k) {
      const auto pick = static_cast<std::size_t>(k);
      const double next = team_terminated(pick) ? 0.0 : static_cast<double>(q2_.col(k).sum());
      const double d =
          static_cast<double>(q_.col(k).sum()) - (team_reward(pick) + config_.gamma * next);
      loss += d * d;
      dq_.col(k).setConstant(static_cast<float>(2.0 * d / static_cast<double>(b)));
    }
    return loss / static_cast<double>(b);
  }

  double mix_qmix() {
    const auto b = static_cast<Eigen::Index>(picks_.size());
    picked_columns(replay_.s2, replay_.state, next_states_);
    next_total_ = target_mixer_->forward(q2_, next_states_);
    const Eigen::RowVectorXf& next = next_total_;
    picked_columns(replay_.s, replay_.state, states_);
    const Eigen::RowVectorXf& total = mixer_->forward(q_, states_);
    Eigen::RowVectorXf& g = total_gradient_;
    g.resize(b);
    double loss = 0;
    for (Eigen::Index k = 0; k < b; ++k) {
      const auto pick = static_cast<std::size_t>(k);
      const double y = team_reward(pick) + config_.gamma * (team_terminated(pick) ? 0.0 : next(k));
      const double d = total(k) - y;
      loss += d * d;
      g(k) = static_cast<float>(2.0 * d / static_cast<double>(b));
    }
    mixer_->backward(g);
    dq_ = mixer_->q_gradient();
    return loss / static_cast<double>(b);
  }

  // ∂L/∂q of group g's agents into its online network's chosen outputs.
  void backward_group(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    output_gradient_.setZero(group.actions, static_cast<Eigen::Index>(picks_.size() * m));
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto agent = static_cast<std::size_t>(group.agents[j]);
        const int a = replay_.a[picks_[k] * replay_.agents + agent];
        output_gradient_(a, static_cast<Eigen::Index>(k * m + j)) =
            dq_(group.agents[j], static_cast<Eigen::Index>(k));
      }
    online_[g].backward(output_gradient_);
  }

  void step_optimizer() {
    double squares = 0;
    for (const DenseNet* net : trained_) {
      const double norm = net->gradient_norm();
      squares += norm * norm;
    }
    const float scale = clip_scale(static_cast<float>(std::sqrt(squares)), config_.max_grad_norm);
    for (DenseNet* net : trained_) net->scaled_adam_step(config_.lr, scale);
  }

  const rl::BatchSpec& spec_;
  const ValueDecompositionConfig& config_;
  Transitions replay_;
  // acting_: the online networks' copies that choose the actions (E columns where the updates'
  // have B: each network keeps buffers of one width, so nothing is reallocated per step).
  std::vector<DenseNet> online_, target_, acting_;
  std::unique_ptr<QmixMixer> mixer_, target_mixer_;
  long long updates_ = 0;
  std::vector<std::size_t> picks_;
  std::vector<int> choice_;
  std::vector<DenseNet*> trained_;  // every network the optimizer steps, clipped together
  Eigen::MatrixXf acting_inputs_, inputs_, next_inputs_, q_, q2_, dq_, states_, next_states_,
      output_gradient_;
  Eigen::RowVectorXf next_total_, total_gradient_;
};

// The run's loop state: the batch's buffers and each environment's episode so far.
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
        actions(static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(spec.agents)),
        returns(static_cast<std::size_t>(spec.envs), 0.0) {}
  rl::BatchBuffers buffers;
  std::vector<float> next_obs, state, next_state, final_state;
  std::vector<std::uint8_t> masks, next_masks;
  std::vector<int> actions;
  std::vector<double> returns;  // per environment: the episode's mean-over-agents return so far
};

// Stores every environment's transition of the step just made (a truncation as an end, unless
// `bootstrap`).
void store(const rl::BatchSpec& spec, Rollout& run, bool bootstrap, Transitions& replay) {
  const auto n = static_cast<std::size_t>(spec.agents);
  const auto obs = replay.obs, state = replay.state, masks = replay.masks;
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
    std::copy_n(run.next_masks.data() + e * masks, masks, replay.m2.data() + slot * masks);
    for (std::size_t i = 0; i < n; ++i) {
      replay.a[slot * n + i] = run.actions[e * n + i];
      replay.r[slot * n + i] = static_cast<float>(out.rewards[e * n + i]);
      replay.saw(replay.r[slot * n + i]);
      replay.terminated[slot * n + i] =
          out.terminations[e * n + i] || (!bootstrap && out.truncations[e * n + i]);
    }
  }
}

}  // namespace

ValueDecompositionResult train_value_decomposition(
    rl::MultiAgentBatch& batch, const ValueDecompositionConfig& config,
    const std::function<void(const ValueReport&)>& on_report) {
  config.validate();
  const rl::BatchSpec& spec = batch.spec();
  const std::string name = value_mixer_name(config.mixer);
  if (spec.continuous)
    throw core::Error(name + ": the batch's actions are continuous",
                      "iql, vdn and qmix learn discrete actions (continuous_actions=false)");
  if (spec.envs != config.envs)
    throw core::Error(name + ": the batch has " + std::to_string(spec.envs) +
                      " environments, the config's envs is " + std::to_string(config.envs));
  const auto started = std::chrono::steady_clock::now();
  Learner learner(spec, config);
  Rollout run(spec);
  core::Rng explore = core::Rng::stream(config.seed, "value.explore");
  core::Rng sample = core::Rng::stream(config.seed, "value.minibatch");
  batch.reset(run.buffers.observations);
  batch.state(run.state);
  batch.action_masks(run.masks);
  ValueDecompositionResult result;
  ValueReport pending;
  double return_sum = 0, loss_sum = 0;
  long long losses = 0, steps = 0;
  const auto n = static_cast<std::size_t>(spec.agents);
  auto report = [&] {
    pending.env_steps = steps;
    pending.updates = learner.updates();
    pending.mean_return = pending.episodes > 0 ? return_sum / pending.episodes : 0.0;
    pending.loss = losses > 0 ? loss_sum / static_cast<double>(losses) : 0.0;
    pending.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.reports.push_back(pending);
    if (on_report) on_report(pending);
    pending = ValueReport{};
    return_sum = loss_sum = 0;
    losses = 0;
  };
  while (steps < config.env_steps) {
    const double progress =
        std::min(1.0, static_cast<double>(steps) / static_cast<double>(config.epsilon_steps));
    pending.epsilon = config.epsilon_start + (config.epsilon_end - config.epsilon_start) * progress;
    learner.act(run.buffers.observations, run.masks, pending.epsilon, explore, run.actions);
    // The step writes the next observations beside the current ones, which the replay keeps.
    rl::BatchStep out = run.buffers.output();
    out.observations = run.next_obs;
    out.final_states = run.final_state;
    batch.step(run.actions, out);
    batch.state(run.next_state);
    batch.action_masks(run.next_masks);
    store(spec, run, config.bootstrap_truncation, learner.replay());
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
        ++pending.episodes;
        run.returns[e] = 0;
      }
    }
    std::swap(run.buffers.observations, run.next_obs);
    std::swap(run.state, run.next_state);
    std::swap(run.masks, run.next_masks);
    const long long before = steps;
    steps += spec.envs;
    const int held = learner.replay().size;
    if (held >= config.batch && held >= config.warmup) {
      loss_sum += learner.update(sample);
      ++losses;
    }
    if (steps / config.report_every != before / config.report_every || steps >= config.env_steps)
      report();
  }
  result.actors = learner.actors();
  return result;
}

}  // namespace coral::algos::marl
