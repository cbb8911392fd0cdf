// coral plot RUN_DIR… --out FILE: the thesis' figures from run folders.
//  - a gridworld run folder with a tabular policy: max_a q(s,a) and the greedy arrows
//  (Figs 2.7–2.9);
//  - a gridworld run folder with a linear, actor–critic or DQN policy: the histogram of steps to
//    the goal over 200 evaluation episodes from (5,5) (Figs 2.10, 2.12, 2.13);
//  - multi-agent folders (`coral marl train --out DIR`, or one seed's run folder): Fig 3.2, one
//    curve per folder (mean ± std of the return per block of 200 episodes);
//  - `coral mpe train` folders: learning curves, one per method (its folders' mean return and
//    95 % interval, apps/learning_curves.h), against environment steps or (--x wall-time) wall
//    time.
// Figs 2.3–2.5 come from `coral grid dp --plot`.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/command.h"
#include "apps/grid_common.h"
#include "apps/learning_curves.h"
#include "apps/marl_common.h"
#include "apps/run_folder.h"
#include "policy/policy_file.h"

namespace coral::apps {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::vector<std::string> runs;
  std::string out;
  int episodes = 200;
  std::uint64_t seed = 0;
  std::string x = "env-steps";  // learning curves: env-steps or wall-time
};

std::string command_of(const fs::path& dir) {
  const auto config = core::read_json_file(dir / RunFolder::kConfig);
  return core::get_field_or<std::string>(config, "command", (dir / RunFolder::kConfig).string(),
                                         "");
}

/// Blocks of a multi-agent folder: blocks.csv of `coral marl train`, or one seed's metrics.csv.
std::vector<algos::marl::BlockStats> blocks_of(const fs::path& dir) {
  if (fs::exists(dir / RunFolder::kBlocks)) return read_blocks_csv(dir / RunFolder::kBlocks);
  std::ifstream in(dir / RunFolder::kMetrics);
  if (!in) throw core::Error(dir.string() + " has neither blocks.csv nor metrics.csv");
  std::string line;
  std::getline(in, line);
  if (line != "episode,steps,return,outcome") {
    throw core::Error((dir / RunFolder::kMetrics).string() +
                      " is not a multi-agent metrics file (header \"" + line + "\")");
  }
  std::vector<algos::marl::MarlEpisode> episodes;
  for (int number = 2; std::getline(in, line); ++number) {
    algos::marl::MarlEpisode e;
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%d", &e.episode, &e.steps, &e.ret, &e.outcome) != 4) {
      throw core::Error((dir / RunFolder::kMetrics).string() + ":" + std::to_string(number) +
                        ": malformed row");
    }
    episodes.push_back(e);
  }
  return algos::marl::block_statistics({episodes}, 200);
}

/// The name of a multi-agent folder's curve: its method, from its (first seed's) config.
std::string curve_name(const fs::path& dir) {
  for (const auto& candidate : {dir / RunFolder::kConfig, dir / "seed-0" / RunFolder::kConfig}) {
    if (fs::exists(candidate)) {
      const auto config = core::read_json_file(candidate);
      if (config.contains("learner") && config["learner"].contains("algo")) {
        return config["learner"]["algo"].get<std::string>();
      }
    }
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && fs::exists(entry.path() / RunFolder::kConfig)) {
      const auto config = core::read_json_file(entry.path() / RunFolder::kConfig);
      if (config.contains("learner") && config["learner"].contains("algo")) {
        return config["learner"]["algo"].get<std::string>();
      }
    }
  }
  return dir.filename().string();
}

bool is_multi_agent(const fs::path& dir) {
  if (fs::exists(dir / RunFolder::kBlocks)) return true;
  if (!fs::exists(dir / RunFolder::kConfig)) return false;
  const auto command = command_of(dir);
  return command == "marl train" || command == "arena train";
}

