#include "algos/deep/dqn.h"

#include <algorithm>
#include <memory>

#include "policy/features.h"
#include "policy/linear.h"
#include "policy/replay_buffer.h"

namespace coral::algos::deep {

DqnConfig DqnConfig::modern() {
  DqnConfig c;
  c.hidden = {64, 64};
  c.activation = policy::Activation::kRelu;
  c.optimizer = DqnOptimizer::kAdam;
  c.learning_rate = 1e-3;
  c.loss = DqnLoss::kHuber;
  c.update_every_step = true;
  c.steps_per_update = 1;
  c.updates_per_episode = 0;
  c.warmup = 1000;
  c.batch_size = 32;
  c.target_sync_interval = 250;
  c.episodes = 600;
  return c;
}

DqnConfig DqnConfig::preset(const std::string& name) {
  if (name == "thesis") return thesis();
  if (name == "modern") return modern();
  throw core::Error("unknown DQN preset \"" + name + "\"", "expected thesis or modern");
}

void DqnConfig::validate() const {
  check_common(episodes, gamma);
  if (hidden.empty()) throw core::Error("dqn: at least one hidden layer is needed");
  if (!(learning_rate > 0.0)) throw core::Error("dqn: learning_rate must be positive");
  if (replay_capacity < 1) throw core::Error("dqn: replay_capacity must be positive");
  if (steps_per_update < 1) throw core::Error("dqn: steps_per_update must be at least 1");
  if (batch_size < 1) throw core::Error("dqn: batch_size must be at least 1");
  if (updates_per_episode < 0 || target_sync_interval < 0) {
    throw core::Error("dqn: updates_per_episode and target_sync_interval must not be negative");
  }
  if (!(huber_delta > 0.0)) throw core::Error("dqn: huber_delta must be positive");
  if (!(test_epsilon >= 0.0 && test_epsilon <= 1.0))
    throw core::Error("dqn: test_epsilon must lie in [0, 1]");
}

namespace {

struct Transition {
  int state = 0;
  int action = 0;
  int next_state = 0;
  bool terminal = false;
  double reward = 0.0;
};

/// The learner's state: networks, replay, buffers; nothing is allocated per step.
class DqnLearner {
 public:
  DqnLearner(const envs::GridWorld& world, const DqnConfig& config)
      : config_(config),
        planes_(geometry_of(world.config())),
        replay_(config.replay_capacity),
        rng_(core::Rng::stream(config.seed, "dqn")),
        replay_rng_(core::Rng::stream(config.seed, "dqn-replay")),
        online_(sizes(planes_.size(), config.hidden), config.activation),
        gradient_(Eigen::VectorXd::Zero(envs::kNumActions)) {
    core::Rng init = core::Rng::stream(config.seed, "dqn-init");
    online_.initialize(init);
    if (config.target_sync_interval > 0) {
      target_ = std::make_unique<policy::Mlp>(online_);
    }
  }

  int act(int state, std::uint64_t threshold) {
    const std::uint64_t u = rng_.next();
    if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % envs::kNumActions);
    return greedy(online_.forward_sparse(planes_.active(state)));
  }

  void remember(const Transition& t) { replay_.push(t); }
  const policy::ReplayBuffer<Transition>& replay() const { return replay_; }

  /// One gradient step on `batch_size` sampled transitions.
  void update() {
    const double scale = 1.0 / config_.batch_size;
    for (int n = 0; n < config_.batch_size; ++n) {
      const Transition& t = replay_.sample(replay_rng_);
      double y = t.reward;
      if (!t.terminal) {
        policy::Mlp& bootstrap = target_ ? *target_ : online_;
        y += config_.gamma * bootstrap.forward_sparse(planes_.active(t.next_state)).maxCoeff();
      }
      const double q = online_.forward_sparse(planes_.active(t.state))[t.action];
      double error = q - y;
      if (config_.loss == DqnLoss::kHuber)
        error = std::clamp(error, -config_.huber_delta, config_.huber_delta);
      gradient_.setZero();
      gradient_[t.action] = error * scale;
      online_.backward(gradient_);
    }
    if (config_.optimizer == DqnOptimizer::kSgd) {
      online_.sgd_step(config_.learning_rate);
    } else {
      online_.adam_step(config_.learning_rate, {}, /*lazy_first_layer=*/true);
    }
    ++updates_;
    if (target_ && updates_ % static_cast<std::uint64_t>(config_.target_sync_interval) == 0) {
      target_->copy_parameters_from(online_);
    }
  }

  std::uint64_t updates() const { return updates_; }
  policy::Mlp& network() { return online_; }

 private:
  static std::vector<int> sizes(int inputs, const std::vector<int>& hidden) {
    std::vector<int> s{inputs};
    s.insert(s.end(), hidden.begin(), hidden.end());
    s.push_back(envs::kNumActions);
    return s;
  }
  static int greedy(const Eigen::VectorXd& q) {
    int best = 0;
    for (int a = 1; a < q.size(); ++a) {
      if (q[a] > q[best]) best = a;
    }
    return best;
  }

  const DqnConfig& config_;
  policy::OneHotPlanes planes_;
  policy::ReplayBuffer<Transition> replay_;
  core::Rng rng_, replay_rng_;
  policy::Mlp online_;
  std::unique_ptr<policy::Mlp> target_;
  Eigen::VectorXd gradient_;
  std::uint64_t updates_ = 0;
};

}  // namespace

DqnResult train_dqn(envs::GridWorld& world, const DqnConfig& config,
                    const EpisodeCallback& on_episode) {
  config.validate();
  DqnLearner learner(world, config);
  DqnResult result;
  result.episodes.reserve(static_cast<std::size_t>(config.episodes));
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "env").next();
  std::uint64_t step_count = 0;
  for (int episode = 1; episode <= config.episodes; ++episode) {
    const std::uint64_t threshold = policy::epsilon_threshold(config.epsilon.at(episode));
    int state = episode == 1 ? world.reset(env_seed) : world.reset();
    EpisodeRecord record{episode, 0, 0.0, false};
    for (;;) {
      const int action = learner.act(state, threshold);
      const auto step = world.step(action);
      record.ret += step.reward;
      learner.remember({state, action, step.observation, step.terminated, step.reward});
      ++step_count;
      if (config.update_every_step && step_count % config.steps_per_update == 0 &&
          learner.replay().size() >= std::max<std::size_t>(config.warmup, 1)) {
        learner.update();
      }
      if (step.done()) {
        record.terminated = step.terminated;
        break;
      }
      state = step.observation;
    }
    if (learner.replay().full()) {
      for (int n = 0; n < config.updates_per_episode; ++n) learner.update();
    }
    finish_episode(result, record, world.steps(), on_episode);
  }
  result.updates = learner.updates();
  result.network = std::move(learner.network());
  return result;
}

}  // namespace coral::algos::deep
