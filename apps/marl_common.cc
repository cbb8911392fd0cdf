#include "apps/marl_common.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "envs/arena/arena.h"
#include "policy/policy_file.h"
#include "viz/line_chart.h"

namespace coral::apps {

const Registry<algos::marl::MarlMethod>& marl_methods() {
  using algos::marl::MarlMethod;
  static const Registry<MarlMethod> methods(
      "method", {{"cq", "centralized Q", MarlMethod::kCentralizedQ},
                 {"hq", "hysteretic Q", MarlMethod::kHystereticQ},
                 {"maac", "multi-agent actor-critic", MarlMethod::kActorCritic}});
  return methods;
}

void write_marl_run_folder(const RunFolder& folder, const std::string& command,
                           const algos::marl::MarlConfig& config, const envs::CoverageConfig& env,
                           const algos::marl::MarlResult& result, double seconds) {
  folder.write_config(command, config.to_json(), env.name, env.to_json());
  std::string text = "episode,steps,return,outcome\n";
  char buf[96];
  for (const auto& e : result.episodes) {
    std::snprintf(buf, sizeof buf, "%d,%d,%.17g,%d\n", e.episode, e.steps, e.ret, e.outcome);
    text += buf;
  }
  folder.write_metrics(text);
  policy::PolicyDocument document;
  document.kind = policy::kTeamLinearKind;
  document.env_name = env.name;
  document.env_config = env.to_json();
  document.learner_config = config.to_json();
  document.body = result.policy.to_json();
  folder.write_policy(document);
  const auto blocks = algos::marl::block_statistics({result.episodes}, 200);
  folder.write_summary(
      {{"algo", algos::marl::marl_method_name(config.method)},
       {"seed", config.seed},
       {"episodes", result.episodes.size()},
       {"total_steps", result.total_steps},
       {"wall_seconds", seconds},
       {"ns_per_step", result.total_steps ? seconds / result.total_steps * 1e9 : 0.0},
       {"final_block",
        {{"mean", blocks.back().mean},
         {"std", blocks.back().std},
         {"success_rate", blocks.back().success_rate}}}});
}

ArenaTraining train_arena_team(const std::string& task, int robots, algos::marl::MarlMethod method,
                               int episodes, std::uint64_t seed, const RunFolder& folder) {
  if (method == algos::marl::MarlMethod::kCentralizedQ && robots > 2) {
    throw CLI::ValidationError("--robots",
                               "centralized Q is limited to two robots; use maac or hq");
  }
  const auto env = envs::arena_for(envs::arena_task_from_name(task), robots);
  algos::marl::MarlConfig config;
  config.method = method;
  config.episodes = episodes;
  config.seed = seed;
  config.features =
      robots == 2 ? policy::TeamFeatureSet::kBearings : policy::TeamFeatureSet::kLocal;
  config.gamma = 1.0;  // SPEC §4
  envs::CoverageWorld world(env);
  const auto start = std::chrono::steady_clock::now();
  auto result = algos::marl::train_marl(world, config);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_marl_run_folder(folder, "arena train", config, env, result, seconds);
  envs::CoverageWorld eval_world(env);
  const auto evaluation =
      algos::marl::evaluate_team(eval_world, result.policy, 200, seed + 1, false);
  return {env, config, std::move(result), seconds, evaluation};
}

void write_blocks_csv(const std::filesystem::path& path,
                      const std::vector<algos::marl::BlockStats>& blocks) {
  std::string text = "block,mean,std,success_rate\n";
  char buf[128];
  for (const auto& b : blocks) {
    std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g\n", b.block, b.mean, b.std,
                  b.success_rate);
    text += buf;
  }
  core::write_text_file(path, text);
}

std::vector<algos::marl::BlockStats> read_blocks_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error("cannot open " + path.string());
  std::string line;
  std::getline(in, line);
  if (line != "block,mean,std,success_rate") {
    throw core::Error(path.string() + ": not a blocks.csv (its header is \"" + line + "\")");
  }
  std::vector<algos::marl::BlockStats> blocks;
  for (int number = 2; std::getline(in, line); ++number) {
    algos::marl::BlockStats b;
    char tail;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf%c", &b.block, &b.mean, &b.std, &b.success_rate,
                    &tail) != 4) {
      throw core::Error(path.string() + ":" + std::to_string(number) +
                        ": expected block,mean,std,success_rate");
    }
    blocks.push_back(b);
  }
  return blocks;
}

void print_blocks(std::ostream& out, const std::vector<algos::marl::BlockStats>& blocks) {
  out << "   episodes        mean ±    std   success\n";
  char buf[96];
  for (const auto& b : blocks) {
    std::snprintf(buf, sizeof buf, "%5d-%-5d %10.2f ± %6.2f   %6.1f %%\n", (b.block - 1) * 200 + 1,
                  b.block * 200, b.mean, b.std, 100 * b.success_rate);
    out << buf;
  }
}

void draw_fig_3_2(
    const std::filesystem::path& path,
    const std::vector<std::pair<std::string, std::vector<algos::marl::BlockStats>>>& curves,
    int agents) {
  viz::LineChart chart;
  chart.title = "Return per block of 200 episodes, mean ± std (Fig 3.2), " +
                std::to_string(agents) + " agents";
  chart.x_label = "episode";
  chart.y_label = "return";
  double lowest = 0;
  for (const auto& [name, blocks] : curves) {
    viz::Series s;
    s.name = name;
    for (const auto& b : blocks) {
      s.x.push_back(b.block * 200.0);
      s.y.push_back(b.mean);
      s.error.push_back(b.std);
      lowest = std::min(lowest, b.mean);
    }
    chart.series.push_back(std::move(s));
  }
  // Early blocks reach −1000s; the thesis' figure clips the axis so the tail is readable.
  chart.y_min = std::max(lowest, -400.0) - 20;
  chart.y_max = 20;
  viz::write_line_chart(chart, path);
}

}  // namespace coral::apps
