#include "apps/mpe_train.h"

#include <cstdio>

#include "algos/marl/value_decomposition.h"
#include "apps/run_folder.h"
#include "envs/mpe/batch.h"
#include "policy/policy_file.h"

namespace coral::apps {

void run_value_train(const TrainArgs& a) {
  const bool ppo_only = a.epochs || a.minibatches || a.entropy || a.time_feature ||
                        a.assigned_landmark || a.critic != "concat" || a.preset != "coral";
  if (ppo_only)
    throw CLI::ValidationError(
        "--critic, --preset, --epochs, --minibatches, --entropy, --time-feature and "
        "--assigned-landmark are MAPPO's and IPPO's; --algo " +
        a.algo + " takes --steps, --envs, --lr, --hidden, --batch, --threads and --seed");
  algos::marl::ValueDecompositionConfig config;
  config.mixer = algos::marl::value_mixer_from_name(a.algo);
  config.env_steps = a.steps.value_or(config.env_steps);
  config.envs = a.envs.value_or(config.envs);
  config.hidden = a.hidden.value_or(config.hidden);
  config.batch = a.batch.value_or(config.batch);
  config.lr = a.lr.value_or(config.lr);
  config.seed = a.seed;
  config.validate();
  const core::Json options = scenario_options(a.scenario, a.agents);
  const auto scenario = make_scenario(a.scenario, a.agents);
  if (scenario->continuous_actions())
    throw CLI::ValidationError("--algo " + a.algo +
                               " learns discrete actions; drop continuous_actions=true");
  envs::mpe::Batch batch(scenario, config.envs, config.seed, a.threads);
  const RunFolder folder(a.out);
  folder.write_config("coral mpe train", config.to_json(), scenario->name(), options);
  // metrics.csv and the policies are the same whatever --threads (timings: summary.json).
  std::string csv = "env_steps,updates,episodes,mean_return,epsilon,loss\n";
  const auto result =
      algos::marl::train_value_decomposition(batch, config, [&](const algos::marl::ValueReport& r) {
        char row[200];
        std::snprintf(row, sizeof row, "%lld,%lld,%d,%.17g,%.17g,%.17g\n", r.env_steps, r.updates,
                      r.episodes, r.mean_return, r.epsilon, r.loss);
        csv += row;
        if (!a.json) {
          std::printf(
              "%lld steps, %lld updates: mean per-agent return %.2f, ε %.3f, loss %.4f, "
              "%.0f s\n",
              r.env_steps, r.updates, r.mean_return, r.epsilon, r.loss, r.seconds);
          std::fflush(stdout);
        }
      });
  folder.write_metrics(csv);
  const auto& groups = batch.spec().groups;
  core::Json written = core::Json::array();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    policy::PolicyDocument document;
    document.kind = policy::kSharedActorKind;
    document.env_name = scenario->name();
    document.env_config = options;
    document.learner_config = config.to_json();
    document.learner_config["group"] = groups[g].name;
    document.body = result.actors[g].to_json();
    const std::string name =
        groups.size() == 1 ? RunFolder::kPolicy : "policy_" + groups[g].name + ".json";
    policy::write_policy_file(folder.file(name), document);
    written.push_back(name);
  }
  const auto& last = result.reports.back();
  const core::Json summary = {{"env_steps", last.env_steps},
                              {"updates", last.updates},
                              {"final_mean_return", last.mean_return},
                              {"seconds", last.seconds},
                              {"policies", written}};
  folder.write_summary(summary);
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("policies written to %s\n", folder.path().string().c_str());
  }
}

}  // namespace coral::apps
