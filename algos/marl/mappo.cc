#include "algos/marl/mappo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "algos/marl/pooled_critic.h"
#include "algos/marl/ppo.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/worker_pool.h"
#include "envs/mpe/batch.h"

namespace coral::algos::marl {

PpoVariant ppo_variant_from_name(const std::string& name) {
  if (name == "mappo") return PpoVariant::kMappo;
  if (name == "ippo") return PpoVariant::kIppo;
  throw core::Error("unknown algorithm \"" + name + "\"", "use mappo or ippo");
}

std::string ppo_variant_name(PpoVariant variant) {
  return variant == PpoVariant::kMappo ? "mappo" : "ippo";
}

CriticKind critic_kind_from_name(const std::string& name) {
  if (name == "concat") return CriticKind::kConcat;
  if (name == "pooled") return CriticKind::kPooled;
  throw core::Error("unknown critic \"" + name + "\"", "use concat or pooled");
}

std::string critic_kind_name(CriticKind kind) {
  return kind == CriticKind::kConcat ? "concat" : "pooled";
}

core::Json MappoConfig::to_json() const {
  core::Json out = {{"algo", ppo_variant_name(variant)},
                    {"env_steps", env_steps},
                    {"envs", envs},
                    {"episode_length", env.max_cycles},
                    {"epochs", epochs},
                    {"minibatches", minibatches},
                    {"value_norm", value_norm},
                    {"time_feature", time_feature},
                    {"assigned_landmark", assigned_landmark},
                    {"critic", variant == PpoVariant::kIppo    ? "own observation"
                               : critic == CriticKind::kConcat ? "global state, concatenated"
                                                               : "global state, entities pooled"},
                    {"seed", seed},
                    {"threads", threads}};
  add_to(out);
  return out;
}

namespace {

// The minibatch's fixed cut for the gradient (independent of the thread count).
constexpr int kShards = 4;

// The pooled critic's inputs for agent i of an environment whose n observations (simple_spread's
// layout: velocity, position, landmarks relative, other agents relative, communication) start at
// `env`, into column c of own (velocity, position), columns c·n … of landmarks (relative position)
// and c·(n − 1) … of agents (relative position, that agent's velocity).
// With a time feature, own's fifth row is the time (set by the caller).
struct Entities {
  Eigen::MatrixXf own, landmarks, agents;
  Entities(int n, int width, bool time)
      : own(time ? 5 : 4, width), landmarks(2, width * n), agents(4, width * (n - 1)) {}
  void fill(const float* env, int n, int i, int c) {
    const int obs_size = 6 * n;
    const float* o = env + static_cast<std::ptrdiff_t>(i) * obs_size;
    for (int r = 0; r < 4; ++r) own(r, c) = o[r];
    for (int j = 0; j < n; ++j) {
      landmarks(0, c * n + j) = o[4 + 2 * j];
      landmarks(1, c * n + j) = o[5 + 2 * j];
    }
    for (int q = 0; q < n - 1; ++q) {
      const float* other = env + static_cast<std::ptrdiff_t>(q < i ? q : q + 1) * obs_size;
      const int col = c * (n - 1) + q;
      agents(0, col) = o[4 + 2 * n + 2 * q];
      agents(1, col) = o[5 + 2 * n + 2 * q];
      agents(2, col) = other[0];
      agents(3, col) = other[1];
    }
  }
};

}  // namespace

MappoResult train_mappo(const MappoConfig& config,
                        const std::function<void(const MappoUpdate&)>& on_update) {
  core::require(config.envs >= 1, "mappo: envs must be at least 1");
  core::require(config.epochs >= 1 && config.minibatches >= 1,
                "mappo: epochs and minibatches must be at least 1");
  core::require(config.layers >= 1 && config.hidden >= 1, "mappo: at least one hidden layer");
  core::require(!config.env.continuous_actions, "mappo: simple_spread with discrete actions");
  const auto started = std::chrono::steady_clock::now();
  const int n = config.env.agents, obs_size = 6 * n, actions = 5;
  // The actor's input: the observation, after the assigned landmark's relative position.
  const bool assign = config.assigned_landmark;
  const int extra = assign ? 2 : 0, actor_in = obs_size + extra;
  const int steps = config.env.max_cycles;  // one episode per environment per rollout
  const bool pooled = config.variant == PpoVariant::kMappo && config.critic == CriticKind::kPooled;
  const bool central = config.variant == PpoVariant::kMappo && !pooled;  // one value per env
  // The critic's input: the global state or the own observation, then the time feature.
  const int time_rows = config.time_feature ? 1 : 0;
  const int critic_in = (central ? n * obs_size : obs_size) + time_rows;
  // The critic reads its own copy of the inputs (rather than the observations in place) when
  // they differ from the observations: a time row, or IPPO's own observation with it.
  const bool critic_copy = central || config.time_feature || assign;
  const int e_count = config.envs, samples = e_count * n, total = steps * samples;
  auto time_of = [&](int k) { return static_cast<float>(k / samples) / static_cast<float>(steps); };
  core::require(
      total % config.minibatches == 0,
      "mappo: the minibatches must divide the rollout's " + std::to_string(total) + " samples");

  envs::mpe::Batch batch(envs::mpe::simple_spread(config.env), e_count,
                         core::Rng::stream(config.seed, "mappo.envs").next(), config.threads);
  DenseNet actor(hidden_layer_sizes(actor_in, config.hidden, config.layers, actions),
                 policy::Activation::kRelu);
  DenseNet critic(hidden_layer_sizes(critic_in, config.hidden, config.layers, 1),
                  policy::Activation::kRelu);
  core::Rng init = core::Rng::stream(config.seed, "mappo.init");
  actor.initialize(init, std::sqrt(2.0f), 0.01f);
  critic.initialize(init, std::sqrt(2.0f), 1.0f);
  PooledCritic pooled_critic({4 + time_rows, 2, 4, config.hidden});
  if (pooled) pooled_critic.initialize(init);
  Entities rollout_entities(n, pooled ? samples : 0, config.time_feature);
  Eigen::MatrixXf rollout_critic_input(critic_copy && !pooled ? critic_in : 0,
                                       central ? e_count : samples);
  std::vector<core::Rng> action_rngs;
  for (int e = 0; e < e_count; ++e)
    action_rngs.push_back(
        core::Rng::stream(config.seed, "mappo.actions", static_cast<std::uint64_t>(e)));
  core::Rng shuffle = core::Rng::stream(config.seed, "mappo.minibatches");
  ValueNorm norm;

  // Rollout storage, sample k = t·samples + e·n + i; observations as columns. An environment's
  // n columns are its agents' observations one after the other, so MAPPO's global state of
  // sample k is those n·obs_size numbers read as one column (joint_state): nothing is copied.
  Eigen::MatrixXf obs_buf(obs_size, total);
  // With the assigned landmark: its relative position per sample, and the rollout's actor input.
  Eigen::MatrixXf assign_buf(extra, assign ? total : 0),
      rollout_actor_input(actor_in, assign ? samples : 0);
  policy::SpreadAssignment assignment;
  auto joint_state = [&](int k) {
    return Eigen::Map<const Eigen::VectorXf>(obs_buf.col(k - k % n).data(), n * obs_size);
  };
  std::vector<int> act_buf(static_cast<std::size_t>(total));
  // value_buf's last row (after the rollout's last step) stays 0: every episode ends there.
  std::vector<float> logp_buf(static_cast<std::size_t>(total)),
      value_buf(static_cast<std::size_t>(total + samples)),
      reward_buf(static_cast<std::size_t>(total)), adv_buf(static_cast<std::size_t>(total)),
      ret_buf(static_cast<std::size_t>(total)), old_value_buf(static_cast<std::size_t>(total));
  std::vector<std::uint8_t> end_buf(static_cast<std::size_t>(total));
  envs::mpe::BatchBuffers buffers(batch);
  const std::vector<float>& obs = buffers.observations;
  const std::vector<float>& final_obs = buffers.final_observations;
  const std::vector<double>& rewards = buffers.rewards;
  std::vector<int> step_actions(static_cast<std::size_t>(samples));
  const envs::mpe::BatchOutput out = buffers.output();
  std::vector<float> probs(actions);
  std::vector<int> order(static_cast<std::size_t>(total));
  const int mb = total / config.minibatches;
  struct Shard {
    DenseNet actor, critic;
    PooledCritic pooled;
    Eigen::MatrixXf obs, state, grad_logits, grad_value;
    Entities entities;
    std::vector<float> probs, dlogp, dent;
  };
  std::vector<Shard> shards;
  for (int k = 0; k < kShards; ++k) {
    const int width = mb / kShards + 1;
    shards.push_back({actor, critic, pooled_critic, Eigen::MatrixXf(actor_in, width),
                      Eigen::MatrixXf(critic_copy && !pooled ? critic_in : 0, width),
                      Eigen::MatrixXf(actions, width), Eigen::MatrixXf(1, width),
                      Entities(n, pooled ? width : 0, config.time_feature),
                      std::vector<float>(actions), std::vector<float>(actions),
                      std::vector<float>(actions)});
  }
  core::WorkerPool update_pool(config.threads);

  MappoResult result;
  batch.reset(buffers.observations);
  long long done_steps = 0;
  double rollout_seconds = 0, update_seconds = 0;
  const long long per_update = static_cast<long long>(steps) * e_count;
  const int updates = static_cast<int>(std::max<long long>(1, config.env_steps / per_update));
  for (int u = 1; u <= updates; ++u) {
    const auto rollout_start = std::chrono::steady_clock::now();
    double return_sum = 0, entropy_sum = 0;
    long long occupied = 0;
    for (int t = 0; t < steps; ++t) {
      const auto base = static_cast<Eigen::Index>(t) * samples;
      const Eigen::Map<const Eigen::MatrixXf> now(obs.data(), obs_size, samples);
      obs_buf.middleCols(base, samples) = now;
      if (assign) {
        for (int k = 0; k < samples; ++k) {
          const std::span<const float> o(now.col(k).data(), static_cast<std::size_t>(obs_size));
          assignment.assigned_input(o, rollout_actor_input.col(k).data());
        }
        rollout_actor_input.bottomRows(obs_size) = now;
        assign_buf.middleCols(base, samples) = rollout_actor_input.topRows(extra);
      }
      const Eigen::MatrixXf& logits =
          assign ? actor.forward(rollout_actor_input) : actor.forward(now);
      sample_step(logits.data(), actions, samples, n, action_rngs, probs, step_actions,
                  std::span(logp_buf).subspan(static_cast<std::size_t>(base)), entropy_sum);
      std::copy(step_actions.begin(), step_actions.end(), act_buf.begin() + base);
      // MAPPO: one value per environment (its agents share the global state), on the joint
      // observations read as columns; IPPO: one per agent.
      const float time = static_cast<float>(t) / static_cast<float>(steps);
      if (pooled) {
        for (int k = 0; k < samples; ++k)
          rollout_entities.fill(obs.data() + static_cast<std::ptrdiff_t>(k - k % n) * obs_size, n,
                                k % n, k);
        if (config.time_feature) rollout_entities.own.row(4).setConstant(time);
      } else if (critic_copy) {
        const auto width = rollout_critic_input.cols();
        rollout_critic_input.topRows(critic_in - time_rows) =
            Eigen::Map<const Eigen::MatrixXf>(obs.data(), critic_in - time_rows, width);
        if (config.time_feature) rollout_critic_input.bottomRows(1).setConstant(time);
      }
      const Eigen::MatrixXf& v =
          pooled        ? pooled_critic.forward(rollout_entities.own, rollout_entities.landmarks, n,
                                                rollout_entities.agents, n - 1)
          : critic_copy ? critic.forward(rollout_critic_input)
                        : critic.forward(now);
      for (int k = 0; k < samples; ++k) {
        const float value = v(0, central ? k / n : k);
        old_value_buf[static_cast<std::size_t>(base + k)] = value;
        value_buf[static_cast<std::size_t>(base + k)] =
            config.value_norm ? norm.denormalize(value) : value;
      }
      batch.step(step_actions, out);
      for (int k = 0; k < samples; ++k) {
        reward_buf[static_cast<std::size_t>(base + k)] =
            static_cast<float>(rewards[static_cast<std::size_t>(k)]);
        end_buf[static_cast<std::size_t>(base + k)] =
            buffers.truncations[static_cast<std::size_t>(k)] |
            buffers.terminations[static_cast<std::size_t>(k)];
        return_sum += rewards[static_cast<std::size_t>(k)];
      }
      if (t + 1 == steps) {  // the episodes' ends: landmarks covered in the final observations
        for (int e = 0; e < e_count; ++e) {
          const float* f = final_obs.data() + static_cast<std::ptrdiff_t>(e) * n * obs_size;
          for (int j = 0; j < n; ++j) {
            float nearest = 1e30f;
            for (int i = 0; i < n; ++i) {
              const float* o = f + static_cast<std::ptrdiff_t>(i) * obs_size + 4 + 2 * j;
              nearest = std::min(nearest, std::sqrt(o[0] * o[0] + o[1] * o[1]));
            }
            occupied += nearest < 0.1f;
          }
        }
      }
    }
    gae(steps, samples, reward_buf, value_buf, end_buf, config.gamma, config.lambda, adv_buf,
        ret_buf);
    done_steps += per_update;
    const auto update_start = std::chrono::steady_clock::now();
    rollout_seconds += std::chrono::duration<double>(update_start - rollout_start).count();

    if (config.value_norm) norm.update(ret_buf);
    normalize_advantages(adv_buf);

    std::iota(order.begin(), order.end(), 0);
    for (int epoch = 0; epoch < config.epochs; ++epoch) {
      shuffle_order(order, shuffle);
      for (int m = 0; m < config.minibatches; ++m) {
        const int* idx = order.data() + static_cast<std::ptrdiff_t>(m) * mb;
        const float inv = 1.0f / static_cast<float>(mb);
        // The minibatch in kShards fixed column ranges, each on replicas of the networks, run
        // on the threads; their gradients are summed in shard order, so the step is the same
        // whatever the thread count.
        update_pool.for_each_chunk(kShards, [&](int shard) {
          Shard& sh = shards[static_cast<std::size_t>(shard)];
          const int first = shard * mb / kShards, count = (shard + 1) * mb / kShards - first;
          for (int c = 0; c < count; ++c) {
            const int k = idx[first + c];
            if (assign) sh.obs.col(c).head(extra) = assign_buf.col(k);
            sh.obs.col(c).tail(obs_size) = obs_buf.col(k);
            if (pooled) {
              sh.entities.fill(obs_buf.col(k - k % n).data(), n, k % n, c);
              if (config.time_feature) sh.entities.own(4, c) = time_of(k);
            } else if (critic_copy) {
              if (central) {
                sh.state.col(c).head(critic_in - time_rows) = joint_state(k);
              } else {
                sh.state.col(c).head(obs_size) = obs_buf.col(k);
              }
              if (config.time_feature) sh.state(critic_in - 1, c) = time_of(k);
            }
          }
          sh.actor.copy_parameters_from(actor);
          if (pooled) {
            sh.pooled.copy_parameters_from(pooled_critic);
          } else {
            sh.critic.copy_parameters_from(critic);
          }
          const Eigen::MatrixXf& logits = sh.actor.forward(sh.obs.leftCols(count));
          for (int c = 0; c < count; ++c) {
            const auto k = static_cast<std::size_t>(idx[first + c]);
            const std::span<const float> z(logits.col(c).data(), static_cast<std::size_t>(actions));
            actor_logit_gradient(z, act_buf[k], logp_buf[k], adv_buf[k], config.clip,
                                 config.entropy, inv, sh.probs, sh.dlogp, sh.dent,
                                 sh.grad_logits.col(c).data());
          }
          sh.actor.backward(sh.grad_logits.leftCols(count));
          // IPPO's critic sees the agent's own observation: the actor's input.
          const Eigen::MatrixXf& values =
              pooled ? sh.pooled.forward(sh.entities.own.leftCols(count),
                                         sh.entities.landmarks.leftCols(count * n), n,
                                         sh.entities.agents.leftCols(count * (n - 1)), n - 1)
                     : sh.critic.forward(critic_copy ? sh.state.leftCols(count)
                                                     : sh.obs.leftCols(count));
          for (int c = 0; c < count; ++c) {
            const auto k = static_cast<std::size_t>(idx[first + c]);
            const float target = config.value_norm ? norm.normalize(ret_buf[k]) : ret_buf[k];
            const Huber h = clipped_value_loss(values(0, c), old_value_buf[k], target,
                                               config.value_clip, config.huber_delta);
            sh.grad_value(0, c) = h.derivative * inv;
          }
          if (pooled) {
            sh.pooled.backward(sh.grad_value.leftCols(count));
          } else {
            sh.critic.backward(sh.grad_value.leftCols(count));
          }
        });
        for (auto& sh : shards) {
          actor.add_gradients_from(sh.actor);
          sh.actor.zero_gradients();
          if (pooled) {
            pooled_critic.add_gradients_from(sh.pooled);
            sh.pooled.zero_gradients();
          } else {
            critic.add_gradients_from(sh.critic);
            sh.critic.zero_gradients();
          }
        }
        actor.adam_step(config.actor_lr, config.max_grad_norm);
        if (pooled) {
          pooled_critic.adam_step(config.critic_lr, config.max_grad_norm);
        } else {
          critic.adam_step(config.critic_lr, config.max_grad_norm);
        }
      }
    }
    const auto end = std::chrono::steady_clock::now();
    update_seconds += std::chrono::duration<double>(end - update_start).count();
    MappoUpdate record;
    record.update = u;
    record.env_steps = done_steps;
    record.mean_return = return_sum / samples;
    record.occupied = static_cast<double>(occupied) / (static_cast<double>(e_count) * n);
    record.entropy = entropy_sum / total;
    record.seconds = std::chrono::duration<double>(end - started).count();
    record.rollout_seconds = rollout_seconds;
    record.update_seconds = update_seconds;
    result.updates.push_back(record);
    if (on_update) on_update(record);
  }
  result.actor =
      policy::SharedActorPolicy(actor.to_mlp(), policy::SharedActorPolicy::Rule::kGreedy,
                                assign ? policy::SharedActorPolicy::Input::kAssignedLandmark
                                       : policy::SharedActorPolicy::Input::kObservation);
  return result;
}

}  // namespace coral::algos::marl
