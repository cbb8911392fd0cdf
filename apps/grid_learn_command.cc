// coral grid learn: model-free learning on the thesis' gridworld (thesis §2.3.2–2.3.3), writing
// a run folder: config.json, metrics.csv, policy.json, summary.json.

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>

#include "algos/grid_evaluation.h"
#include "algos/mc/mc.h"
#include "algos/td/td.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "core/progress.h"
#include "policy/policy_file.h"
#include "viz/heatmap.h"

namespace coral::apps {
namespace {

struct LearnOptions {
  std::string algo;
  std::optional<int> episodes;
  std::uint64_t seed = 0;
  std::string out;
  std::optional<double> alpha, gamma, epsilon_start, epsilon_end;
  std::string start;  // "random" or "fixed"; default per algorithm
  int eval_episodes = 200;
  std::string plot;
  bool json = false;
};

/// Writes metrics.csv: one row per episode.
void write_metrics(const std::filesystem::path& path, const std::vector<algos::EpisodeRecord>& rows) {
  std::string text = "episode,steps,return\n";
  text.reserve(rows.size() * 16);
  char buf[64];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%d,%.17g\n", r.episode, r.steps, r.ret);
    text += buf;
  }
  core::write_text_file(path, text);
}

void run_learn(const LearnOptions& o) {
  if (!o.plot.empty()) viz::check_picture_path(o.plot);
  const bool monte_carlo = o.algo == "mc-on" || o.algo == "mc-off";
  envs::GridWorldConfig env_config;
  // The thesis starts Monte Carlo episodes at (5,5); TD learning episodes start anywhere.
  env_config.random_start = o.start.empty() ? !monte_carlo : o.start == "random";
  envs::GridWorld world(env_config);
  make_run_folder(o.out);
  const std::filesystem::path dir(o.out);

  core::Json learner = {{"algo", o.algo}, {"seed", o.seed}};
  int episodes;
  algos::TabularResult result;
  const auto start_time = std::chrono::steady_clock::now();
  if (monte_carlo) {
    auto c = o.algo == "mc-on" ? algos::mc::MonteCarloConfig::on_policy()
                               : algos::mc::MonteCarloConfig::off_policy();
    if (o.alpha) throw CLI::ValidationError("--alpha", "Monte Carlo methods average returns; they take no step size");
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.gamma = o.gamma.value_or(c.gamma);
    c.epsilon.start = o.epsilon_start.value_or(c.epsilon.start);
    c.epsilon.end = o.epsilon_end.value_or(c.epsilon.end);
    learner.update({{"episodes", c.episodes}, {"gamma", c.gamma},
                    {"epsilon_start", c.epsilon.start}, {"epsilon_end", c.epsilon.end},
                    {"epsilon_schedule", "linear"}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    result = algos::mc::train_monte_carlo(
        world, o.algo == "mc-on" ? algos::mc::MonteCarloMethod::kOnPolicyFirstVisit
                                 : algos::mc::MonteCarloMethod::kOffPolicyWeighted,
        c, [&](const algos::EpisodeRecord& r) { bar.update(r.episode); });
  } else {
    algos::td::TdConfig c;
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.alpha = o.alpha.value_or(c.alpha);
    c.gamma = o.gamma.value_or(c.gamma);
    c.epsilon.start = o.epsilon_start.value_or(c.epsilon.start);
    c.epsilon.end = o.epsilon_end.value_or(c.epsilon.end);
    learner.update({{"episodes", c.episodes}, {"alpha", c.alpha}, {"gamma", c.gamma},
                    {"epsilon_start", c.epsilon.start}, {"epsilon_end", c.epsilon.end},
                    {"epsilon_schedule", "linear"}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    result = algos::td::train_td(world, o.algo == "sarsa" ? algos::td::TdMethod::kSarsa
                                                          : algos::td::TdMethod::kQLearning,
                                 c, [&](const algos::EpisodeRecord& r) { bar.update(r.episode); });
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  // The greedy policy and its evaluation from the start cell (5,5).
  policy::TabularPolicy tabular;
  tabular.num_states = world.num_states();
  tabular.num_actions = envs::kNumActions;
  tabular.action_values = result.values.q;
  tabular.actions.resize(world.num_states());
  std::vector<double> state_values(world.num_states(), 0.0);
  for (int s = 0; s < world.num_states(); ++s) {
    tabular.actions[s] = world.is_terminal(s) ? -1 : result.values.greedy(s);
    state_values[s] = world.is_terminal(s) ? 0.0 : result.values.max_value(s);
  }
  envs::GridWorldConfig eval_config = env_config;
  eval_config.random_start = false;
  envs::GridWorld eval_world(eval_config);
  const auto eval = algos::evaluate_on_grid(eval_world, o.eval_episodes, o.seed + 1,
                                            [&](int s, core::Rng&) { return tabular.actions[s]; });

  policy::PolicyDocument document;
  document.kind = "tabular";
  document.env_name = "gridworld";
  document.env_config = env_config.to_json();
  document.learner_config = learner;
  document.body = tabular.to_json();
  policy::write_policy_file(dir / "policy.json", document);
  core::write_json_file(dir / "config.json", {{"command", "grid learn"},
                                              {"learner", learner},
                                              {"env", {{"name", "gridworld"}, {"config", env_config.to_json()}}}});
  write_metrics(dir / "metrics.csv", result.episodes);
  double last_returns = 0;
  const int tail = std::min<int>(1000, static_cast<int>(result.episodes.size()));
  for (int k = static_cast<int>(result.episodes.size()) - tail; k < static_cast<int>(result.episodes.size()); ++k) {
    last_returns += result.episodes[k].ret;
  }
  const core::Json summary = {
      {"algo", o.algo},
      {"episodes", episodes},
      {"seed", o.seed},
      {"total_steps", result.total_steps},
      {"wall_seconds", seconds},
      {"steps_per_second", seconds > 0 ? result.total_steps / seconds : 0.0},
      {"mean_return_last_1000", tail ? last_returns / tail : 0.0},
      {"evaluation",
       {{"episodes", eval.episodes},
        {"start", core::Json::array({eval_config.start.i, eval_config.start.j})},
        {"success_rate", eval.success_rate},
        {"obstacle_rate", eval.obstacle_rate},
        {"mean_steps", eval.mean_steps},
        {"mean_closest_obstacle_distance", eval.mean_closest_obstacle_distance}}}};
  core::write_json_file(dir / "summary.json", summary);
  if (!o.plot.empty()) {
    draw_value_picture(o.plot, world, state_values, tabular.actions,
                       o.algo + ", " + std::to_string(episodes) + " episodes: max_a q(s,a) and greedy policy");
  }
  if (o.json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  print_arrow_map(std::cout, world, tabular.actions);
  std::printf("\n%s: %d episodes, %llu steps in %.2f s (%.1f M steps/s)\n", o.algo.c_str(), episodes,
              static_cast<unsigned long long>(result.total_steps), seconds,
              seconds > 0 ? result.total_steps / seconds / 1e6 : 0.0);
  std::printf("greedy policy from (%d,%d), %d episodes: success %.1f %%, obstacle %.1f %%, mean steps %.1f, "
              "closest approach to the obstacle %.2f\n",
              eval_config.start.i, eval_config.start.j, eval.episodes, 100 * eval.success_rate,
              100 * eval.obstacle_rate, eval.mean_steps, eval.mean_closest_obstacle_distance);
  std::printf("run folder: %s\n", o.out.c_str());
}

void setup_grid_learn(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<LearnOptions>();
  CLI::App* learn = grid.add_subcommand("learn", "learn a policy on the gridworld and write a run folder");
  learn->add_option("--algo", o->algo, "mc-on, mc-off, sarsa or q-learning")
      ->required()
      ->check(CLI::IsMember({"mc-on", "mc-off", "sarsa", "q-learning"}));
  learn->add_option("--episodes", o->episodes, "training episodes (default 100000)")->check(CLI::PositiveNumber);
  learn->add_option("--seed", o->seed, "seed of every random stream (default 0)");
  learn->add_option("--out", o->out, "run folder to write")->required();
  learn->add_option("--alpha", o->alpha, "TD step size (default 0.1)")->check(CLI::Range(0.0, 1.0));
  learn->add_option("--gamma", o->gamma, "discount (default 0.9)")->check(CLI::Range(0.0, 1.0));
  learn->add_option("--epsilon-start", o->epsilon_start, "first episode's epsilon (default 0.8)")->check(CLI::Range(0.0, 1.0));
  learn->add_option("--epsilon-end", o->epsilon_end, "last episode's epsilon (default 0.1 mc-on, 0.3 otherwise)")->check(CLI::Range(0.0, 1.0));
  learn->add_option("--start", o->start, "episode starts: fixed (5,5) or random (default fixed for MC, random for TD)")
      ->check(CLI::IsMember({"fixed", "random"}));
  learn->add_option("--eval-episodes", o->eval_episodes, "greedy evaluation episodes after training (default 200)")
      ->check(CLI::NonNegativeNumber);
  learn->add_option("--plot", o->plot, "draw max_a q and the greedy arrows (.png or .svg)");
  learn->add_flag("--json", o->json, "print summary.json instead of the arrow map");
  learn->callback([o] { run_learn(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid learn", setup_grid_learn);

}  // namespace coral::apps
