#include "algos/marl/fleet_ppo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include "algos/marl/ppo.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/worker_pool.h"
#include "policy/fleet_policy.h"

namespace coral::algos::marl {

namespace fleet = envs::fleet;

void FleetPpoConfig::validate() const {
  env.validate();
  auto check = [](bool ok, const std::string& what, const std::string& hint) {
    if (!ok) throw core::Error("fleet ppo: " + what, hint);
  };
  for (int n : curriculum) {
    check(n >= 1, "curriculum team size " + std::to_string(n), "team sizes are at least 1");
    fleet::FleetConfig stage = env;
    stage.robots = n;
    stage.validate();
  }
  check(robot_steps >= 1, "robot_steps = " + std::to_string(robot_steps), "at least 1");
  check(robots_per_step >= 1, "robots_per_step = " + std::to_string(robots_per_step), "at least 1");
  check(rollout >= 1 && epochs >= 1 && minibatches >= 1,
        "rollout, epochs and minibatches must be at least 1", "");
  check(layers >= 1 && hidden >= 1, "at least one hidden layer of at least one unit", "");
  check(threads >= 1, "threads = " + std::to_string(threads), "at least 1");
}

core::Json FleetPpoConfig::to_json() const {
  core::Json out = {
      {"algo", ppo_variant_name(variant)},
      {"task", fleet::task_name(env.task)},
      {"robots", env.robots},
      {"curriculum", curriculum},
      {"robot_steps", robot_steps},
      {"robots_per_step", robots_per_step},
      {"rollout", rollout},
      {"epochs", epochs},
      {"minibatches", minibatches},
      {"critic", variant == PpoVariant::kIppo ? "own observation"
                                              : "own observation + team features (pooled)"},
      {"env", env.to_json()},  // as trained: the shaping and the collision reward too
      {"seed", seed},
      {"threads", threads}};
  add_to(out);
  return out;
}

core::Json FleetEvaluation::to_json() const {
  return {{"episodes", episodes},
          {"success_rate", success_rate},
          {"collision_rate", collision_rate},
          {"timeout_rate", timeout_rate},
          {"mean_steps", mean_steps},
          {"mean_success_steps", mean_success_steps}};
}

namespace {

// The minibatch's fixed cut for the gradient (independent of the thread count).
constexpr int kShards = 4;

}  // namespace

FleetPpoResult train_fleet_ppo(const FleetPpoConfig& config,
                               const std::function<void(const FleetPpoUpdate&)>& on_update) {
  config.validate();
  const auto started = std::chrono::steady_clock::now();
  const int obs_size = config.env.observation_size(), actions = fleet::FleetConfig::kActions;
  const bool central = config.variant == PpoVariant::kMappo;
  const int team_rows = central ? fleet::FleetBatch::kTeamFeatures : 0;
  const int critic_in = obs_size + team_rows;

  DenseNet actor(hidden_layer_sizes(obs_size, config.hidden, config.layers, actions),
                 policy::Activation::kRelu);
  DenseNet critic(hidden_layer_sizes(critic_in, config.hidden, config.layers, 1),
                  policy::Activation::kRelu);
  core::Rng init = core::Rng::stream(config.seed, "fleet_ppo.init");
  actor.initialize(init, std::sqrt(2.0f), 0.01f);
  critic.initialize(init, std::sqrt(2.0f), 1.0f);
  core::Rng shuffle = core::Rng::stream(config.seed, "fleet_ppo.minibatches");
  ValueNorm norm;
  core::WorkerPool update_pool(config.threads);
  struct Shard {
    DenseNet actor, critic;
    Eigen::MatrixXf obs, state, grad_logits, grad_value;
    std::vector<float> probs, dlogp, dent;
  };

  std::vector<int> stages = config.curriculum;
  stages.push_back(config.env.robots);
  FleetPpoResult result;
  long long done_env_steps = 0, done_robot_steps = 0;
  double rollout_seconds = 0, update_seconds = 0;
  int update_number = 0;
  for (std::size_t stage = 0; stage < stages.size(); ++stage) {
    fleet::FleetConfig env = config.env;
    env.robots = stages[stage];
    const int n = env.robots;
    const int e_count = std::max(1, config.robots_per_step / n);
    const int samples = e_count * n, steps = config.rollout, total = steps * samples;
    core::require(total % config.minibatches == 0,
                  "fleet ppo: the minibatches must divide the rollout's " + std::to_string(total) +
                      " samples (rollout × robots_per_step rounded to whole teams)");
    const long long budget = config.robot_steps / static_cast<long long>(stages.size());
    const int updates = static_cast<int>(
        std::max<long long>(1, budget / (static_cast<long long>(steps) * samples)));

    fleet::FleetBatch batch(env, e_count,
                            core::Rng::stream(config.seed, "fleet_ppo.envs", stage).next());
    std::vector<core::Rng> action_rngs;
    for (int e = 0; e < e_count; ++e)
      action_rngs.push_back(core::Rng::stream(config.seed, "fleet_ppo.actions",
                                              stage * 1'000'000 + static_cast<std::uint64_t>(e)));
    // Rollout storage, sample k = t·samples + e·n + i, observations (and critic inputs) as
    // columns; values have one more row, the bootstrap after the rollout's last step.
    Eigen::MatrixXf obs_buf(obs_size, total), critic_buf(central ? critic_in : 0, total);
    Eigen::MatrixXf critic_now(central ? critic_in : 0, samples);
    std::vector<int> act_buf(static_cast<std::size_t>(total));
    std::vector<float> logp_buf(static_cast<std::size_t>(total)),
        value_buf(static_cast<std::size_t>(total + samples)),
        reward_buf(static_cast<std::size_t>(total)), adv_buf(static_cast<std::size_t>(total)),
        ret_buf(static_cast<std::size_t>(total)), old_value_buf(static_cast<std::size_t>(total));
    std::vector<std::uint8_t> end_buf(static_cast<std::size_t>(total));
    std::vector<float> obs(static_cast<std::size_t>(samples) * obs_size),
        rewards(static_cast<std::size_t>(samples)), team(fleet::FleetBatch::kTeamFeatures);
    std::vector<std::uint8_t> ends(static_cast<std::size_t>(e_count));
    std::vector<fleet::Outcome> outcomes(static_cast<std::size_t>(e_count));
    std::vector<int> lengths(static_cast<std::size_t>(e_count)),
        step_actions(static_cast<std::size_t>(samples));
    std::vector<double> episode_return(static_cast<std::size_t>(e_count), 0.0);
    const fleet::FleetStep out{obs, rewards, ends, outcomes, lengths};
    std::vector<float> probs(static_cast<std::size_t>(actions));
    std::vector<int> order(static_cast<std::size_t>(total));
    const int mb = total / config.minibatches;
    std::vector<Shard> shards;
    for (int k = 0; k < kShards; ++k) {
      const int width = mb / kShards + 1;
      shards.push_back({actor, critic, Eigen::MatrixXf(obs_size, width),
                        Eigen::MatrixXf(central ? critic_in : 0, width),
                        Eigen::MatrixXf(actions, width), Eigen::MatrixXf(1, width),
                        std::vector<float>(static_cast<std::size_t>(actions)),
                        std::vector<float>(static_cast<std::size_t>(actions)),
                        std::vector<float>(static_cast<std::size_t>(actions))});
    }
    // The critic's input for the current observations: the observation, then (MAPPO) the
    // team's features, the same for every robot of an environment.
    auto critic_values =
        [&](const Eigen::Map<const Eigen::MatrixXf>& now) -> const Eigen::MatrixXf& {
      if (!central) return critic.forward(now);
      critic_now.topRows(obs_size) = now;
      for (int e = 0; e < e_count; ++e) {
        batch.team_features(e, team);
        for (int i = 0; i < n; ++i)
          for (int r = 0; r < team_rows; ++r)
            critic_now(obs_size + r, e * n + i) = team[static_cast<std::size_t>(r)];
      }
      return critic.forward(critic_now);
    };

    batch.reset(obs);
    for (int u = 0; u < updates; ++u) {
      const auto rollout_start = std::chrono::steady_clock::now();
      double entropy_sum = 0, return_sum = 0, length_sum = 0;
      int episodes = 0, successes = 0, collisions = 0;
      for (int t = 0; t < steps; ++t) {
        const auto base = static_cast<Eigen::Index>(t) * samples;
        const Eigen::Map<const Eigen::MatrixXf> now(obs.data(), obs_size, samples);
        obs_buf.middleCols(base, samples) = now;
        const Eigen::MatrixXf& logits = actor.forward(now);
        sample_step(logits.data(), actions, samples, n, action_rngs, probs, step_actions,
                    std::span(logp_buf).subspan(static_cast<std::size_t>(base)), entropy_sum);
        std::copy(step_actions.begin(), step_actions.end(), act_buf.begin() + base);
        const Eigen::MatrixXf& v = critic_values(now);
        if (central) critic_buf.middleCols(base, samples) = critic_now;
        for (int k = 0; k < samples; ++k) {
          old_value_buf[static_cast<std::size_t>(base + k)] = v(0, k);
          value_buf[static_cast<std::size_t>(base + k)] = norm.denormalize(v(0, k));
        }
        batch.step(step_actions, out);
        for (int e = 0; e < e_count; ++e) {
          for (int i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(e * n + i);
            reward_buf[static_cast<std::size_t>(base) + k] = rewards[k];
            end_buf[static_cast<std::size_t>(base) + k] = ends[static_cast<std::size_t>(e)];
            episode_return[static_cast<std::size_t>(e)] += rewards[k];
          }
          if (ends[static_cast<std::size_t>(e)]) {
            ++episodes;
            successes += outcomes[static_cast<std::size_t>(e)] == fleet::Outcome::kSuccess;
            collisions += outcomes[static_cast<std::size_t>(e)] == fleet::Outcome::kCollision;
            length_sum += lengths[static_cast<std::size_t>(e)];
            return_sum += episode_return[static_cast<std::size_t>(e)] / n;
            episode_return[static_cast<std::size_t>(e)] = 0;
          }
        }
      }
      {  // the bootstrap: the value of the observations after the rollout's last step
        const Eigen::Map<const Eigen::MatrixXf> now(obs.data(), obs_size, samples);
        const Eigen::MatrixXf& v = critic_values(now);
        for (int k = 0; k < samples; ++k)
          value_buf[static_cast<std::size_t>(total + k)] = norm.denormalize(v(0, k));
      }
      gae(steps, samples, reward_buf, value_buf, end_buf, config.gamma, config.lambda, adv_buf,
          ret_buf);
      done_env_steps += static_cast<long long>(steps) * e_count;
      done_robot_steps += total;
      const auto update_start = std::chrono::steady_clock::now();
      rollout_seconds += std::chrono::duration<double>(update_start - rollout_start).count();

      norm.update(ret_buf);
      normalize_advantages(adv_buf);

      std::iota(order.begin(), order.end(), 0);
      for (int epoch = 0; epoch < config.epochs; ++epoch) {
        shuffle_order(order, shuffle);
        for (int m = 0; m < config.minibatches; ++m) {
          const int* idx = order.data() + static_cast<std::ptrdiff_t>(m) * mb;
          const float inv = 1.0f / static_cast<float>(mb);
          update_pool.for_each_chunk(kShards, [&](int shard) {
            Shard& sh = shards[static_cast<std::size_t>(shard)];
            const int first = shard * mb / kShards, count = (shard + 1) * mb / kShards - first;
            for (int c = 0; c < count; ++c) {
              const int k = idx[first + c];
              sh.obs.col(c) = obs_buf.col(k);
              if (central) sh.state.col(c) = critic_buf.col(k);
            }
            sh.actor.copy_parameters_from(actor);
            sh.critic.copy_parameters_from(critic);
            const Eigen::MatrixXf& z_all = sh.actor.forward(sh.obs.leftCols(count));
            for (int c = 0; c < count; ++c) {
              const auto k = static_cast<std::size_t>(idx[first + c]);
              const std::span<const float> z(z_all.col(c).data(),
                                             static_cast<std::size_t>(actions));
              actor_logit_gradient(z, act_buf[k], logp_buf[k], adv_buf[k], config.clip,
                                   config.entropy, inv, sh.probs, sh.dlogp, sh.dent,
                                   sh.grad_logits.col(c).data());
            }
            sh.actor.backward(sh.grad_logits.leftCols(count));
            const Eigen::MatrixXf& values =
                sh.critic.forward(central ? sh.state.leftCols(count) : sh.obs.leftCols(count));
            for (int c = 0; c < count; ++c) {
              const auto k = static_cast<std::size_t>(idx[first + c]);
              const Huber h =
                  clipped_value_loss(values(0, c), old_value_buf[k], norm.normalize(ret_buf[k]),
                                     config.value_clip, config.huber_delta);
              sh.grad_value(0, c) = h.derivative * inv;
            }
            sh.critic.backward(sh.grad_value.leftCols(count));
          });
          for (auto& sh : shards) {
            actor.add_gradients_from(sh.actor);
            sh.actor.zero_gradients();
            critic.add_gradients_from(sh.critic);
            sh.critic.zero_gradients();
          }
          actor.adam_step(config.actor_lr, config.max_grad_norm);
          critic.adam_step(config.critic_lr, config.max_grad_norm);
        }
      }
      const auto end = std::chrono::steady_clock::now();
      update_seconds += std::chrono::duration<double>(end - update_start).count();
      FleetPpoUpdate record;
      record.update = ++update_number;
      record.robots = n;
      record.env_steps = done_env_steps;
      record.robot_steps = done_robot_steps;
      record.episodes = episodes;
      if (episodes > 0) {
        record.success_rate = static_cast<double>(successes) / episodes;
        record.collision_rate = static_cast<double>(collisions) / episodes;
        record.mean_steps = length_sum / episodes;
        record.mean_return = return_sum / episodes;
      }
      record.entropy = entropy_sum / total;
      record.seconds = std::chrono::duration<double>(end - started).count();
      record.rollout_seconds = rollout_seconds;
      record.update_seconds = update_seconds;
      result.updates.push_back(record);
      if (on_update) on_update(record);
    }
  }
  result.actor =
      policy::SharedActorPolicy(actor.to_mlp(), policy::SharedActorPolicy::Rule::kSample);
  return result;
}

FleetEvaluation evaluate_fleet(policy::SharedActorPolicy policy, const fleet::FleetConfig& env,
                               int episodes, std::uint64_t seed, bool greedy,
                               const FleetRecovery& recovery) {
  core::require(episodes >= 1, "fleet evaluation: at least one episode");
  if (policy.observation_size() != env.observation_size() ||
      policy.num_actions() != fleet::FleetConfig::kActions)
    throw core::Error("fleet evaluation: the policy reads " +
                          std::to_string(policy.observation_size()) + " numbers and has " +
                          std::to_string(policy.num_actions()) + " actions; the " +
                          fleet::task_name(env.task) + " task's observation has " +
                          std::to_string(env.observation_size()) + " numbers and 5 actions",
                      "evaluate with the task and neighbours (k) the policy was trained on");
  const int n = env.robots, obs_size = env.observation_size();
  fleet::FleetBatch batch(env, episodes, core::Rng::stream(seed, "fleet_eval").next());
  std::vector<float> obs(static_cast<std::size_t>(episodes) * n * obs_size),
      rewards(static_cast<std::size_t>(episodes) * n);
  std::vector<std::uint8_t> ends(static_cast<std::size_t>(episodes)),
      finished(static_cast<std::size_t>(episodes), 0);
  std::vector<fleet::Outcome> outcomes(static_cast<std::size_t>(episodes));
  std::vector<int> lengths(static_cast<std::size_t>(episodes)),
      actions(static_cast<std::size_t>(episodes) * n, 4);
  const fleet::FleetStep out{obs, rewards, ends, outcomes, lengths};
  policy = policy::SharedActorPolicy(
      policy.network(),
      greedy ? policy::SharedActorPolicy::Rule::kGreedy : policy::SharedActorPolicy::Rule::kSample);
  core::Rng draws = core::Rng::stream(seed, "fleet_eval.actions");
  // The recovery (off with escape_after 0): per robot, the steps it has stood off its goal and
  // the detour it follows; the shield's clearance is the arena's (collision distance + a move).
  const bool recover = recovery.escape_after > 0;
  // A robot's goal: its own (assigned), or the first goal it sees (any: the nearest, or with
  // free_goals the nearest no other robot claims), read from its observation.
  core::require(!recover || env.task == fleet::Task::kAssigned || env.free_goals,
                "fleet evaluation: the detour recovery needs each robot's goal (task assigned, "
                "or task any with free goals)");
  policy::FleetObservationSpec spec;
  spec.side = env.side;
  spec.move = env.move;
  const bool any = env.task == fleet::Task::kAny;
  // Robot k's goal, from the environment (assigned) or its observation (any); false for none.
  auto goal_of_robot = [&](int e, int i, int x, int y, int& goal_x, int& goal_y) {
    const auto k = static_cast<std::size_t>(e * n + i);
    if (!any) {
      const auto g = static_cast<std::size_t>(batch.goal_of(e)[static_cast<std::size_t>(i)]);
      goal_x = batch.goal_x(e)[g];
      goal_y = batch.goal_y(e)[g];
      return true;
    }
    const float* o = obs.data() + k * static_cast<std::size_t>(obs_size);
    if (o[4] == 0.0f) return false;
    goal_x = x + static_cast<int>(std::lround(o[2] * static_cast<float>(env.side)));
    goal_y = y + static_cast<int>(std::lround(o[3] * static_cast<float>(env.side)));
    return true;
  };
  const double clearance = env.collision_distance + env.move;
  std::vector<int> standing(actions.size(), 0), last_x(actions.size()), last_y(actions.size());
  std::vector<std::vector<int>> detours(recover ? actions.size() : 0);
  std::vector<policy::XY> others;
  others.reserve(static_cast<std::size_t>(n));
  core::Rng escapes = core::Rng::stream(seed, "fleet_eval.escapes");
  // Robot i of environment e: the detour's next move if the shield allows it, else the
  // policy's; a robot that has stood escape_after steps plans a detour (or a random escape).
  auto recovered = [&](int e, int i, int action) {
    const auto k = static_cast<std::size_t>(e * n + i);
    auto& detour = detours[k];
    if (detour.empty() && standing[k] < recovery.escape_after) return action;
    const policy::XY self{static_cast<double>(batch.robot_x(e)[static_cast<std::size_t>(i)]),
                          static_cast<double>(batch.robot_y(e)[static_cast<std::size_t>(i)])};
    others.clear();
    for (int q = 0; q < n; ++q)
      if (q != i)
        others.push_back({static_cast<double>(batch.robot_x(e)[static_cast<std::size_t>(q)]),
                          static_cast<double>(batch.robot_y(e)[static_cast<std::size_t>(q)])});
    auto allowed = [&](int a) { return policy::shield_allows(spec, self, a, others, clearance); };
    if (const int a = policy::next_planned_move(detour, allowed); a >= 0) return a;
    detour.clear();
    if (standing[k] < recovery.escape_after) return action;
    standing[k] = 0;
    int goal_x = 0, goal_y = 0;
    if (!goal_of_robot(e, i, static_cast<int>(self.x), static_cast<int>(self.y), goal_x, goal_y))
      return action;
    const policy::XY goal{static_cast<double>(goal_x), static_cast<double>(goal_y)};
    detour = policy::plan_escape(spec, self, goal, others, clearance, recovery.detour_radius,
                                 recovery.escape_moves, escapes, allowed);
    const int a = policy::next_planned_move(detour, allowed);
    return a >= 0 ? a : action;
  };
  batch.reset(obs);
  int left = episodes, successes = 0, collisions = 0, timeouts = 0;
  double steps_sum = 0, success_steps = 0;
  while (left > 0) {
    for (int e = 0; e < episodes; ++e) {
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(e * n + i);
        // A finished environment's robots stay (its next episode is not counted).
        actions[k] = finished[static_cast<std::size_t>(e)]
                         ? 4
                         : policy.act(std::span<const float>(obs).subspan(
                                          k * static_cast<std::size_t>(obs_size),
                                          static_cast<std::size_t>(obs_size)),
                                      draws);
        if (recover && !finished[static_cast<std::size_t>(e)])
          actions[k] = recovered(e, i, actions[k]);
      }
    }
    if (recover)
      for (int e = 0; e < episodes; ++e)
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(e * n + i);
          last_x[k] = batch.robot_x(e)[static_cast<std::size_t>(i)];
          last_y[k] = batch.robot_y(e)[static_cast<std::size_t>(i)];
        }
    batch.step(actions, out);
    if (recover)
      for (int e = 0; e < episodes; ++e)
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(e * n + i);
          const int x = batch.robot_x(e)[static_cast<std::size_t>(i)];
          const int y = batch.robot_y(e)[static_cast<std::size_t>(i)];
          int goal_x = x, goal_y = y;
          goal_of_robot(e, i, x, y, goal_x, goal_y);  // none: counted as on it (nothing to reach)
          const double to_goal = std::hypot(x - goal_x, y - goal_y);
          // A new episode (ends) or a robot on its goal or moving starts the count again.
          standing[k] = ends[static_cast<std::size_t>(e)] || to_goal < env.success_distance ||
                                x != last_x[k] || y != last_y[k]
                            ? 0
                            : standing[k] + 1;
          if (ends[static_cast<std::size_t>(e)]) detours[k].clear();
        }
    for (int e = 0; e < episodes; ++e) {
      if (finished[static_cast<std::size_t>(e)] || !ends[static_cast<std::size_t>(e)]) continue;
      finished[static_cast<std::size_t>(e)] = 1;
      --left;
      const fleet::Outcome o = outcomes[static_cast<std::size_t>(e)];
      successes += o == fleet::Outcome::kSuccess;
      collisions += o == fleet::Outcome::kCollision;
      timeouts += o == fleet::Outcome::kTimeout;
      steps_sum += lengths[static_cast<std::size_t>(e)];
      if (o == fleet::Outcome::kSuccess) success_steps += lengths[static_cast<std::size_t>(e)];
    }
  }
  FleetEvaluation r;
  r.episodes = episodes;
  r.success_rate = static_cast<double>(successes) / episodes;
  r.collision_rate = static_cast<double>(collisions) / episodes;
  r.timeout_rate = static_cast<double>(timeouts) / episodes;
  r.mean_steps = steps_sum / episodes;
  r.mean_success_steps = successes > 0 ? success_steps / successes : 0;
  return r;
}

}  // namespace coral::algos::marl
