// coral grid dp: dynamic programming on the thesis' gridworld (thesis §2.3.1, SPEC §2.1).

#include <iostream>
#include <optional>

#include "algos/dp/dp.h"
#include "algos/dp/grid_value_iteration.h"
#include "apps/command.h"
#include "apps/grid_common.h"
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

void run_dp(const DpOptions& o) {
  if (o.thesis_quirk && o.method != "policy-iteration") {
    throw CLI::ValidationError("--thesis-quirk", "applies only to --method policy-iteration");
  }
  if (!o.plot.empty()) check_plot_option(o.plot);
  const envs::GridWorld world;
  const envs::GridWorldModel model(world);
  const auto sweep =
      o.sweep == "in-place" ? algos::dp::Sweep::kInPlace : algos::dp::Sweep::kSynchronous;
  algos::dp::DpResult result;
  double gamma, theta;
  std::string title;
  if (o.method == "evaluate") {
    algos::dp::EvaluationConfig c;
    c.gamma = gamma = o.gamma.value_or(c.gamma);
    c.theta = theta = o.theta.value_or(c.theta);
    c.sweep = sweep;
    result = algos::dp::evaluate_policy(
        model, algos::dp::StochasticPolicy::uniform(world.num_states(), 4), c);
    title = "Random policy evaluation (Figs 2.3/2.4)";
  } else if (o.method == "policy-iteration") {
    algos::dp::PolicyIterationConfig c;
    c.gamma = gamma = o.gamma.value_or(c.gamma);
    c.theta = theta = o.theta.value_or(c.theta);
    c.sweep = sweep;
    c.thesis_quirk = o.thesis_quirk;
    result = algos::dp::policy_iteration(model, c);
    title = o.thesis_quirk ? "Policy iteration, thesis quirk (Fig 2.5)" : "Policy iteration";
  } else {
    algos::dp::ValueIterationConfig c;
    c.gamma = gamma = o.gamma.value_or(c.gamma);
    c.theta = theta = o.theta.value_or(c.theta);
    c.sweep = sweep;
    result = algos::dp::grid_value_iteration(world, c);
    title = "Value iteration";
  }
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
    if (o.method == "policy-iteration") out["improvements"] = result.improvements;
    std::cout << out.dump() << "\n";
    return;
  }
  const int decimals = o.decimals.value_or(o.method == "evaluate" ? 1 : 2);
  std::cout << title << subtitle << "\n";
  if (o.method == "policy-iteration") {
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
  dp->add_option("--method", options->method,
                 "evaluate (the random policy), policy-iteration or value-iteration")
      ->required()
      ->check(CLI::IsMember({"evaluate", "policy-iteration", "value-iteration"}));
  dp->add_option("--gamma", options->gamma, "discount (default: 1.0 for evaluate, 0.9 otherwise)")
      ->check(CLI::Range(0.0, 1.0));
  dp->add_option(
        "--theta", options->theta,
        "stop when the largest change is below this (default: 1e-6 evaluate, 1e-4 otherwise)")
      ->check(CLI::PositiveNumber);
  dp->add_flag("--thesis-quirk", options->thesis_quirk,
               "reproduce the thesis' policy iteration (Fig 2.5), not the correct one");
  dp->add_option("--sweep", options->sweep, "in-place (Gauss-Seidel, the thesis') or synchronous")
      ->check(CLI::IsMember({"in-place", "synchronous"}));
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
