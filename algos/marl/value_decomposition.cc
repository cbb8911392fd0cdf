#include "algos/marl/value_decomposition.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "algos/marl/dense_net.h"
#include "algos/marl/off_policy.h"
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
  const core::FieldCheck need(value_mixer_name(mixer));
  check_shared_fields(*this, need);
  need(lr > 0, "lr", "must be positive");
  need(epsilon_start >= 0 && epsilon_start <= 1 && epsilon_end >= 0 && epsilon_end <= 1,
       "epsilon_start and epsilon_end", "must be in [0, 1]");
  need(epsilon_steps >= 1, "epsilon_steps", "must be at least 1");
  need(target_interval >= 1, "target_interval", "must be at least 1");
  need(mixing_embed >= 1 && hyper_embed >= 1, "mixing_embed and hyper_embed", "must be at least 1");
}

core::Json ValueDecompositionConfig::to_json() const {
  core::Json out = {{"algo", value_mixer_name(mixer)},
                    {"lr", lr},
                    {"epsilon_start", epsilon_start},
                    {"epsilon_end", epsilon_end},
                    {"epsilon_steps", epsilon_steps},
                    {"target_interval", target_interval},
                    {"mixing_embed", mixing_embed},
                    {"hyper_embed", hyper_embed},
                    {"double_q", double_q}};
  add_shared_fields(*this, out);
  return out;
}

namespace {

// The best allowed action of column `col` of q (actions × columns), the first on ties.
int best_allowed(const Eigen::MatrixXf& q, Eigen::Index col, const std::uint8_t* mask) {
  int best = -1;
  for (Eigen::Index k = 0; k < q.rows(); ++k)
    if (mask[k] && (best < 0 || q(k, col) > q(best, col))) best = static_cast<int>(k);
  return best < 0 ? 0 : best;
}

class Learner final : public OffPolicyLearner {
 public:
  Learner(const rl::BatchSpec& spec, const ValueDecompositionConfig& config,
          const MultiAgentReplay& replay, ValueDecompositionResult& result,
          const std::function<void(const ValueReport&)>& on_report)
      : spec_(spec),
        config_(config),
        teams_(spec.teams()),
        replay_(replay),
        result_(result),
        on_report_(on_report),
        explore_(core::Rng::stream(config.seed, "value.explore")),
        sample_(core::Rng::stream(config.seed, "value.minibatch")) {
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
    for (auto& net : online_) trained_.push_back(&net);
    if (config.mixer == ValueMixer::kQmix)
      for (const auto& team : teams_) {
        const int n = static_cast<int>(team.size());
        mixers_.push_back(std::make_unique<QmixMixer>(n, spec.state_size, config.mixing_embed,
                                                      config.hyper_embed));
        mixers_.back()->initialize(init);
        target_mixers_.push_back(std::make_unique<QmixMixer>(
            n, spec.state_size, config.mixing_embed, config.hyper_embed));
        target_mixers_.back()->copy_parameters_from(*mixers_.back());
        for (DenseNet* net : mixers_.back()->networks()) trained_.push_back(net);
      }
  }

  // ε-greedy actions for every environment's agents from their observations and masks.
  void act(long long env_steps, std::span<const float> obs, std::span<const float>,
           std::span<const std::uint8_t> masks, std::span<int> actions, std::span<float>) override {
    const double progress =
        std::min(1.0, static_cast<double>(env_steps) / static_cast<double>(config_.epsilon_steps));
    epsilon_ = config_.epsilon_start + (config_.epsilon_end - config_.epsilon_start) * progress;
    const double epsilon = epsilon_;
    core::Rng& rng = explore_;
    const auto n = static_cast<std::size_t>(spec_.agents);
    const auto stride = static_cast<std::size_t>(spec_.max_actions());
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      const auto& group = spec_.groups[g];
      gather_observations(spec_, group, obs.data(), {}, static_cast<std::size_t>(spec_.envs),
                          acting_inputs_);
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

  // One minibatch update.
  void update(const MultiAgentReplay&) override {
    core::Rng& rng = sample_;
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
      for (std::size_t t = 0; t < mixers_.size(); ++t)
        target_mixers_[t]->copy_parameters_from(*mixers_[t]);
    }
    loss_sum_ += loss;
    ++losses_;
  }

  void report(const OffPolicyProgress& progress) override {
    ValueReport r;
    r.env_steps = progress.env_steps;
    r.updates = updates_;
    r.episodes = progress.episodes;
    r.mean_return = progress.mean_return;
    r.epsilon = epsilon_;
    r.loss = losses_ > 0 ? loss_sum_ / static_cast<double>(losses_) : 0.0;
    r.seconds = progress.seconds;
    r.update_seconds = progress.update_seconds;
    result_.reports.push_back(r);
    if (on_report_) on_report_(r);
    loss_sum_ = 0;
    losses_ = 0;
  }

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

