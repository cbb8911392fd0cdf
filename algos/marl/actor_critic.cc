#include "algos/marl/actor_critic.h"

#include <algorithm>
#include <cmath>

#include "algos/marl/dense_net.h"
#include "algos/marl/off_policy.h"
#include "core/error.h"
#include "core/rng.h"

namespace coral::algos::marl {

ActorCriticName actor_critic_from_name(const std::string& name) {
  if (name == "maddpg") return {ActorCriticKind::kMaddpg, true};
  if (name == "matd3") return {ActorCriticKind::kMatd3, true};
  if (name == "masac") return {ActorCriticKind::kMasac, true};
  if (name == "iddpg") return {ActorCriticKind::kMaddpg, false};
  if (name == "itd3") return {ActorCriticKind::kMatd3, false};
  if (name == "isac") return {ActorCriticKind::kMasac, false};
  throw core::Error("unknown actor-critic algorithm \"" + name + "\"",
                    "use maddpg, matd3, masac, iddpg, itd3 or isac");
}

std::string actor_critic_name(ActorCriticKind kind, bool centralized) {
  const char* base = kind == ActorCriticKind::kMaddpg  ? "ddpg"
                     : kind == ActorCriticKind::kMatd3 ? "td3"
                                                       : "sac";
  return std::string(centralized ? "ma" : "i") + base;
}

void ActorCriticConfig::validate() const {
  const core::FieldCheck need(actor_critic_name(kind, centralized));
  check_shared_fields(*this, need);
  need(actor_lr > 0 && critic_lr > 0, "actor_lr and critic_lr", "must be positive");
  need(tau > 0 && tau <= 1, "tau", "must be in (0, 1]");
  need(exploration_noise >= 0 && target_noise >= 0 && target_noise_clip >= 0,
       "exploration_noise, target_noise and target_noise_clip", "must not be negative");
  need(policy_delay >= 1, "policy_delay", "must be at least 1");
  need(alpha > 0, "alpha", "must be positive");
  need(alpha_lr > 0, "alpha_lr", "must be positive");
}

core::Json ActorCriticConfig::to_json() const {
  core::Json out = {{"algo", actor_critic_name(kind, centralized)},
                    {"actor_lr", actor_lr},
                    {"critic_lr", critic_lr},
                    {"tau", tau}};
  add_shared_fields(*this, out);
  if (kind != ActorCriticKind::kMasac) out["exploration_noise"] = exploration_noise;
  if (kind == ActorCriticKind::kMatd3) {
    out["policy_delay"] = policy_delay;
    out["target_noise"] = target_noise;
    out["target_noise_clip"] = target_noise_clip;
  }
  if (kind == ActorCriticKind::kMasac) {
    out["alpha"] = alpha;
    out["tune_alpha"] = tune_alpha;
    out["alpha_lr"] = alpha_lr;
    out["target_entropy"] = target_entropy;
  }
  return out;
}

SquashedNumber squashed_number(float mean, float log_std, float eps, float low, float high) {
  const float h = high - low;
  const float sigma = std::exp(log_std);
  const float t = std::tanh(mean + sigma * eps);
  SquashedNumber out;
  out.action = low + 0.5f * h * (t + 1.0f);
  const double slope = 0.5 * static_cast<double>(h) * (1.0 - static_cast<double>(t) * t);
  out.action_by_mean = slope;
  out.action_by_log_std = slope * static_cast<double>(sigma * eps);
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  out.log_prob =
      -0.5 * static_cast<double>(eps) * eps - log_std - kHalfLog2Pi - std::log(slope + 1e-6);
  // ∂/∂x of −log(slope + 1e-6): h·t·(1 − t²)/(slope + 1e-6).
  const double by_x =
      static_cast<double>(h) * t * (1.0 - static_cast<double>(t) * t) / (slope + 1e-6);
  out.log_prob_by_mean = by_x;
  out.log_prob_by_log_std = -1.0 + by_x * static_cast<double>(sigma * eps);
  return out;
}

namespace {

constexpr float kLogStdMin = -20.0f, kLogStdMax = 2.0f;

// One group's networks: its actor (with a target copy and an acting copy of E columns), its one
// or two critics with their targets, and MASAC's temperature (log α with Adam's moments).
struct GroupNets {
  GroupNets(const std::vector<int>& actor_sizes, const std::vector<int>& critic_sizes, int critics)
      : actor(actor_sizes, policy::Activation::kRelu),
        target_actor(actor_sizes, policy::Activation::kRelu),
        acting(actor_sizes, policy::Activation::kRelu) {
    for (int c = 0; c < critics; ++c) {
      critic.emplace_back(critic_sizes, policy::Activation::kRelu);
      target_critic.emplace_back(critic_sizes, policy::Activation::kRelu);
    }
  }
  DenseNet actor, target_actor, acting;
  std::vector<DenseNet> critic, target_critic;
  double log_alpha = 0, alpha_m = 0, alpha_v = 0;
  long long alpha_steps = 0;
};

class Learner final : public OffPolicyLearner {
 public:
  Learner(const rl::BatchSpec& spec, const ActorCriticConfig& config,
          const MultiAgentReplay& replay, ActorCriticResult& result,
          const std::function<void(const ActorCriticReport&)>& on_report)
      : spec_(spec),
        config_(config),
        replay_(replay),
        result_(result),
        on_report_(on_report),
        explore_(core::Rng::stream(config.seed, "ac.explore")),
        sample_(core::Rng::stream(config.seed, "ac.minibatch")),
        noise_(core::Rng::stream(config.seed, "ac.noise")),
        sac_(config.kind == ActorCriticKind::kMasac) {
    int offset = 0;
    for (int i = 0; i < spec.agents; ++i) {
      action_offset_.push_back(offset);
      offset += spec.group_of(i).action_width;
    }
    core::Rng init = core::Rng::stream(config.seed, "ac.init");
    const int critics = config.kind == ActorCriticKind::kMaddpg ? 1 : 2;
    for (const auto& g : spec.groups) {
      const int outputs = sac_ ? 2 * g.action_width : g.action_width;
      const auto actor_sizes =
          hidden_layer_sizes(g.observation_size, config.hidden, config.layers, outputs);
      const auto critic_sizes =
          hidden_layer_sizes(critic_inputs(g), config.hidden, config.layers, 1);
      GroupNets& nets = nets_.emplace_back(actor_sizes, critic_sizes, critics);
      nets.actor.initialize(init, std::sqrt(2.0f), 0.01f);
      nets.target_actor.copy_parameters_from(nets.actor);
      nets.acting.copy_parameters_from(nets.actor);
      for (std::size_t c = 0; c < nets.critic.size(); ++c) {
        nets.critic[c].initialize(init, std::sqrt(2.0f), 1.0f);
        nets.target_critic[c].copy_parameters_from(nets.critic[c]);
      }
      nets.log_alpha = std::log(static_cast<double>(config.alpha));
    }
  }

