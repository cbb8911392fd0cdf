// coral grid eval: runs a policy file on the gridworld from its start cell; with --size the grid,
// start, goal, obstacle and episode cap are scaled (the thesis' 30×30 → 300×300 transfer).

#include <iostream>
#include <optional>

#include "algos/grid_evaluation.h"
#include "algos/linear/grid_features.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "policy/grid_policy.h"
#include "policy/policy_file.h"
#include "viz/histogram.h"

namespace coral::apps {
namespace {

struct EvalOptions {
  std::string policy;
  int episodes = 200;
  std::uint64_t seed = 0;
  std::optional<int> size, max_steps;
  std::optional<double> epsilon;
  std::string plot;
  bool json = false;
};

void run_eval(const EvalOptions& o) {
  if (!o.plot.empty()) check_plot_option(o.plot);
  const auto document = policy::read_policy_file(o.policy);
  if (document.env_name != "gridworld") {
    throw core::Error(o.policy + " was learned on \"" + document.env_name + "\", not on the gridworld");
  }
  envs::GridWorldConfig config = envs::GridWorldConfig::from_json(document.env_config);
  config.random_start = false;  // evaluation starts at the start cell
  if (o.size && *o.size != config.rows) {
    if (config.rows != config.cols || *o.size % config.rows != 0) {
      throw CLI::ValidationError("--size", std::to_string(*o.size) + " is not a multiple of the policy's " +
                                               std::to_string(config.rows) + " × " + std::to_string(config.cols) +
                                               " grid");
    }
    config = config.scaled(*o.size / config.rows);
  }
  if (o.max_steps) config.max_steps = *o.max_steps;
  envs::GridWorld world(config);
  const auto rule = policy::GridPolicy::load(document, algos::geometry_of(config), o.epsilon);
  const auto eval = algos::evaluate_on_grid(world, o.episodes, o.seed,
                                            [&](int s, core::Rng& rng) { return rule.choose(s, rng); });
  if (!o.plot.empty()) {
    viz::Histogram h;
    for (std::size_t e = 0; e < eval.steps.size(); ++e) {
      if (eval.outcomes[e] == 1) h.values.push_back(eval.steps[e]);
    }
    h.left_out = eval.episodes - static_cast<int>(h.values.size());
    h.title = document.kind + " on " + std::to_string(config.rows) + " × " + std::to_string(config.cols) +
              ": steps to the goal";
    viz::write_histogram(h, o.plot);
  }
  const core::Json out = {{"episodes", eval.episodes},
                          {"success_rate", eval.success_rate},
                          {"obstacle_rate", eval.obstacle_rate},
                          {"mean_steps", eval.mean_steps}};
  if (o.json) {
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%s on %d × %d (cap %d)\n", rule.description().c_str(), config.rows, config.cols, config.max_steps);
    std::printf("%d episodes from (%d,%d): success %.1f %%, obstacle %.1f %%, timeout %.1f %%, mean steps %.1f, "
                "mean steps to the goal %.1f\n",
                eval.episodes, config.start.i, config.start.j, 100 * eval.success_rate,
                100 * eval.obstacle_rate, 100 * eval.timeout_rate, eval.mean_steps, eval.mean_steps_to_goal);
    if (!o.plot.empty()) std::printf("histogram written to %s\n", o.plot.c_str());
  }
}

void setup_grid_eval(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = grid.add_subcommand("eval", "evaluate a policy file from the start cell");
  eval->add_option("--policy", o->policy, "policy file (policy.json of a run folder)")->required();
  eval->add_option("--episodes", o->episodes, "evaluation episodes (default 200)")->check(CLI::PositiveNumber);
  eval->add_option("--seed", o->seed, "seed (default 0)");
  eval->add_option("--size", o->size,
                   "grid size: a multiple of the policy's; grid, start, goal, obstacle and cap are scaled "
                   "(e.g. 300: the thesis' transfer)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--max-steps", o->max_steps, "episode cap (default: the policy's grid's, scaled with --size)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--epsilon", o->epsilon,
                   "epsilon of the epsilon-greedy rule (default: the file's, 0.3 for linear-q and mlp-q, 0 for tabular)")
      ->check(CLI::Range(0.0, 1.0));
  eval->add_option("--plot", o->plot, "draw the histogram of steps to the goal (.png or .svg)");
  eval->add_flag("--json", o->json, "print the result as JSON");
  eval->callback([o] { run_eval(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid eval", setup_grid_eval);

}  // namespace coral::apps