  // Group g's chosen Q (q_) and the target's value of the next step (q2_) for the minibatch.
  void evaluate_group(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto stride = static_cast<std::size_t>(spec_.max_actions());
    gather_observations(spec_, group, replay_.o2.data(), picks_, picks_.size(), next_inputs_);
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
    gather_observations(spec_, group, replay_.o.data(), picks_, picks_.size(), inputs_);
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

  // Team t's numbers of pick k: its agents' mean reward, whether the episode terminated.
  double team_reward(std::size_t k, std::size_t t) const {
    double sum = 0;
    for (const int i : teams_[t])
      sum += replay_.reward(picks_[k] * replay_.agents + static_cast<std::size_t>(i));
    return sum / static_cast<double>(teams_[t].size());
  }
  bool team_terminated(std::size_t k, std::size_t t) const {
    for (const int i : teams_[t])
      if (replay_.terminated[picks_[k] * replay_.agents + static_cast<std::size_t>(i)]) return true;
    return false;
  }

  // Team t's rows of q (its agents', ascending) into `out`.
  void team_rows(const Eigen::MatrixXf& q, std::size_t t, Eigen::MatrixXf& out) const {
    out.resize(static_cast<Eigen::Index>(teams_[t].size()), q.cols());
    for (std::size_t j = 0; j < teams_[t].size(); ++j)
      out.row(static_cast<Eigen::Index>(j)) = q.row(teams_[t][j]);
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

  // VDN: each team's Q_tot = Σ of its agents' Q on its mean reward; the teams' mean loss.
  double mix_sum() {
    const auto b = static_cast<Eigen::Index>(picks_.size());
    dq_.resize(q_.rows(), b);
    double loss = 0;
    for (std::size_t t = 0; t < teams_.size(); ++t) {
      team_rows(q_, t, team_q_);
      team_rows(q2_, t, team_q2_);
      for (Eigen::Index k = 0; k < b; ++k) {
        const auto pick = static_cast<std::size_t>(k);
        const double next =
            team_terminated(pick, t) ? 0.0 : static_cast<double>(team_q2_.col(k).sum());
        const double d = static_cast<double>(team_q_.col(k).sum()) -
                         (team_reward(pick, t) + config_.gamma * next);
        loss += d * d;
        for (const int i : teams_[t])
          dq_(i, k) = static_cast<float>(2.0 * d / static_cast<double>(b));
      }
    }
    return loss / static_cast<double>(b) / static_cast<double>(teams_.size());
  }

  // QMIX: each team's own mixer on the global state.
  double mix_qmix() {
    const auto b = static_cast<Eigen::Index>(picks_.size());
    picked_columns(replay_.s2, replay_.state, picks_, next_states_);
    picked_columns(replay_.s, replay_.state, picks_, states_);
    dq_.resize(q_.rows(), b);
    double loss = 0;
    for (std::size_t t = 0; t < teams_.size(); ++t) {
      team_rows(q2_, t, team_q2_);
      next_total_ = target_mixers_[t]->forward(team_q2_, next_states_);
      const Eigen::RowVectorXf& next = next_total_;
      team_rows(q_, t, team_q_);
      const Eigen::RowVectorXf& total = mixers_[t]->forward(team_q_, states_);
      Eigen::RowVectorXf& g = total_gradient_;
      g.resize(b);
      for (Eigen::Index k = 0; k < b; ++k) {
        const auto pick = static_cast<std::size_t>(k);
        const double y =
            team_reward(pick, t) + config_.gamma * (team_terminated(pick, t) ? 0.0 : next(k));
        const double d = total(k) - y;
        loss += d * d;
        g(k) = static_cast<float>(2.0 * d / static_cast<double>(b));
      }
      mixers_[t]->backward(g);
      for (std::size_t j = 0; j < teams_[t].size(); ++j)
        dq_.row(teams_[t][j]) = mixers_[t]->q_gradient().row(static_cast<Eigen::Index>(j));
    }
    return loss / static_cast<double>(b) / static_cast<double>(teams_.size());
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
  std::vector<std::vector<int>> teams_;  // VDN's and QMIX's: each team's agents
  const MultiAgentReplay& replay_;
  ValueDecompositionResult& result_;
  const std::function<void(const ValueReport&)>& on_report_;
  core::Rng explore_, sample_;
  double epsilon_ = 0, loss_sum_ = 0;
  long long losses_ = 0;
  // acting_: the online networks' copies that choose the actions (E columns where the updates'
  // have B: each network keeps buffers of one width, so nothing is reallocated per step).
  std::vector<DenseNet> online_, target_, acting_;
  std::vector<std::unique_ptr<QmixMixer>> mixers_, target_mixers_;  // QMIX's, one per team
  long long updates_ = 0;
  std::vector<std::size_t> picks_;
  std::vector<int> choice_;
  std::vector<DenseNet*> trained_;  // every network the optimizer steps, clipped together
  Eigen::MatrixXf acting_inputs_, inputs_, next_inputs_, q_, q2_, dq_, states_, next_states_,
      output_gradient_, team_q_, team_q2_;
  Eigen::RowVectorXf next_total_, total_gradient_;
};

}  // namespace

ValueDecompositionResult train_value_decomposition(
    rl::MultiAgentBatch& batch, const ValueDecompositionConfig& config,
    const std::function<void(const ValueReport&)>& on_report) {
  config.validate();
  const rl::BatchSpec& spec = batch.spec();
  require_fitting_batch(spec, value_mixer_name(config.mixer), false, config.envs);
  MultiAgentReplay replay(spec, config.buffer, config.standardize_rewards);
  ValueDecompositionResult result;
  Learner learner(spec, config, replay, result, on_report);
  run_off_policy(batch, schedule_of(config), learner, replay);
  result.actors = learner.actors();
  return result;
}

}  // namespace coral::algos::marl
