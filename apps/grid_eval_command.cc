// coral grid eval: runs a policy file on the gridworld from its start cell.

#include <iostream>

#include "algos/grid_evaluation.h"
#include "apps/command.h"
#include "policy/policy_file.h"

namespace coral::apps {
namespace {

struct EvalOptions {
  std::string policy;
  int episodes = 200;
  std::uint64_t seed = 0;
  bool json = false;
};

void run_eval(const EvalOptions& o) {
  const auto document = policy::read_policy_file(o.policy);
  if (document.env_name != "gridworld") {
    throw core::Error(o.policy + " was learned on \"" + document.env_name + "\", not on the gridworld");
  }
  envs::GridWorldConfig config = envs::GridWorldConfig::from_json(document.env_config);
  config.random_start = false;  // evaluation starts at the start cell
  envs::GridWorld world(config);
  std::function<int(int, core::Rng&)> choose;
  if (document.kind == "tabular") {
    auto tabular = std::make_shared<policy::TabularPolicy>(
        policy::TabularPolicy::from_json(document.body, document.source));
    if (tabular->num_states != world.num_states() || tabular->num_actions != envs::kNumActions) {
      throw core::Error(o.policy + ": the tabular policy has " + std::to_string(tabular->num_states) +
                        " states and " + std::to_string(tabular->num_actions) + " actions; its gridworld needs " +
                        std::to_string(world.num_states()) + " and 4");
    }
    choose = [tabular](int s, core::Rng&) { return tabular->actions[s] < 0 ? 0 : tabular->actions[s]; };
  } else {
    throw core::Error(o.policy + ": policies of kind \"" + document.kind + "\" cannot be evaluated on the gridworld");
  }
  const auto eval = algos::evaluate_on_grid(world, o.episodes, o.seed, choose);
  const core::Json out = {{"episodes", eval.episodes},
                          {"success_rate", eval.success_rate},
                          {"obstacle_rate", eval.obstacle_rate},
                          {"mean_steps", eval.mean_steps}};
  if (o.json) {
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%d episodes from (%d,%d): success %.1f %%, obstacle %.1f %%, timeout %.1f %%, mean steps %.1f\n",
                eval.episodes, config.start.i, config.start.j, 100 * eval.success_rate,
                100 * eval.obstacle_rate, 100 * eval.timeout_rate, eval.mean_steps);
  }
}

void setup_grid_eval(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = grid.add_subcommand("eval", "evaluate a policy file from the start cell");
  eval->add_option("--policy", o->policy, "policy file (policy.json of a run folder)")->required();
  eval->add_option("--episodes", o->episodes, "evaluation episodes (default 200)")->check(CLI::PositiveNumber);
  eval->add_option("--seed", o->seed, "seed (default 0)");
  eval->add_flag("--json", o->json, "print the result as JSON");
  eval->callback([o] { run_eval(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid eval", setup_grid_eval);

}  // namespace coral::apps
