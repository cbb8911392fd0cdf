#include "apps/grid_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <ostream>

#include <CLI/CLI.hpp>

#include "algos/linear/grid_features.h"
#include "policy/grid_policy.h"
#include "viz/heatmap.h"
#include "viz/histogram.h"

namespace coral::apps {

namespace {
/// The cells of the window around `centre`, clipped to the grid.
std::pair<int, int> window_range(int centre, int size) {
  int lo = std::max(1, centre - 2);
  int hi = std::min(size, lo + 4);
  lo = std::max(1, hi - 4);
  return {lo, hi};
}

std::string terminal_text(double reward) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+g", reward);
  return buf;
}
}  // namespace

void print_value_window(std::ostream& out, const envs::GridWorld& world,
                        const std::vector<double>& values, envs::Cell centre, int decimals) {
  const auto [i0, i1] = window_range(centre.i, world.rows());
  const auto [j0, j1] = window_range(centre.j, world.cols());
  const int width = decimals + 5;
  out << "   ";
  for (int j = j0; j <= j1; ++j) out << std::setw(width) << j;
  out << "\n";
  for (int i = i0; i <= i1; ++i) {
    out << std::setw(3) << i;
    for (int j = j0; j <= j1; ++j) {
      const int s = world.state_of({i, j});
      if (world.is_terminal(s)) {
        out << std::setw(width) << terminal_text(world.reward_on_entering(s));
      } else {
        double v = values[s];
        if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.00"
        out << std::setw(width) << std::fixed << std::setprecision(decimals) << v;
      }
    }
    out << "\n";
  }
  out << std::defaultfloat;
}

core::Json value_window_json(const envs::GridWorld& world, const std::vector<double>& values,
                             envs::Cell centre) {
  const auto [i0, i1] = window_range(centre.i, world.rows());
  const auto [j0, j1] = window_range(centre.j, world.cols());
  core::Json rows = core::Json::array(), cols = core::Json::array(), grid = core::Json::array();
  for (int j = j0; j <= j1; ++j) cols.push_back(j);
  for (int i = i0; i <= i1; ++i) {
    rows.push_back(i);
    core::Json line = core::Json::array();
    for (int j = j0; j <= j1; ++j) {
      const int s = world.state_of({i, j});
      line.push_back(world.is_terminal(s) ? world.reward_on_entering(s) : values[s]);
    }
    grid.push_back(line);
  }
  return {{"rows", rows}, {"cols", cols}, {"values", grid}};
}

void print_arrow_map(std::ostream& out, const envs::GridWorld& world,
                     const std::vector<int>& actions) {
  out << "greedy policy (rows i = 1.." << world.rows() << " top to bottom, columns j = 1.."
      << world.cols() << " left to right; v +i, > +j, ^ -i, < -j; G goal, X obstacle, S start)\n";
  for (int i = 1; i <= world.rows(); ++i) {
    for (int j = 1; j <= world.cols(); ++j) {
      const int s = world.state_of({i, j});
      char c;
      if (s == world.goal_state()) {
        c = 'G';
      } else if (s == world.obstacle_state()) {
        c = 'X';
      } else if (s == world.start_state() && !world.config().random_start) {
        c = 'S';
      } else {
        c = actions[s] >= 0 ? envs::action_arrow(actions[s]) : '.';
      }
      out << c;
      if (j < world.cols()) out << ' ';
    }
    out << "\n";
  }
}

void write_value_csv(const std::filesystem::path& path, const envs::GridWorld& world,
                     const std::vector<double>& values) {
  std::string text;
  char buf[48];
  for (int i = 1; i <= world.rows(); ++i) {
    for (int j = 1; j <= world.cols(); ++j) {
      const int s = world.state_of({i, j});
      std::snprintf(buf, sizeof buf, "%.9f", world.is_terminal(s) ? 0.0 : values[s]);
      text += buf;
      text += j < world.cols() ? ',' : '\n';
    }
  }
  core::write_text_file(path, text);
}

void draw_value_picture(const std::filesystem::path& path, const envs::GridWorld& world,
                        const std::vector<double>& values, const std::vector<int>& actions,
                        const std::string& title) {
  viz::GridPicture picture;
  picture.rows = world.rows();
  picture.cols = world.cols();
  picture.values = values;
  picture.arrows = actions;
  picture.title = title;
  picture.labels = {{world.goal_state(), "G"}, {world.obstacle_state(), "X"}};
  for (int s = 0; s < world.num_states(); ++s) {
    if (world.is_terminal(s)) {
      picture.values[s] = world.reward_on_entering(s);
      picture.arrows[s] = -1;
    }
  }
  viz::write_grid_picture(picture, path);
}

GridPolicyRun evaluate_grid_policy_file(const std::string& path, int episodes, std::uint64_t seed,
                                        std::optional<int> size, std::optional<int> max_steps,
                                        std::optional<double> epsilon) {
  GridPolicyRun run;
  run.document = policy::read_policy_file(path);
  if (run.document.env_name != "gridworld") {
    throw core::Error(path + " was learned on \"" + run.document.env_name +
                      "\", not on the gridworld");
  }
  envs::GridWorldConfig config = envs::GridWorldConfig::from_json(run.document.env_config);
  config.random_start = false;  // evaluation starts at the start cell
  if (size && *size != config.rows) {
    if (config.rows != config.cols || *size % config.rows != 0) {
      throw CLI::ValidationError("--size", std::to_string(*size) +
                                               " is not a multiple of the policy's " +
                                               std::to_string(config.rows) + " × " +
                                               std::to_string(config.cols) + " grid");
    }
    config = config.scaled(*size / config.rows);
  }
  if (max_steps) config.max_steps = *max_steps;
  run.config = config;
  envs::GridWorld world(config);
  const auto rule = policy::GridPolicy::load(run.document, algos::geometry_of(config), epsilon);
  run.description = rule.description();
  run.evaluation = algos::evaluate_on_grid(
      world, episodes, seed, [&](int s, core::Rng& rng) { return rule.choose(s, rng); });
  return run;
}

void draw_steps_histogram(const std::filesystem::path& path, const GridPolicyRun& run) {
  viz::Histogram h;
  const auto& eval = run.evaluation;
  for (std::size_t e = 0; e < eval.steps.size(); ++e) {
    if (eval.outcomes[e] == 1) h.values.push_back(eval.steps[e]);
  }
  h.left_out = eval.episodes - static_cast<int>(h.values.size());
  h.title = run.document.kind + " on " + std::to_string(run.config.rows) + " × " +
            std::to_string(run.config.cols) + ": steps to the goal";
  viz::write_histogram(h, path);
}

void check_plot_option(const std::string& path) {
  try {
    viz::check_picture_path(path);
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--plot", e.what());
  }
}

}  // namespace coral::apps
