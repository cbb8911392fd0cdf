#include "algos/marl/marl.h"

#include <cmath>

namespace coral::algos::marl {

namespace {

using policy::SoftmaxLinearPolicy;
using policy::TeamFeatures;
using policy::TeamPolicy;
using policy::XY;

void fill_uniform(SoftmaxLinearPolicy& w, core::Rng& rng) {
  for (double& x : w.weights()) x = rng.uniform();
}

void to_xy(const envs::Positions& p, std::vector<XY>& out) {
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] = {static_cast<double>(p[i].x), static_cast<double>(p[i].y)};
}

double dot(const std::vector<double>& w, const double* x, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += w[k] * x[k];
  return s;
}

/// Everything a training run keeps between steps; nothing here allocates per step.
struct Learner {
  const MarlConfig& config;
  envs::CoverageWorld& world;
  TeamPolicy policy;
  int n, size;
  core::Rng rng;
  std::vector<XY> xy;
  std::vector<double> phi, phi_next, psi, psi_next;
  std::vector<double> probabilities;  // per agent, 16 each
  std::vector<int> actions;
  int joint = 0;

  Learner(const MarlConfig& c, envs::CoverageWorld& w, TeamFeatures features)
      : config(c),
        world(w),
        policy(marl_method_name(c.method), std::move(features),
               c.method == MarlMethod::kActorCritic ? policy::ActionRule::kSoftmax
                                                    : policy::ActionRule::kEpsilonGreedy,
               c.method == MarlMethod::kCentralizedQ),
        n(w.num_agents()),
        size(policy.features().size()),
        rng(core::Rng::stream(c.seed, "marl-" + marl_method_name(c.method))),
        xy(n),
        phi(static_cast<std::size_t>(n) * size),
        phi_next(phi.size()),
        psi(TeamFeatures::kCriticSize),
        psi_next(TeamFeatures::kCriticSize),
        probabilities(static_cast<std::size_t>(n) * SoftmaxLinearPolicy::kMaxActions),
        actions(n) {
    core::Rng init = core::Rng::stream(c.seed, "marl-init");
    for (auto& w8 : policy.weights()) fill_uniform(w8, init);
    if (c.method == MarlMethod::kActorCritic) {
      for (double& x : policy.critic()) x = init.uniform();
    }
  }

  const double* phi_of(const std::vector<double>& f, int agent) const {
    return f.data() + static_cast<std::size_t>(policy.features().shared() ? 0 : agent) * size;
  }

  /// Chooses the actions in the current state (features in `phi`).
  void choose(std::uint64_t threshold) {
    auto& weights = policy.weights();
    if (config.method == MarlMethod::kCentralizedQ) {
      const std::uint64_t u = rng.next();
      const auto& w = weights[0];
      joint = (u >> 32) < threshold
                  ? static_cast<int>((u & 0xFFFFFFFFu) % static_cast<unsigned>(w.num_actions()))
                  : w.most_probable(phi.data());
      int rest = joint;
      for (int i = n - 1; i >= 0; --i) {
        actions[i] = rest % 4;
        rest /= 4;
      }
      return;
    }
    for (int i = 0; i < n; ++i) {
      const double* f = phi_of(phi, i);
      if (config.method == MarlMethod::kHystereticQ) {
        const std::uint64_t u = rng.next();
        actions[i] = (u >> 32) < threshold ? static_cast<int>((u & 0xFFFFFFFFu) % 4u)
                                           : weights[i].most_probable(f);
      } else {
        double* p =
            probabilities.data() + static_cast<std::size_t>(i) * SoftmaxLinearPolicy::kMaxActions;
        weights[i].probabilities(f, p);
        actions[i] = weights[i].sample(p, rng);
      }
    }
  }

  static double max_value(const SoftmaxLinearPolicy& w, const double* f) {
    double best = w.dot(f, 0);
    for (int a = 1; a < w.num_actions(); ++a) best = std::max(best, w.dot(f, a));
    return best;
  }

