// coral grid eval: runs a policy file on the gridworld from its start cell; with --size the grid,
// start, goal, obstacle and episode cap are scaled (the thesis' 30×30 → 300×300 transfer).

#include <iostream>
#include <optional>

#include "apps/command.h"
#include "apps/grid_common.h"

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
  const auto run =
      evaluate_grid_policy_file(o.policy, o.episodes, o.seed, o.size, o.max_steps, o.epsilon);
  const auto& eval = run.evaluation;
  const auto& config = run.config;
  if (!o.plot.empty()) draw_steps_histogram(o.plot, run);
  const core::Json out = {{"episodes", eval.episodes},
                          {"success_rate", eval.success_rate},
                          {"obstacle_rate", eval.obstacle_rate},
                          {"mean_steps", eval.mean_steps}};
  if (o.json) {
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%s on %d × %d (cap %d)\n", run.description.c_str(), config.rows, config.cols,
                config.max_steps);
    std::printf(
        "%d episodes from (%d,%d): success %.1f %%, obstacle %.1f %%, timeout %.1f %%, mean steps "
        "%.1f, "
        "mean steps to the goal %.1f\n",
        eval.episodes, config.start.i, config.start.j, 100 * eval.success_rate,
        100 * eval.obstacle_rate, 100 * eval.timeout_rate, eval.mean_steps,
        eval.mean_steps_to_goal);
    if (!o.plot.empty()) std::printf("histogram written to %s\n", o.plot.c_str());
  }
}

void setup_grid_eval(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = grid.add_subcommand("eval", "evaluate a policy file from the start cell");
  eval->add_option("--policy", o->policy, "policy file (policy.json of a run folder)")->required();
  eval->add_option("--episodes", o->episodes, "evaluation episodes (default 200)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--seed", o->seed, "seed (default 0)");
  eval->add_option(
          "--size", o->size,
          "grid size: a multiple of the policy's; grid, start, goal, obstacle and cap are scaled "
          "(e.g. 300: the thesis' transfer)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--max-steps", o->max_steps,
                   "episode cap (default: the policy's grid's, scaled with --size)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--epsilon", o->epsilon,
                   "epsilon of the epsilon-greedy rule (default: the file's, 0.3 for linear-q and "
                   "mlp-q, 0 for tabular)")
      ->check(CLI::Range(0.0, 1.0));
  eval->add_option("--plot", o->plot, "draw the histogram of steps to the goal (.png or .svg)");
  eval->add_flag("--json", o->json, "print the result as JSON");
  eval->callback([o] { run_eval(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid eval", setup_grid_eval);

}  // namespace coral::apps
