#include <cstdio>
#include <memory>
#include <set>

#include "algos/marl/actor_critic.h"
#include "algos/marl/ppo_learner.h"
#include "algos/marl/value_decomposition.h"
#include "apps/mpe_train.h"
#include "apps/run_folder.h"
#include "envs/mpe/batch.h"
#include "envs/mpe/team_batch.h"
#include "policy/policy_file.h"

namespace coral::apps {

namespace {

// Throws for an option that is MAPPO's and IPPO's only.
void refuse_ppo_options(const TrainArgs& a, const std::string& takes) {
  const bool ppo_only = a.epochs || a.minibatches || a.entropy || a.time_feature ||
                        a.assigned_landmark || a.critic != "concat" || a.preset != "coral";
  if (ppo_only)
    throw CLI::ValidationError(
        "--critic, --preset, --epochs, --minibatches, --entropy, --time-feature and "
        "--assigned-landmark are MAPPO's and IPPO's; --algo " +
        a.algo + " takes " + takes);
}

// The batch the learners train on: every agent (mpe::Batch), or with --opponent the others
// against it (TeamBatch; each environment's opponent its own policy and random stream).
std::unique_ptr<rl::MultiAgentBatch> training_batch(
    const TrainArgs& a, const std::shared_ptr<const envs::mpe::Scenario>& scenario, int envs,
    std::uint64_t seed) {
  if (a.opponents.empty())
    return std::make_unique<envs::mpe::Batch>(scenario, envs, seed, a.threads);
  std::set<std::string> roles, opponent_roles;
  for (int i = 0; i < scenario->agents(); ++i)
    roles.insert(envs::mpe::role(scenario->agent_name(i)));
  for (const auto& entry : a.opponents) {
    const auto eq = entry.find('=');
    if (eq == std::string::npos)
      throw CLI::ValidationError("--opponent " + entry +
                                 ": give ROLE=FILE, ROLE=scripted or ROLE=random");
    const std::string role = entry.substr(0, eq);
    if (!roles.contains(role)) {
      std::string known;
      for (const auto& r : roles) known += (known.empty() ? "" : ", ") + r;
      throw CLI::ValidationError("--opponent " + entry + ": " + scenario->name() + " has no role " +
                                 role + " (its roles: " + known + ")");
    }
    opponent_roles.insert(role);
  }
  std::set<std::string> learning;
  std::vector<std::string> entries = a.opponents;
  for (const auto& r : roles)
    if (!opponent_roles.contains(r)) {
      learning.insert(r);
      entries.push_back(r + "=random");  // the learners' own actions replace these
    }
  auto made = std::make_shared<std::uint64_t>(0);
  envs::mpe::Opponent opponent;
  opponent.discrete = [=] {
    auto rng = std::make_shared<core::Rng>(core::Rng::stream(seed, "mpe.opponent", (*made)++));
    auto policy = group_policy(*scenario, entries, *rng);
    return envs::mpe::DiscretePolicy(
        [policy, rng](const envs::mpe::Env& env, std::span<int> actions) mutable {
          policy(env, actions);
        });
  };
  opponent.continuous = [=] {
    auto rng = std::make_shared<core::Rng>(core::Rng::stream(seed, "mpe.opponent", (*made)++));
    auto policy = group_continuous_policy(*scenario, entries, *rng);
    return envs::mpe::ContinuousPolicy(
        [policy, rng](const envs::mpe::Env& env, std::span<float> actions) mutable {
          policy(env, actions);
        });
  };
  try {
    return std::make_unique<envs::mpe::TeamBatch>(scenario, learning, opponent, envs, seed);
  } catch (const core::Error& e) {
    throw CLI::ValidationError(std::string("--opponent: ") + e.what());
  }
}

// The learner's configuration with the opponents (config.json's and the policy files').
core::Json with_opponents(core::Json config, const TrainArgs& a) {
  if (!a.opponents.empty()) config["opponents"] = a.opponents;
  return config;
}

// One shared-actor policy per learning group of agents: policy.json where the scenario's agents
// are all of one group, else policy_GROUP.json for each; returns the names written.
core::Json write_group_policies(const RunFolder& folder, const rl::BatchSpec& spec,
                                const envs::mpe::Scenario& scenario, const core::Json& options,
                                const core::Json& learner_config,
                                const std::vector<policy::SharedActorPolicy>& actors) {
  core::Json written = core::Json::array();
  const bool one_role = batch_spec(scenario, 1).groups.size() == 1;
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    policy::PolicyDocument document;
    document.kind = policy::kSharedActorKind;
    document.env_name = scenario.name();
    document.env_config = options;
    document.learner_config = learner_config;
    document.learner_config["group"] = spec.groups[g].name;
    document.body = actors[g].to_json();
    const std::string name =
        one_role ? RunFolder::kPolicy : "policy_" + spec.groups[g].name + ".json";
    policy::write_policy_file(folder.file(name), document);
    written.push_back(name);
  }
  return written;
}

// What a training ends with: a policy per learning group and summary.json's numbers.
struct Trained {
  std::vector<policy::SharedActorPolicy> actors;
  long long env_steps = 0, updates = 0;
  double mean_return = 0, seconds = 0, update_seconds = 0;
};

template <class Report>
Trained trained(std::vector<policy::SharedActorPolicy> actors, const Report& last,
                long long updates) {
  return {std::move(actors), last.env_steps, updates,
          last.mean_return,  last.seconds,   last.update_seconds};
}

// The scenario with the learner's kind of actions: continuous ones implied where not given, the
// other kind refused naming the option. `options` gets the scenario's options.
std::shared_ptr<const envs::mpe::Scenario> learner_scenario(const TrainArgs& a, bool continuous,
                                                            core::Json& options) {
  options = scenario_options(a.scenario, a.agents);
  if (options.contains("continuous_actions") &&
      options["continuous_actions"].get<bool>() != continuous)
    throw CLI::ValidationError("--algo " + a.algo + " learns " +
                               (continuous ? "continuous actions; drop continuous_actions=false"
                                           : "discrete actions; drop continuous_actions=true"));
  if (!continuous || options.contains("continuous_actions"))
    return make_scenario(a.scenario, a.agents);
  ScenarioArgs implied = a.scenario;
  implied.options.push_back("continuous_actions=true");
  options = scenario_options(implied, a.agents);
  return make_scenario(implied, a.agents);
}

// One training's run folder: config.json, then `train(batch, folder, csv)` (which appends one
// metrics row per report to csv, and returns a Trained), metrics.csv, a policy per learning
// group, summary.json and the last line.
template <class Train>
void train_run(const TrainArgs& a, bool continuous, int envs, std::uint64_t seed,
               const core::Json& config, const std::string& header, Train train) {
  core::Json options;
  const auto scenario = learner_scenario(a, continuous, options);
  const auto batch = training_batch(a, scenario, envs, seed);
  const core::Json learner = with_opponents(config, a);
  const RunFolder folder(a.out);
  folder.write_config("coral mpe train", learner, scenario->name(), options);
  // metrics.csv and the policies are the same whatever --threads (timings: summary.json).
  std::string csv = header + "\n";
  const Trained t = train(*batch, folder, csv);
  folder.write_metrics(csv);
  const core::Json written =
      write_group_policies(folder, batch->spec(), *scenario, options, learner, t.actors);
  const core::Json summary = {{"env_steps", t.env_steps},           {"updates", t.updates},
                              {"final_mean_return", t.mean_return}, {"seconds", t.seconds},
                              {"update_seconds", t.update_seconds}, {"policies", written}};
  folder.write_summary(summary);
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("policies written to %s\n", folder.path().string().c_str());
  }
}