  /// The update for the transition just taken (next-state features in phi_next / psi_next).
  void update(double reward, bool terminated) {
    auto& weights = policy.weights();
    const double gamma = config.gamma;
    switch (config.method) {
      case MarlMethod::kCentralizedQ: {
        auto& w = weights[0];
        const double q = w.dot(phi.data(), joint);
        const double target = terminated ? reward : reward + gamma * max_value(w, phi_next.data());
        w.add_scaled_features(phi.data(), joint, config.alpha * (target - q));
        break;
      }
      case MarlMethod::kHystereticQ:
        for (int i = 0; i < n; ++i) {
          const double* f = phi_of(phi, i);
          const double q = weights[i].dot(f, actions[i]);
          const double target =
              terminated ? reward : reward + gamma * max_value(weights[i], phi_of(phi_next, i));
          const double delta = target - q;
          weights[i].add_scaled_features(f, actions[i],
                                         (delta >= 0 ? config.alpha : config.beta) * delta);
        }
        break;
      case MarlMethod::kActorCritic: {
        auto& critic = policy.critic();
        const int m = TeamFeatures::kCriticSize;
        const double v = dot(critic, psi.data(), m);
        const double delta =
            (terminated ? reward : reward + gamma * dot(critic, psi_next.data(), m)) - v;
        for (int k = 0; k < m; ++k) critic[k] += config.critic_lr * delta * psi[k];
        for (int i = 0; i < n; ++i) {
          weights[i].add_scaled_log_gradient(
              phi_of(phi, i), actions[i],
              probabilities.data() + static_cast<std::size_t>(i) * SoftmaxLinearPolicy::kMaxActions,
              config.actor_lr * delta);
        }
        break;
      }
    }
  }
};

}  // namespace

MarlMethod marl_method_from_name(const std::string& name) {
  if (name == "cq") return MarlMethod::kCentralizedQ;
  if (name == "hq") return MarlMethod::kHystereticQ;
  if (name == "maac") return MarlMethod::kActorCritic;
  throw core::Error("unknown multi-agent method \"" + name + "\"", "use cq, hq or maac");
}

std::string marl_method_name(MarlMethod method) {
  switch (method) {
    case MarlMethod::kCentralizedQ:
      return "cq";
    case MarlMethod::kHystereticQ:
      return "hq";
    case MarlMethod::kActorCritic:
      return "maac";
  }
  return "?";
}

core::Json MarlConfig::to_json() const {
  return {{"algo", marl_method_name(method)},
          {"episodes", episodes},
          {"gamma", gamma},
          {"alpha", alpha},
          {"beta", beta},
          {"actor_lr", actor_lr},
          {"critic_lr", critic_lr},
          {"epsilon_start", epsilon_start},
          {"epsilon_end", epsilon_end},
          {"epsilon_schedule", "linear"},
          {"features", policy::team_feature_set_name(features)},
          {"neighbour_range", neighbour_range},
          {"seed", seed}};
}

policy::TeamFeatures make_team_features(const envs::CoverageWorld& world,
                                        const MarlConfig& config) {
  std::vector<XY> goals;
  for (const auto& g : world.goals())
    goals.push_back({static_cast<double>(g.x), static_cast<double>(g.y)});
  const auto& c = world.config();
  const double range =
      config.neighbour_range > 0 ? config.neighbour_range : c.collision_distance + 3.0 * c.move;
  return TeamFeatures(config.features, std::move(goals), c.max_distance(), range);
}

