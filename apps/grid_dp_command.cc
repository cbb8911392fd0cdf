// coral grid dp: dynamic programming on the thesis' gridworld (thesis §2.3.1, SPEC §2.1).

#include <iostream>
#include <optional>

#include "algos/dp/dp.h"
#include "algos/dp/grid_value_iteration.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "apps/registry.h"
#include "viz/heatmap.h"

namespace coral::apps {
namespace {

struct DpOptions {
  std::string method;
  std::optional<double> gamma, theta;
  bool thesis_quirk = false;
  std::string sweep = "in-place";
  std::string csv, plot;
  std::optional<int> decimals;
  bool json = false;
};

/// One method's run: the values, the settings it ran with, the title of its figure.
struct DpRun {
  algos::dp::DpResult result;
  double gamma = 0.0, theta = 0.0;
  std::string title;
};

/// `Config` with the options' gamma, theta and sweep (the config's defaults otherwise).
template <class Config>
Config dp_config(const DpOptions& o, algos::dp::Sweep sweep, DpRun& run) {
  Config c;
  c.gamma = run.gamma = o.gamma.value_or(c.gamma);
  c.theta = run.theta = o.theta.value_or(c.theta);
  c.sweep = sweep;
  return c;
}

DpRun run_evaluation(const DpOptions& o, const envs::GridWorld& world, algos::dp::Sweep sweep) {
  DpRun run;
  const auto c = dp_config<algos::dp::EvaluationConfig>(o, sweep, run);
  run.result = algos::dp::evaluate_policy(
      envs::GridWorldModel(world), algos::dp::StochasticPolicy::uniform(world.num_states(), 4), c);
  run.title = "Random policy evaluation (Figs 2.3/2.4)";
  return run;
}

DpRun run_policy_iteration(const DpOptions& o, const envs::GridWorld& world,
                           algos::dp::Sweep sweep) {
  DpRun run;
  auto c = dp_config<algos::dp::PolicyIterationConfig>(o, sweep, run);
  c.thesis_quirk = o.thesis_quirk;
  run.result = algos::dp::policy_iteration(envs::GridWorldModel(world), c);
  run.title = o.thesis_quirk ? "Policy iteration, thesis quirk (Fig 2.5)" : "Policy iteration";
  return run;
}

DpRun run_value_iteration(const DpOptions& o, const envs::GridWorld& world,
                          algos::dp::Sweep sweep) {
  DpRun run;
  run.result = algos::dp::grid_value_iteration(
      world, dp_config<algos::dp::ValueIterationConfig>(o, sweep, run));
  run.title = "Value iteration";
  return run;
}

/// A method of `coral grid dp`.
struct DpMethod {
  DpRun (*run)(const DpOptions&, const envs::GridWorld&, algos::dp::Sweep) = nullptr;
  int decimals = 2;           ///< decimals of the printed windows by default (the thesis')
  bool improvements = false;  ///< policy iteration: it counts improvements, takes --thesis-quirk
};

const Registry<DpMethod>& dp_methods() {
  static const Registry<DpMethod> methods(
      "method", {{"evaluate", "the random policy", {&run_evaluation, 1, false}},
                 {"policy-iteration", "", {&run_policy_iteration, 2, true}},
                 {"value-iteration", "", {&run_value_iteration, 2, false}}});
  return methods;
}

const Registry<algos::dp::Sweep>& sweeps() {
  static const Registry<algos::dp::Sweep> sweeps(
      "sweep", {{"in-place", "Gauss-Seidel, the thesis'", algos::dp::Sweep::kInPlace},
                {"synchronous", "", algos::dp::Sweep::kSynchronous}});
  return sweeps;
}

void run_dp(const DpOptions& o) {
  const DpMethod& method = dp_methods().at(o.method);
  if (o.thesis_quirk && !method.improvements) {
    throw CLI::ValidationError("--thesis-quirk", "applies only to --method policy-iteration");
  }
  if (!o.plot.empty()) check_plot_option(o.plot);
  const envs::GridWorld world;
  const auto [result, gamma, theta, title] = method.run(o, world, sweeps().at(o.sweep));
  char subtitle[96];
  std::snprintf(subtitle, sizeof subtitle, " (gamma %g, theta %g, %d sweeps)", gamma, theta,
                result.sweeps);
  if (!o.csv.empty()) write_value_csv(o.csv, world, result.values);
  if (!o.plot.empty())
    draw_value_picture(o.plot, world, result.values, result.greedy_actions, title + subtitle);

  const envs::Cell goal = world.config().goal, obstacle = world.config().obstacle;
  if (o.json) {
    core::Json out = {{"method", o.method},
                      {"gamma", gamma},
                      {"theta", theta},
                      {"sweep", o.sweep},
                      {"thesis_quirk", o.thesis_quirk},
                      {"sweeps", result.sweeps},
                      {"converged", result.converged},
                      {"value_at_start", result.values[world.start_state()]},
                      {"goal_window", value_window_json(world, result.values, goal)},
                      {"obstacle_window", value_window_json(world, result.values, obstacle)}};
    if (method.improvements) out["improvements"] = result.improvements;
    std::cout << out.dump() << "\n";
    return;
  }
  const int decimals = o.decimals.value_or(method.decimals);
  std::cout << title << subtitle << "\n";
  if (method.improvements) {
    std::cout << "policy improvements: " << result.improvements
              << ", evaluation sweeps: " << result.sweeps << "\n";
  } else {
    std::cout << "sweeps: " << result.sweeps << "\n";
  }
  std::cout << "\naround the goal (" << goal.i << "," << goal.j << "):\n";
  print_value_window(std::cout, world, result.values, goal, decimals);
  std::cout << "\naround the obstacle (" << obstacle.i << "," << obstacle.j << "):\n";
  print_value_window(std::cout, world, result.values, obstacle, decimals);
  if (!result.converged) std::cout << "\nwarning: stopped before the values converged\n";
  if (!o.csv.empty()) std::cout << "\nvalues written to " << o.csv << "\n";
  if (!o.plot.empty()) std::cout << "picture written to " << o.plot << "\n";
}

void setup_grid_dp(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto options = std::make_shared<DpOptions>();
  CLI::App* dp = grid.add_subcommand(
      "dp", "dynamic programming: evaluation, policy iteration, value iteration");
  dp->add_option("--method", options->method, dp_methods().described_text())
      ->required()
      ->check(dp_methods().check());
  dp->add_option("--gamma", options->gamma, "discount (default: 1.0 for evaluate, 0.9 otherwise)")
      ->check(CLI::Range(0.0, 1.0));
  dp->add_option(
        "--theta", options->theta,
        "stop when the largest change is below this (default: 1e-6 evaluate, 1e-4 otherwise)")
      ->check(CLI::PositiveNumber);
  dp->add_flag("--thesis-quirk", options->thesis_quirk,
               "reproduce the thesis' policy iteration (Fig 2.5), not the correct one");
  dp->add_option("--sweep", options->sweep, sweeps().described_text())->check(sweeps().check());
  dp->add_option("--csv", options->csv,
                 "write the whole grid of values (row i per line, column j per field)");
  dp->add_option("--plot", options->plot,
                 "draw the value heat map with greedy arrows (.png or .svg)");
  dp->add_option("--decimals", options->decimals,
                 "decimals in the printed windows (default as the thesis' figures)")
      ->check(CLI::Range(0, 9));
  dp->add_flag("--json", options->json, "print the result as JSON");
  dp->callback([options] { run_dp(*options); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid dp", setup_grid_dp);

}  // namespace coral::apps