  void act(long long env_steps, std::span<const float> obs, std::span<const float>,
           std::span<const std::uint8_t>, std::span<int>, std::span<float> actions) override {
    const auto width = static_cast<std::size_t>(spec_.action_total());
    const bool random = env_steps < config_.warmup;
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      const auto& group = spec_.groups[g];
      const auto m = group.agents.size();
      const auto w = static_cast<std::size_t>(group.action_width);
      const Eigen::MatrixXf* u = nullptr;
      if (!random) {
        gather_observations(spec_, group, obs.data(), {}, static_cast<std::size_t>(spec_.envs),
                            acting_inputs_);
        u = &nets_[g].acting.forward(acting_inputs_);
      }
      for (std::size_t e = 0; e < static_cast<std::size_t>(spec_.envs); ++e)
        for (std::size_t j = 0; j < m; ++j) {
          float* out =
              actions.data() + e * width +
              static_cast<std::size_t>(action_offset_[static_cast<std::size_t>(group.agents[j])]);
          const auto col = static_cast<Eigen::Index>(e * m + j);
          for (std::size_t d = 0; d < w; ++d)
            out[d] = random
                         ? static_cast<float>(explore_.uniform(group.action_low, group.action_high))
                         : behaviour(*u, group, col, static_cast<Eigen::Index>(d));
        }
    }
  }