MarlResult train_marl(envs::CoverageWorld& world, const MarlConfig& config,
                      const std::function<void(const MarlEpisode&)>& on_episode) {
  if (config.episodes < 1) throw core::Error("the number of episodes must be at least 1");
  if (!(config.gamma >= 0 && config.gamma <= 1)) throw core::Error("gamma must lie in [0, 1]");
  Learner learner(config, world, make_team_features(world, config));
  MarlResult result{learner.policy, {}, 0};
  result.episodes.reserve(config.episodes);
  const auto& features = learner.policy.features();
  const std::uint64_t env_seed = core::Rng::stream(config.seed, "marl-env").next();
  for (int episode = 0; episode < config.episodes; ++episode) {
    const double epsilon =
        config.episodes > 1 ? config.epsilon_start + (config.epsilon_end - config.epsilon_start) *
                                                         episode / (config.episodes - 1)
                            : config.epsilon_end;
    const std::uint64_t threshold = policy::epsilon_threshold(epsilon);
    to_xy(episode == 0 ? world.reset(env_seed) : world.reset(), learner.xy);
    features.compute(learner.xy, learner.phi.data());
    if (config.method == MarlMethod::kActorCritic) features.critic(learner.xy, learner.psi.data());
    MarlEpisode record{episode + 1, 0, 0.0, 0};
    for (;;) {
      learner.choose(threshold);
      const auto& step = world.step(learner.actions);
      const double reward = step.rewards[0];
      record.ret += reward;
      const bool terminated = step.terminated[0] != 0;
      to_xy(step.observation, learner.xy);
      features.compute(learner.xy, learner.phi_next.data());
      if (config.method == MarlMethod::kActorCritic)
        features.critic(learner.xy, learner.psi_next.data());
      learner.update(reward, terminated);
      if (step.done()) {
        record.outcome = world.outcome();
        break;
      }
      learner.phi.swap(learner.phi_next);
      learner.psi.swap(learner.psi_next);
    }
    record.steps = world.steps();
    result.total_steps += static_cast<std::uint64_t>(record.steps);
    result.episodes.push_back(record);
    if (on_episode) on_episode(record);
  }
  result.policy = learner.policy;
  result.policy.set_epsilon(config.method == MarlMethod::kActorCritic ? 0.0 : config.epsilon_end);
  return result;
}

std::vector<BlockStats> block_statistics(const std::vector<std::vector<MarlEpisode>>& runs,
                                         int block_size) {
  std::vector<BlockStats> blocks;
  if (runs.empty() || block_size < 1) return blocks;
  const std::size_t episodes = runs[0].size();
  for (std::size_t start = 0; start < episodes; start += block_size) {
    const std::size_t end = std::min(episodes, start + block_size);
    double sum = 0, sq = 0;
    int count = 0, successes = 0;
    for (const auto& run : runs) {
      for (std::size_t e = start; e < end && e < run.size(); ++e) {
        sum += run[e].ret;
        sq += run[e].ret * run[e].ret;
        successes += run[e].outcome == 1;
        ++count;
      }
    }
    BlockStats b;
    b.block = static_cast<int>(start / block_size) + 1;
    b.mean = count ? sum / count : 0.0;
    b.std = count ? std::sqrt(std::max(0.0, sq / count - b.mean * b.mean)) : 0.0;
    b.success_rate = count ? static_cast<double>(successes) / count : 0.0;
    blocks.push_back(b);
  }
  return blocks;
}

TeamEvaluation evaluate_team(envs::CoverageWorld& world, const policy::TeamPolicy& team,
                             int episodes, std::uint64_t seed, bool greedy) {
  TeamEvaluation e;
  e.episodes = episodes;
  core::Rng rng = core::Rng::stream(seed, "team-evaluation");
  const std::uint64_t env_seed = core::Rng::stream(seed, "team-evaluation-env").next();
  std::vector<XY> xy(world.num_agents());
  std::vector<int> actions(world.num_agents());
  int successes = 0, collisions = 0;
  for (int k = 0; k < episodes; ++k) {
    to_xy(k == 0 ? world.reset(env_seed) : world.reset(), xy);
    double ret = 0;
    for (;;) {
      team.act(xy, rng, greedy, actions);
      const auto& step = world.step(actions);
      ret += step.rewards[0];
      to_xy(step.observation, xy);
      if (step.done()) break;
    }
    successes += world.outcome() == 1;
    collisions += world.outcome() == -1;
    e.mean_steps += world.steps();
    e.mean_return += ret;
  }
  if (episodes > 0) {
    e.success_rate = static_cast<double>(successes) / episodes;
    e.collision_rate = static_cast<double>(collisions) / episodes;
    e.timeout_rate = 1.0 - e.success_rate - e.collision_rate;
    e.mean_steps /= episodes;
    e.mean_return /= episodes;
  }
  return e;
}

}  // namespace coral::algos::marl