// A report's line on stdout (unless --json).
template <class... Values>
void progress(const TrainArgs& a, const char* format, Values... values) {
  if (a.json) return;
  std::printf(format, values...);
  std::fflush(stdout);
}

}  // namespace

void run_value_train(const TrainArgs& a) {
  refuse_ppo_options(a, "--steps, --envs, --lr, --hidden, --batch, --warmup, --threads and --seed");
  algos::marl::ValueDecompositionConfig config;
  config.mixer = algos::marl::value_mixer_from_name(a.algo);
  config.env_steps = a.steps.value_or(config.env_steps);
  config.envs = a.envs.value_or(config.envs);
  config.hidden = a.hidden.value_or(config.hidden);
  config.batch = a.batch.value_or(config.batch);
  config.warmup = a.warmup.value_or(config.warmup);
  config.lr = a.lr.value_or(config.lr);
  config.seed = a.seed;
  config.validate();
  train_run(a, false, config.envs, config.seed, config.to_json(),
            "env_steps,updates,episodes,mean_return,epsilon,loss",
            [&](rl::MultiAgentBatch& batch, const RunFolder&, std::string& csv) {
              auto result = algos::marl::train_value_decomposition(
                  batch, config, [&](const algos::marl::ValueReport& r) {
                    char row[200];
                    std::snprintf(row, sizeof row, "%lld,%lld,%d,%.17g,%.17g,%.17g\n", r.env_steps,
                                  r.updates, r.episodes, r.mean_return, r.epsilon, r.loss);
                    csv += row;
                    progress(a,
                             "%lld steps, %lld updates: mean per-agent return %.2f, ε %.3f, "
                             "loss %.4f, %.0f s\n",
                             r.env_steps, r.updates, r.mean_return, r.epsilon, r.loss, r.seconds);
                  });
              const auto& last = result.reports.back();
              return trained(std::move(result.actors), last, last.updates);
            });
}