  void update(const MultiAgentReplay&) override {
    const auto b = static_cast<std::size_t>(config_.batch);
    picks_.resize(b);
    for (auto& p : picks_)
      p = static_cast<std::size_t>(sample_.below(static_cast<std::uint64_t>(replay_.size)));
    picked_columns(replay_.continuous, replay_.width, picks_, joint_);
    if (config_.centralized) {
      picked_columns(replay_.s, replay_.state, picks_, states_);
      picked_columns(replay_.s2, replay_.state, picks_, next_states_);
    }
    next_actions();
    for (std::size_t g = 0; g < nets_.size(); ++g) critic_loss_ += update_critics(g);
    ++updates_;
    const bool delayed =
        config_.kind == ActorCriticKind::kMatd3 && updates_ % config_.policy_delay != 0;
    if (delayed) return;
    for (std::size_t g = 0; g < nets_.size(); ++g) {
      actor_loss_ += update_actor(g);
      ++actor_updates_;
      GroupNets& nets = nets_[g];
      nets.acting.copy_parameters_from(nets.actor);
      if (!sac_) nets.target_actor.soft_update_from(nets.actor, config_.tau);
      for (std::size_t c = 0; c < nets.critic.size(); ++c)
        nets.target_critic[c].soft_update_from(nets.critic[c], config_.tau);
    }
  }

  void report(const OffPolicyProgress& progress) override {
    ActorCriticReport r;
    r.env_steps = progress.env_steps;
    r.updates = updates_;
    r.episodes = progress.episodes;
    r.mean_return = progress.mean_return;
    r.seconds = progress.seconds;
    r.update_seconds = progress.update_seconds;
    r.critic_loss = critic_updates_ > 0 ? critic_loss_ / static_cast<double>(critic_updates_) : 0;
    r.actor_loss = actor_updates_ > 0 ? actor_loss_ / static_cast<double>(actor_updates_) : 0;
    r.alpha = sac_ ? std::exp(nets_.front().log_alpha) : 0.0;
    result_.reports.push_back(r);
    if (on_report_) on_report_(r);
    critic_loss_ = actor_loss_ = 0;
    critic_updates_ = actor_updates_ = 0;
  }

  std::vector<policy::SharedActorPolicy> actors() const {
    std::vector<policy::SharedActorPolicy> out;
    for (std::size_t g = 0; g < nets_.size(); ++g) {
      const auto& group = spec_.groups[g];
      const policy::Mlp full = nets_[g].actor.to_mlp();
      std::vector<int> sizes = full.sizes();
      sizes.back() = group.action_width;  // MASAC's: the mean's rows only
      policy::Mlp mlp(sizes, policy::Activation::kRelu, policy::Activation::kTanh);
      for (int l = 0; l < full.num_layers(); ++l) {
        mlp.weight(l) = full.weight(l).topRows(mlp.weight(l).rows());
        mlp.bias(l) = full.bias(l).head(mlp.bias(l).size());
      }
      out.push_back(policy::SharedActorPolicy::continuous(std::move(mlp), group.action_low,
                                                          group.action_high));
    }
    return out;
  }

 private:
  int critic_inputs(const rl::AgentGroup& g) const {
    if (!config_.centralized) return g.observation_size + g.action_width;
    const int onehot = g.agents.size() > 1 ? static_cast<int>(g.agents.size()) : 0;
    return spec_.state_size + spec_.action_total() + onehot;
  }

