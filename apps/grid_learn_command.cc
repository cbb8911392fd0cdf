// coral grid learn: model-free learning on the thesis' gridworld (thesis §2.3.2–2.3.6), writing
// a run folder: config.json, metrics.csv, policy.json, summary.json.

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>

#include "algos/deep/dqn.h"
#include "algos/grid_evaluation.h"
#include "algos/linear/actor_critic.h"
#include "algos/linear/linear_sarsa.h"
#include "algos/mc/mc.h"
#include "algos/td/td.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "core/progress.h"
#include "policy/function_policy_file.h"
#include "policy/grid_policy.h"
#include "policy/policy_file.h"
#include "viz/heatmap.h"
#include "viz/histogram.h"

namespace coral::apps {
namespace {

struct LearnOptions {
  std::string algo;
  std::optional<int> episodes;
  std::uint64_t seed = 0;
  std::string out;
  std::optional<double> alpha, gamma, epsilon_start, epsilon_end;
  std::string start;   // "random" or "fixed"; default per algorithm
  std::string preset;  // dqn: "thesis" (default) or "modern"
  int eval_episodes = 200;
  std::string plot;
  bool json = false;
};

/// Writes metrics.csv: one row per episode.
void write_metrics(const std::filesystem::path& path,
                   const std::vector<algos::EpisodeRecord>& rows) {
  std::string text = "episode,steps,return\n";
  text.reserve(rows.size() * 16);
  char buf[64];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%d,%.17g\n", r.episode, r.steps, r.ret);
    text += buf;
  }
  core::write_text_file(path, text);
}

bool is_approximate(const std::string& algo) {
  return algo == "linear-sarsa" || algo == "actor-critic" || algo == "dqn";
}

/// Linear Sarsa, actor–critic and DQN (thesis §2.3.4–2.3.6): trains, writes the run folder and
/// evaluates the learned rule from (5,5) as the thesis tests it (ε-greedy with ε 0.3, or the
/// softmax); --plot draws the histogram of steps to the goal (Figs 2.10, 2.12, 2.13).
void run_learn_approximate(const LearnOptions& o) {
  if (o.algo == "actor-critic" && (o.epsilon_start || o.epsilon_end)) {
    throw CLI::ValidationError("--epsilon-start/--epsilon-end",
                               "actor-critic explores with its softmax; it has no epsilon");
  }
  envs::GridWorldConfig env_config;
  env_config.random_start = o.start.empty() || o.start == "random";
  envs::GridWorld world(env_config);
  make_run_folder(o.out);
  const std::filesystem::path dir(o.out);
  core::Json learner = {{"algo", o.algo}, {"seed", o.seed}};
  auto schedule = [&](algos::ThesisEpsilon& e) {
    e.base = o.epsilon_start.value_or(e.base);
    e.floor = o.epsilon_end.value_or(e.floor);
    learner.update({{"epsilon_schedule", "max(base^ln(episode), floor)"},
                    {"epsilon_base", e.base},
                    {"epsilon_floor", e.floor}});
  };
  policy::PolicyDocument document;
  document.env_name = "gridworld";
  document.env_config = env_config.to_json();
  std::vector<algos::EpisodeRecord> records;
  std::uint64_t total_steps = 0;
  int episodes = 0;
  const auto start_time = std::chrono::steady_clock::now();
  if (o.algo == "linear-sarsa") {
    algos::linear::LinearSarsaConfig c;
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.alpha = o.alpha.value_or(c.alpha);
    c.gamma = o.gamma.value_or(c.gamma);
    schedule(c.epsilon);
    learner.update({{"episodes", c.episodes},
                    {"alpha", c.alpha},
                    {"gamma", c.gamma},
                    {"features", "bearing-pairs"},
                    {"initial_weights", "uniform(0,1)"},
                    {"test_epsilon", c.test_epsilon}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    auto r = algos::linear::train_linear_sarsa(
        world, c, [&](const algos::EpisodeRecord& e) { bar.update(e.episode); });
    policy::LinearQPolicy p;
    p.values = r.values;
    p.epsilon = c.test_epsilon;
    document.kind = policy::kLinearQKind;
    document.body = p.to_json();
    records = std::move(r.episodes);
    total_steps = r.total_steps;
  } else if (o.algo == "actor-critic") {
    algos::linear::ActorCriticConfig c;
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.actor_alpha = c.critic_alpha = o.alpha.value_or(c.actor_alpha);
    c.gamma = o.gamma.value_or(c.gamma);
    learner.update({{"episodes", c.episodes},
                    {"actor_alpha", c.actor_alpha},
                    {"critic_alpha", c.critic_alpha},
                    {"gamma", c.gamma},
                    {"actor_features", "bearing-pairs"},
                    {"critic_features", "distances"}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    auto r = algos::linear::train_actor_critic(
        world, c, [&](const algos::EpisodeRecord& e) { bar.update(e.episode); });
    policy::SoftmaxLinearPolicyBody p;
    p.actor = r.actor;
    p.critic_weights = r.critic;
    document.kind = policy::kSoftmaxLinearKind;
    document.body = p.to_json();
    records = std::move(r.episodes);
    total_steps = r.total_steps;
  } else {
    auto c = algos::deep::DqnConfig::preset(o.preset.empty() ? "thesis" : o.preset);
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.learning_rate = o.alpha.value_or(c.learning_rate);
    c.gamma = o.gamma.value_or(c.gamma);
    schedule(c.epsilon);
    learner.update({{"preset", o.preset.empty() ? "thesis" : o.preset},
                    {"episodes", c.episodes},
                    {"hidden", c.hidden},
                    {"activation", policy::activation_name(c.activation)},
                    {"optimizer", c.optimizer == algos::deep::DqnOptimizer::kSgd ? "sgd" : "adam"},
                    {"learning_rate", c.learning_rate},
                    {"gamma", c.gamma},
                    {"loss", c.loss == algos::deep::DqnLoss::kSquared ? "squared" : "huber"},
                    {"replay_capacity", c.replay_capacity},
                    {"updates_per_episode", c.updates_per_episode},
                    {"update_every_step", c.update_every_step},
                    {"batch_size", c.batch_size},
                    {"target_sync_interval", c.target_sync_interval},
                    {"test_epsilon", c.test_epsilon}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    auto r = algos::deep::train_dqn(world, c,
                                    [&](const algos::EpisodeRecord& e) { bar.update(e.episode); });
    learner["updates"] = r.updates;
    policy::MlpQPolicy p;
    p.grid = algos::geometry_of(env_config);
    p.network = std::move(r.network);
    p.epsilon = c.test_epsilon;
    document.kind = policy::kMlpQKind;
    document.body = p.to_json();
    records = std::move(r.episodes);
    total_steps = r.total_steps;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  document.learner_config = learner;
  document.source = (dir / "policy.json").string();
  policy::write_policy_file(dir / "policy.json", document);
  core::write_json_file(dir / "config.json",
                        {{"command", "grid learn"},
                         {"learner", learner},
                         {"env", {{"name", "gridworld"}, {"config", env_config.to_json()}}}});
  write_metrics(dir / "metrics.csv", records);

  envs::GridWorldConfig eval_config = env_config;
  eval_config.random_start = false;
  envs::GridWorld eval_world(eval_config);
  const auto rule = policy::GridPolicy::load(document, algos::geometry_of(eval_config));
  const auto eval =
      algos::evaluate_on_grid(eval_world, o.eval_episodes, o.seed + 1,
                              [&](int s, core::Rng& rng) { return rule.choose(s, rng); });
  double last_returns = 0;
  const int tail = std::min<int>(1000, static_cast<int>(records.size()));
  for (int k = static_cast<int>(records.size()) - tail; k < static_cast<int>(records.size()); ++k)
    last_returns += records[k].ret;
  const core::Json summary = {
      {"algo", o.algo},
      {"episodes", episodes},
      {"seed", o.seed},
      {"total_steps", total_steps},
      {"wall_seconds", seconds},
      {"steps_per_second", seconds > 0 ? total_steps / seconds : 0.0},
      {"mean_return_last_1000", tail ? last_returns / tail : 0.0},
      {"evaluation",
       {{"episodes", eval.episodes},
        {"rule", rule.description()},
        {"start", core::Json::array({eval_config.start.i, eval_config.start.j})},
        {"success_rate", eval.success_rate},
        {"obstacle_rate", eval.obstacle_rate},
        {"mean_steps", eval.mean_steps},
        {"mean_steps_to_goal", eval.mean_steps_to_goal},
        {"mean_closest_obstacle_distance", eval.mean_closest_obstacle_distance}}}};
  core::write_json_file(dir / "summary.json", summary);
  if (!o.plot.empty()) {
    viz::Histogram h;
    for (std::size_t e = 0; e < eval.steps.size(); ++e) {
      if (eval.outcomes[e] == 1) h.values.push_back(eval.steps[e]);
    }
    h.left_out = eval.episodes - static_cast<int>(h.values.size());
    h.title = o.algo + ", " + std::to_string(episodes) + " episodes: steps to the goal from (5,5)";
    viz::write_histogram(h, o.plot);
  }
  if (o.json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  std::printf("%s: %d episodes, %llu steps in %.2f s\n", o.algo.c_str(), episodes,
              static_cast<unsigned long long>(total_steps), seconds);
  std::printf(
      "%s from (%d,%d), %d episodes: success %.1f %%, obstacle %.1f %%, mean steps to the goal "
      "%.1f\n",
      rule.description().c_str(), eval_config.start.i, eval_config.start.j, eval.episodes,
      100 * eval.success_rate, 100 * eval.obstacle_rate, eval.mean_steps_to_goal);
  std::printf("run folder: %s\n", o.out.c_str());
}

void run_learn(const LearnOptions& o) {
  if (!o.plot.empty()) check_plot_option(o.plot);
  if (!o.preset.empty() && o.algo != "dqn")
    throw CLI::ValidationError("--preset", "applies only to --algo dqn");
  if (is_approximate(o.algo)) {
    run_learn_approximate(o);
    return;
  }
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
    if (o.alpha)
      throw CLI::ValidationError("--alpha",
                                 "Monte Carlo methods average returns; they take no step size");
    c.episodes = episodes = o.episodes.value_or(c.episodes);
    c.seed = o.seed;
    c.gamma = o.gamma.value_or(c.gamma);
    c.epsilon.start = o.epsilon_start.value_or(c.epsilon.start);
    c.epsilon.end = o.epsilon_end.value_or(c.epsilon.end);
    learner.update({{"episodes", c.episodes},
                    {"gamma", c.gamma},
                    {"epsilon_start", c.epsilon.start},
                    {"epsilon_end", c.epsilon.end},
                    {"epsilon_schedule", "linear"}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    result = algos::mc::train_monte_carlo(
        world,
        o.algo == "mc-on" ? algos::mc::MonteCarloMethod::kOnPolicyFirstVisit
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
    learner.update({{"episodes", c.episodes},
                    {"alpha", c.alpha},
                    {"gamma", c.gamma},
                    {"epsilon_start", c.epsilon.start},
                    {"epsilon_end", c.epsilon.end},
                    {"epsilon_schedule", "linear"}});
    core::Progress bar("grid learn " + o.algo, c.episodes);
    result = algos::td::train_td(
        world, o.algo == "sarsa" ? algos::td::TdMethod::kSarsa : algos::td::TdMethod::kQLearning, c,
        [&](const algos::EpisodeRecord& r) { bar.update(r.episode); });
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
  core::write_json_file(dir / "config.json",
                        {{"command", "grid learn"},
                         {"learner", learner},
                         {"env", {{"name", "gridworld"}, {"config", env_config.to_json()}}}});
  write_metrics(dir / "metrics.csv", result.episodes);
  double last_returns = 0;
  const int tail = std::min<int>(1000, static_cast<int>(result.episodes.size()));
  for (int k = static_cast<int>(result.episodes.size()) - tail;
       k < static_cast<int>(result.episodes.size()); ++k) {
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
    draw_value_picture(
        o.plot, world, state_values, tabular.actions,
        o.algo + ", " + std::to_string(episodes) + " episodes: max_a q(s,a) and greedy policy");
  }
  if (o.json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  print_arrow_map(std::cout, world, tabular.actions);
  std::printf("\n%s: %d episodes, %llu steps in %.2f s (%.1f M steps/s)\n", o.algo.c_str(),
              episodes, static_cast<unsigned long long>(result.total_steps), seconds,
              seconds > 0 ? result.total_steps / seconds / 1e6 : 0.0);
  std::printf(
      "greedy policy from (%d,%d), %d episodes: success %.1f %%, obstacle %.1f %%, mean steps "
      "%.1f, "
      "closest approach to the obstacle %.2f\n",
      eval_config.start.i, eval_config.start.j, eval.episodes, 100 * eval.success_rate,
      100 * eval.obstacle_rate, eval.mean_steps, eval.mean_closest_obstacle_distance);
  std::printf("run folder: %s\n", o.out.c_str());
}

void setup_grid_learn(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<LearnOptions>();
  CLI::App* learn =
      grid.add_subcommand("learn", "learn a policy on the gridworld and write a run folder");
  learn
      ->add_option("--algo", o->algo,
                   "mc-on, mc-off, sarsa, q-learning, linear-sarsa, actor-critic or dqn")
      ->required()
      ->check(CLI::IsMember(
          {"mc-on", "mc-off", "sarsa", "q-learning", "linear-sarsa", "actor-critic", "dqn"}));
  learn->add_option("--preset", o->preset, "dqn: thesis (faithful, default) or modern")
      ->check(CLI::IsMember({"thesis", "modern"}));
  learn
      ->add_option("--episodes", o->episodes,
                   "training episodes (default 100000; dqn 20000, modern 600)")
      ->check(CLI::PositiveNumber);
  learn->add_option("--seed", o->seed, "seed of every random stream (default 0)");
  learn->add_option("--out", o->out, "run folder to write")->required();
  learn
      ->add_option("--alpha", o->alpha,
                   "step size (default 0.1; dqn: the learning rate, modern 0.001)")
      ->check(CLI::Range(0.0, 1.0));
  learn->add_option("--gamma", o->gamma, "discount (default 0.9)")->check(CLI::Range(0.0, 1.0));
  learn
      ->add_option("--epsilon-start", o->epsilon_start,
                   "first episode's epsilon (default 0.8; linear-sarsa/dqn: the base of "
                   "max(base^ln(episode), floor))")
      ->check(CLI::Range(0.0, 1.0));
  learn
      ->add_option(
          "--epsilon-end", o->epsilon_end,
          "last episode's epsilon (default 0.1 mc-on, 0.3 otherwise; linear-sarsa/dqn: the floor)")
      ->check(CLI::Range(0.0, 1.0));
  learn
      ->add_option("--start", o->start,
                   "episode starts: fixed (5,5) or random (default fixed for MC, random for TD)")
      ->check(CLI::IsMember({"fixed", "random"}));
  learn
      ->add_option("--eval-episodes", o->eval_episodes,
                   "greedy evaluation episodes after training (default 200)")
      ->check(CLI::NonNegativeNumber);
  learn->add_option("--plot", o->plot,
                    "draw max_a q and the greedy arrows (.png or .svg); "
                    "linear-sarsa/actor-critic/dqn: the histogram of steps to the goal");
  learn->add_flag("--json", o->json, "print summary.json instead of the arrow map");
  learn->callback([o] { run_learn(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("grid learn", setup_grid_learn);

}  // namespace coral::apps
