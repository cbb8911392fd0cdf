#pragma once
/// \file
/// Helpers shared by the `coral grid ...` commands: printing value windows and arrow maps,
/// drawing the heat map and the histogram, running a policy file.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <optional>

#include "algos/grid_evaluation.h"
#include "core/json.h"
#include "envs/gridworld/gridworld.h"
#include "policy/policy_file.h"

namespace coral::apps {

/// Prints the 5×5 window of `values` centred on `centre` (rows i, columns j), with terminal cells
/// shown as their reward ("+1", "-1"), as the thesis' Figs 2.3–2.5.
void print_value_window(std::ostream& out, const envs::GridWorld& world,
                        const std::vector<double>& values, envs::Cell centre, int decimals);

/// The window as JSON: {"rows":[i...], "cols":[j...], "values":[[...]...]} (terminal: reward).
core::Json value_window_json(const envs::GridWorld& world, const std::vector<double>& values,
                             envs::Cell centre);

/// Prints the greedy actions as an arrow map (rows i top to bottom, columns j left to right):
/// v = +i, > = +j, ^ = −i, < = −j; G goal, X obstacle, S start.
void print_arrow_map(std::ostream& out, const envs::GridWorld& world,
                     const std::vector<int>& actions);

/// Writes the whole grid of values as CSV: line i = row i, field j = column j, no header,
/// 9 decimals, terminal cells 0.
void write_value_csv(const std::filesystem::path& path, const envs::GridWorld& world,
                     const std::vector<double>& values);

/// Draws a value heat map with the greedy arrows to `path` (.png or .svg).
void draw_value_picture(const std::filesystem::path& path, const envs::GridWorld& world,
                        const std::vector<double>& values, const std::vector<int>& actions,
                        const std::string& title);

/// A policy file run on its gridworld (see `evaluate_grid_policy_file`).
struct GridPolicyRun {
  policy::PolicyDocument document;
  envs::GridWorldConfig config;  ///< the grid it ran on (scaled with `size`)
  std::string description;       ///< the action rule, for printing
  algos::GridEvaluation evaluation;
};

/// Loads a gridworld policy file and runs it `episodes` times from the start cell; `size` (a
/// multiple of the policy's grid) scales grid, start, goal, obstacle and cap (the thesis'
/// transfer), `max_steps` and `epsilon` override the cap and the ε-greedy rule. Throws
/// CLI::ValidationError for a bad `size`, core::Error for a bad file.
GridPolicyRun evaluate_grid_policy_file(const std::string& path, int episodes, std::uint64_t seed,
                                        std::optional<int> size = {},
                                        std::optional<int> max_steps = {},
                                        std::optional<double> epsilon = {});

/// Draws the histogram of steps to the goal over a run's successful episodes (Figs 2.10–2.13).
void draw_steps_histogram(const std::filesystem::path& path, const GridPolicyRun& run);

/// Checks a --plot argument's extension up front; throws CLI::ValidationError (exit status 2).
void check_plot_option(const std::string& path);

}  // namespace coral::apps