// Learning curves of `coral mpe train` folders, one per method.
void plot_learning_curves(const PlotOptions& o) {
  std::vector<RunCurve> runs;
  std::string scenario;
  for (const auto& dir : o.runs) {
    if (!is_mpe_training(dir))
      throw CLI::ValidationError("RUN_DIR", dir +
                                                " is not a run folder of coral mpe train, and "
                                                "the others are");
    runs.push_back(read_run_curve(dir));
    if (!runs.back().scenario.empty()) scenario = runs.back().scenario;
  }
  const bool wall = o.x == "wall-time";
  viz::LineChart chart;
  chart.title =
      scenario + ": mean return per agent per episode (behaviour), mean and 95 % interval";
  chart.x_label = wall ? "wall time (s)" : "environment steps";
  chart.y_label = "return";
  chart.series = method_series(runs, wall);
  viz::write_line_chart(chart, o.out);
  std::cout << chart.series.size() << " learning curve(s) from " << runs.size()
            << " run folder(s) written to " << o.out << "\n";
}

void run_plot(const PlotOptions& o) {
  check_plot_option(o.out);
  for (const auto& run : o.runs) {
    if (!fs::is_directory(run)) throw CLI::ValidationError("RUN_DIR", run + " is not a folder");
  }
  if (is_mpe_training(o.runs.front())) return plot_learning_curves(o);
  bool all_multi = true, any_multi = false;
  for (const auto& run : o.runs) {
    const bool multi = is_multi_agent(run);
    all_multi = all_multi && multi;
    any_multi = any_multi || multi;
  }
  if (any_multi && !all_multi) {
    throw CLI::ValidationError(
        "RUN_DIR", "multi-agent folders and gridworld run folders cannot share one figure");
  }
  if (all_multi) {
    std::vector<std::pair<std::string, std::vector<algos::marl::BlockStats>>> curves;
    for (const auto& run : o.runs) curves.emplace_back(curve_name(run), blocks_of(run));
    draw_fig_3_2(o.out, curves, 2);
    std::cout << "Fig 3.2 with " << curves.size() << " curve(s) written to " << o.out << "\n";
    return;
  }
  if (o.runs.size() != 1)
    throw CLI::ValidationError("RUN_DIR", "a gridworld figure takes exactly one run folder");
  const fs::path dir = o.runs.front();
  if (command_of(dir) != "grid learn")
    throw core::Error(dir.string() + " is not a run folder of coral grid learn");
  const auto document = policy::read_policy_file(dir / RunFolder::kPolicy);
  if (document.kind == "tabular") {
    const auto tabular = policy::TabularPolicy::from_json(document.body, document.source);
    const envs::GridWorld world(envs::GridWorldConfig::from_json(document.env_config));
    if (tabular.num_states != world.num_states())
      throw core::Error(document.source + " does not fit its gridworld");
    std::vector<double> values(world.num_states(), 0.0);
    for (int s = 0; s < world.num_states(); ++s) {
      if (world.is_terminal(s)) continue;
      const double* q =
          tabular.action_values.data() + static_cast<std::size_t>(s) * tabular.num_actions;
      values[s] = *std::max_element(q, q + tabular.num_actions);
    }
    const std::string algo = core::get_field_or<std::string>(document.learner_config, "algo",
                                                             document.source, "tabular");
    draw_value_picture(o.out, world, values, tabular.actions,
                       algo + ": max_a q(s,a) and the greedy policy (Figs 2.7-2.9)");
    std::cout << "value map with the greedy policy written to " << o.out << "\n";
    return;
  }
  const auto run =
      evaluate_grid_policy_file((dir / RunFolder::kPolicy).string(), o.episodes, o.seed);
  draw_steps_histogram(o.out, run);
  std::cout << "histogram of steps to the goal over " << o.episodes << " episodes written to "
            << o.out << "\n";
}

void setup_plot(CLI::App& root) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* plot =
      root.add_subcommand("plot",
                          "the thesis' figures (2.7-2.13, 3.2) from run folders, and learning "
                          "curves of coral mpe train folders");
  plot->add_option("RUN_DIR", o->runs,
                   "run folders (several multi-agent folders: one curve each; coral mpe train "
                   "folders: one curve per method, over its folders)")
      ->required();
  plot->add_option("--out", o->out, "the figure (.png or .svg)")->required();
  plot->add_option("--episodes", o->episodes, "evaluation episodes for histograms (default 200)")
      ->check(CLI::PositiveNumber);
  plot->add_option("--seed", o->seed, "evaluation seed (default 0)");
  plot->add_option("--x", o->x,
                   "coral mpe train folders: the curves against env-steps (default) or "
                   "wall-time")
      ->check(CLI::IsMember({"env-steps", "wall-time"}));
  plot->callback([o] { run_plot(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("plot", setup_plot);

}  // namespace coral::apps