  // The behaviour's number d of column col of group g's acting pass: MADDPG's and MATD3's with
  // Gaussian noise, MASAC's drawn from its policy.
  float behaviour(const Eigen::MatrixXf& u, const rl::AgentGroup& group, Eigen::Index col,
                  Eigen::Index d) {
    const float low = group.action_low, high = group.action_high;
    if (sac_) {
      const float log_std = std::clamp(u(d + group.action_width, col), kLogStdMin, kLogStdMax);
      return squashed_number(u(d, col), log_std, static_cast<float>(explore_.normal()), low, high)
          .action;
    }
    const float a =
        squashed_number(u(d, col), 0.0f, 0.0f, low, high).action +
        static_cast<float>(explore_.normal()) * config_.exploration_noise * (high - low);
    return std::clamp(a, low, high);
  }

  // Every group's next action of the minibatch into next_joint_ (the target actors' with MATD3's
  // clipped noise; MASAC's drawn from the current actors, their log-probabilities into
  // next_log_prob_[g]).
  void next_actions() {
    next_joint_.resize(joint_.rows(), joint_.cols());
    next_log_prob_.resize(nets_.size());
    for (std::size_t g = 0; g < nets_.size(); ++g) {
      const auto& group = spec_.groups[g];
      gather_observations(spec_, group, replay_.o2.data(), picks_, picks_.size(), inputs_);
      DenseNet& net = sac_ ? nets_[g].actor : nets_[g].target_actor;
      const Eigen::MatrixXf& u = net.forward(inputs_);
      const float low = group.action_low, high = group.action_high;
      const auto m = group.agents.size();
      next_log_prob_[g].resize(static_cast<Eigen::Index>(picks_.size() * m));
      for (std::size_t k = 0; k < picks_.size(); ++k)
        for (std::size_t j = 0; j < m; ++j) {
          const auto col = static_cast<Eigen::Index>(k * m + j);
          const auto row =
              static_cast<Eigen::Index>(action_offset_[static_cast<std::size_t>(group.agents[j])]);
          double log_prob = 0;
          for (Eigen::Index d = 0; d < group.action_width; ++d) {
            float a = 0;
            if (sac_) {
              const float log_std =
                  std::clamp(u(d + group.action_width, col), kLogStdMin, kLogStdMax);
              const SquashedNumber x = squashed_number(
                  u(d, col), log_std, static_cast<float>(noise_.normal()), low, high);
              a = x.action;
              log_prob += x.log_prob;
            } else {
              a = squashed_number(u(d, col), 0.0f, 0.0f, low, high).action;
              if (config_.kind == ActorCriticKind::kMatd3) {
                const float clip = config_.target_noise_clip * (high - low);
                const float n = std::clamp(
                    static_cast<float>(noise_.normal()) * config_.target_noise * (high - low),
                    -clip, clip);
                a = std::clamp(a + n, low, high);
              }
            }
            next_joint_(row + d, static_cast<Eigen::Index>(k)) = a;
          }
          next_log_prob_[g](col) = static_cast<float>(log_prob);
        }
    }
  }