void run_actor_critic_train(const TrainArgs& a) {
  refuse_ppo_options(a, "--steps, --envs, --lr, --hidden, --batch, --warmup, --threads and --seed");
  const auto name = algos::marl::actor_critic_from_name(a.algo);
  algos::marl::ActorCriticConfig config;
  config.kind = name.kind;
  config.centralized = name.centralized;
  config.env_steps = a.steps.value_or(config.env_steps);
  config.envs = a.envs.value_or(config.envs);
  config.hidden = a.hidden.value_or(config.hidden);
  config.batch = a.batch.value_or(config.batch);
  config.warmup = a.warmup.value_or(config.warmup);
  if (a.lr) config.actor_lr = config.critic_lr = *a.lr;
  config.seed = a.seed;
  config.validate();
  train_run(a, true, config.envs, config.seed, config.to_json(),
            "env_steps,updates,episodes,mean_return,critic_loss,actor_loss,alpha",
            [&](rl::MultiAgentBatch& batch, const RunFolder&, std::string& csv) {
              auto result = algos::marl::train_actor_critic(
                  batch, config, [&](const algos::marl::ActorCriticReport& r) {
                    char row[240];
                    std::snprintf(row, sizeof row, "%lld,%lld,%d,%.17g,%.17g,%.17g,%.17g\n",
                                  r.env_steps, r.updates, r.episodes, r.mean_return, r.critic_loss,
                                  r.actor_loss, r.alpha);
                    csv += row;
                    progress(a,
                             "%lld steps, %lld updates: mean per-agent return %.2f, critic "
                             "loss %.4f, actor loss %.3f, %.0f s\n",
                             r.env_steps, r.updates, r.mean_return, r.critic_loss, r.actor_loss,
                             r.seconds);
                  });
              const auto& last = result.reports.back();
              return trained(std::move(result.actors), last, last.updates);
            });
}

void run_ppo_train(const TrainArgs& a) {
  if (a.time_feature || a.assigned_landmark || a.critic != "concat" || a.preset != "coral" ||
      a.batch || a.warmup)
    throw CLI::ValidationError(
        "--algo " + a.algo + " on " + a.scenario.name +
        " (the learners' interface) takes --steps, --envs, --epochs, --minibatches, --lr, "
        "--entropy, --hidden, --opponent, --threads and --seed; --critic, --preset, "
        "--time-feature and --assigned-landmark are simple_spread's recipe, --batch and "
        "--warmup the off-policy learners'");
  algos::marl::PpoLearnerConfig config;
  config.variant = algos::marl::ppo_variant_from_name(a.algo);
  config.env_steps = a.steps.value_or(config.env_steps);
  config.envs = a.envs.value_or(config.envs);
  config.epochs = a.epochs.value_or(config.epochs);
  config.minibatches = a.minibatches.value_or(config.minibatches);
  config.hidden = a.hidden.value_or(config.hidden);
  config.entropy = a.entropy.value_or(config.entropy);
  if (a.lr) config.actor_lr = config.critic_lr = *a.lr;
  config.seed = a.seed;
  config.validate();
  train_run(a, false, config.envs, config.seed, config.to_json(),
            "update,env_steps,episodes,mean_return,entropy",
            [&](rl::MultiAgentBatch& batch, const RunFolder& folder, std::string& csv) {
              auto result = algos::marl::train_ppo_learner(
                  batch, config, [&](const algos::marl::PpoLearnerReport& r) {
                    char row[200];
                    std::snprintf(row, sizeof row, "%d,%lld,%d,%.17g,%.17g\n", r.update,
                                  r.env_steps, r.episodes, r.mean_return, r.entropy);
                    csv += row;
                    if (r.update % 100 == 0) folder.write_metrics(csv);  // a long run is watched
                    if (r.update % 50 == 0 || r.update == 1)
                      progress(a,
                               "update %d, %lld steps: mean per-agent return %.2f, entropy "
                               "%.3f, %.0f s\n",
                               r.update, r.env_steps, r.mean_return, r.entropy, r.seconds);
                  });
              const auto& last = result.reports.back();
              return trained(std::move(result.actors), last, last.update);
            });
}

}  // namespace coral::apps