  // The critic's inputs of group g (columns k·m + j): the state, joint action and one-hot index,
  // or the agent's observation (from `observations`, [slot] rows) and its own action.
  void critic_input(std::size_t g, const Eigen::MatrixXf& states, const Eigen::MatrixXf& joint,
                    const std::vector<float>& observations, Eigen::MatrixXf& out) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto cols = static_cast<Eigen::Index>(picks_.size() * m);
    out.resize(nets_[g].critic.front().input_size(), cols);
    if (!config_.centralized) {
      gather_observations(spec_, group, observations.data(), picks_, picks_.size(), inputs_);
      out.topRows(group.observation_size) = inputs_;
      for (std::size_t k = 0; k < picks_.size(); ++k)
        for (std::size_t j = 0; j < m; ++j)
          out.col(static_cast<Eigen::Index>(k * m + j)).tail(group.action_width) =
              joint.col(static_cast<Eigen::Index>(k))
                  .segment(action_offset_[static_cast<std::size_t>(group.agents[j])],
                           group.action_width);
      return;
    }
    const auto s = static_cast<Eigen::Index>(spec_.state_size);
    const auto w = static_cast<Eigen::Index>(spec_.action_total());
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        auto col = out.col(static_cast<Eigen::Index>(k * m + j));
        col.head(s) = states.col(static_cast<Eigen::Index>(k));
        col.segment(s, w) = joint.col(static_cast<Eigen::Index>(k));
        if (m > 1) {
          col.tail(static_cast<Eigen::Index>(m)).setZero();
          col(s + w + static_cast<Eigen::Index>(j)) = 1.0f;
        }
      }
  }

  // The smaller of the target critics (one for MADDPG) at the next step, minus α·log π′ (MASAC).
  void target_values(std::size_t g) {
    critic_input(g, next_states_, next_joint_, replay_.o2, critic_inputs_);
    GroupNets& nets = nets_[g];
    target_ = nets.target_critic[0].forward(critic_inputs_);
    for (std::size_t c = 1; c < nets.target_critic.size(); ++c)
      target_ = target_.cwiseMin(nets.target_critic[c].forward(critic_inputs_));
    if (sac_) target_ -= static_cast<float>(std::exp(nets.log_alpha)) * next_log_prob_[g];
  }

  // One step of group g's critics on the TD targets; returns their mean squared error.
  double update_critics(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    target_values(g);
    const auto cols = static_cast<Eigen::Index>(picks_.size() * m);
    y_.resize(cols);
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto col = static_cast<Eigen::Index>(k * m + j);
        const std::size_t t =
            picks_[k] * replay_.agents + static_cast<std::size_t>(group.agents[j]);
        y_(col) = static_cast<float>(
            replay_.reward(t) +
            config_.gamma * (replay_.terminated[t] ? 0.0 : static_cast<double>(target_(col))));
      }
    critic_input(g, states_, joint_, replay_.o, critic_inputs_);
    GroupNets& nets = nets_[g];
    double loss = 0;
    for (auto& critic : nets.critic) {
      const Eigen::MatrixXf& q = critic.forward(critic_inputs_);
      gradient_ = q - y_;
      loss += static_cast<double>(gradient_.squaredNorm()) / static_cast<double>(cols);
      gradient_ *= 2.0f / static_cast<float>(cols);
      critic.backward(gradient_);
    }
    step(nets.critic, config_.critic_lr);
    ++critic_updates_;
    return loss / static_cast<double>(nets.critic.size());
  }

  // Adam on `nets` with their gradient clipped together to max_grad_norm.
  void step(std::vector<DenseNet>& nets, float lr) {
    double squares = 0;
    for (const DenseNet& net : nets) {
      const double norm = net.gradient_norm();
      squares += norm * norm;
    }
    const float scale = clip_scale(static_cast<float>(std::sqrt(squares)), config_.max_grad_norm);
    for (DenseNet& net : nets) net.scaled_adam_step(lr, scale);
  }

  // The group's current actions of the minibatch into actor_joint_ (the other groups' from the
  // replay), with what the actor's gradient needs: tanh of each number, MASAC's noise, log π.
  void current_actions(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto w = group.action_width;
    gather_observations(spec_, group, replay_.o.data(), picks_, picks_.size(), actor_inputs_);
    const Eigen::MatrixXf& u = nets_[g].actor.forward(actor_inputs_);
    actor_joint_ = joint_;
    const auto cols = static_cast<Eigen::Index>(picks_.size() * m);
    by_mean_.resize(w, cols);
    by_log_std_.resize(w, cols);
    log_prob_by_mean_.resize(w, cols);
    log_prob_by_log_std_.resize(w, cols);
    log_prob_.setZero(cols);
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto col = static_cast<Eigen::Index>(k * m + j);
        const auto row =
            static_cast<Eigen::Index>(action_offset_[static_cast<std::size_t>(group.agents[j])]);
        for (Eigen::Index d = 0; d < w; ++d) {
          const float raw = sac_ ? u(d + w, col) : 0.0f;
          const float log_std = std::clamp(raw, kLogStdMin, kLogStdMax);
          const float eps = sac_ ? static_cast<float>(noise_.normal()) : 0.0f;
          const SquashedNumber x =
              squashed_number(u(d, col), log_std, eps, group.action_low, group.action_high);
          actor_joint_(row + d, static_cast<Eigen::Index>(k)) = x.action;
          log_prob_(col) += static_cast<float>(x.log_prob);
          // The actor loss's numbers per output: ∂L/∂a times ∂a/∂output, then α·∂log π/∂output
          // (update_actor); the log-std clamped is a constant.
          const bool clamped = raw < kLogStdMin || raw > kLogStdMax;
          by_mean_(d, col) = static_cast<float>(x.action_by_mean);
          log_prob_by_mean_(d, col) = static_cast<float>(x.log_prob_by_mean);
          by_log_std_(d, col) = clamped ? 0.0f : static_cast<float>(x.action_by_log_std);
          log_prob_by_log_std_(d, col) = clamped ? 0.0f : static_cast<float>(x.log_prob_by_log_std);
        }
      }
  }

  // ∂(−Σ Q)/∂a of the group's current actions (per column, w × cols) through its critics (the
  // smaller of the twins for MASAC, the first otherwise); the critics' parameters untouched.
  void action_gradient(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto w = group.action_width;
    const auto cols = static_cast<Eigen::Index>(picks_.size() * m);
    critic_input(g, states_, actor_joint_, replay_.o, critic_inputs_);
    GroupNets& nets = nets_[g];
    const std::size_t used = sac_ ? nets.critic.size() : 1;
    q_.resize(static_cast<Eigen::Index>(used), cols);
    for (std::size_t c = 0; c < used; ++c)
      q_.row(static_cast<Eigen::Index>(c)) = nets.critic[c].forward(critic_inputs_);
    action_gradient_.setZero(w, cols);
    q_mean_ = 0;
    for (std::size_t c = 0; c < used; ++c) {
      gradient_.resize(cols);
      for (Eigen::Index col = 0; col < cols; ++col) {
        // The column's smaller twin (the first on ties) carries its gradient.
        const bool owner =
            used == 1 || (c == 0 ? q_(0, col) <= q_(1, col) : q_(1, col) < q_(0, col));
        gradient_(col) = owner ? -1.0f / static_cast<float>(cols) : 0.0f;
        if (owner) q_mean_ += static_cast<double>(q_(static_cast<Eigen::Index>(c), col));
      }
      DenseNet& critic = nets.critic[c];  // its last forward: these inputs
      critic.want_input_gradient(true);
      critic.backward(gradient_, false);  // the critic is not trained by the actor's loss
      critic.want_input_gradient(false);
      add_action_rows(g, critic.input_gradient());
    }
    q_mean_ /= static_cast<double>(cols);
  }

  // The rows of a critic's input gradient that are the group's actions, summed per action.
  void add_action_rows(std::size_t g, const Eigen::MatrixXf& input_gradient) {
    const auto& group = spec_.groups[g];
    const auto m = group.agents.size();
    const auto w = group.action_width;
    for (std::size_t k = 0; k < picks_.size(); ++k)
      for (std::size_t j = 0; j < m; ++j) {
        const auto col = static_cast<Eigen::Index>(k * m + j);
        if (!config_.centralized) {
          action_gradient_.col(col) += input_gradient.col(col).tail(w);
          continue;
        }
        for (std::size_t jj = 0; jj < m; ++jj) {  // column (k, j) sees every agent's action
          const auto row = static_cast<Eigen::Index>(
              spec_.state_size + action_offset_[static_cast<std::size_t>(group.agents[jj])]);
          action_gradient_.col(static_cast<Eigen::Index>(k * m + jj)) +=
              input_gradient.col(col).segment(row, w);
        }
      }
  }

  // One step of group g's actor (and MASAC's α); returns the actor's loss.
  double update_actor(std::size_t g) {
    const auto& group = spec_.groups[g];
    const auto w = group.action_width;
    current_actions(g);
    action_gradient(g);
    GroupNets& nets = nets_[g];
    const auto cols = action_gradient_.cols();
    const double alpha = std::exp(nets.log_alpha);
    const float a_scale = static_cast<float>(alpha) / static_cast<float>(cols);
    actor_gradient_.resize(sac_ ? 2 * w : w, cols);
    actor_gradient_.topRows(w) = action_gradient_.cwiseProduct(by_mean_);
    if (sac_) {  // L = (α·log π − Q)/cols per column
      actor_gradient_.topRows(w) += a_scale * log_prob_by_mean_;
      actor_gradient_.bottomRows(w) =
          action_gradient_.cwiseProduct(by_log_std_) + a_scale * log_prob_by_log_std_;
    }
    nets.actor.backward(actor_gradient_);
    nets.actor.adam_step(config_.actor_lr, config_.max_grad_norm);
    const double mean_log_prob = sac_ ? static_cast<double>(log_prob_.mean()) : 0.0;
    if (sac_ && config_.tune_alpha) step_alpha(nets, mean_log_prob, w);
    return alpha * mean_log_prob - q_mean_;
  }

  // Adam on log α: J = −α·(log π + H̄), H̄ = target_entropy per number × the action's numbers.
  void step_alpha(GroupNets& nets, double mean_log_prob, int w) {
    const double target = static_cast<double>(config_.target_entropy) * w;
    const double grad = -std::exp(nets.log_alpha) * (mean_log_prob + target);
    nets.alpha_steps += 1;
    nets.alpha_m = 0.9 * nets.alpha_m + 0.1 * grad;
    nets.alpha_v = 0.999 * nets.alpha_v + 0.001 * grad * grad;
    const double m = nets.alpha_m / (1 - std::pow(0.9, static_cast<double>(nets.alpha_steps)));
    const double v = nets.alpha_v / (1 - std::pow(0.999, static_cast<double>(nets.alpha_steps)));
    nets.log_alpha -= static_cast<double>(config_.alpha_lr) * m / (std::sqrt(v) + 1e-8);
  }

  const rl::BatchSpec& spec_;
  const ActorCriticConfig& config_;
  const MultiAgentReplay& replay_;
  ActorCriticResult& result_;
  const std::function<void(const ActorCriticReport&)>& on_report_;
  core::Rng explore_, sample_, noise_;
  bool sac_;
  std::vector<int> action_offset_;  // where agent i's numbers start in a joint action
  std::vector<GroupNets> nets_;
  long long updates_ = 0, critic_updates_ = 0, actor_updates_ = 0;
  double critic_loss_ = 0, actor_loss_ = 0, q_mean_ = 0;
  std::vector<std::size_t> picks_;
  std::vector<Eigen::RowVectorXf> next_log_prob_;
  Eigen::MatrixXf acting_inputs_, inputs_, actor_inputs_, critic_inputs_, joint_, next_joint_,
      actor_joint_, states_, next_states_, q_, action_gradient_, actor_gradient_, by_mean_,
      by_log_std_, log_prob_by_mean_, log_prob_by_log_std_;
  Eigen::RowVectorXf target_, y_, gradient_, log_prob_;
};

}  // namespace

ActorCriticResult train_actor_critic(
    rl::MultiAgentBatch& batch, const ActorCriticConfig& config,
    const std::function<void(const ActorCriticReport&)>& on_report) {
  config.validate();
  const rl::BatchSpec& spec = batch.spec();
  require_fitting_batch(spec, actor_critic_name(config.kind, config.centralized), true,
                        config.envs);
  MultiAgentReplay replay(spec, config.buffer, config.standardize_rewards);
  ActorCriticResult result;
  Learner learner(spec, config, replay, result, on_report);
  run_off_policy(batch, schedule_of(config), learner, replay);
  result.actors = learner.actors();
  return result;
}

}  // namespace coral::algos::marl
