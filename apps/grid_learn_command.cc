// coral grid learn: model-free learning on the thesis' gridworld (thesis §2.3.2–2.3.6), writing
// a run folder: config.json, metrics.csv, policy.json, summary.json.

#include <chrono>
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
#include "apps/registry.h"
#include "apps/run_folder.h"
#include "core/progress.h"
#include "policy/function_policy_file.h"
#include "policy/grid_policy.h"
#include "policy/policy_file.h"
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

/// What a learner produced.
struct Learned {
  core::Json learner;               ///< its settings: config.json's "learner", the file's "config"
  policy::PolicyDocument document;  ///< the policy's kind and body
  std::vector<algos::EpisodeRecord> episodes;
  std::uint64_t total_steps = 0;
  int episode_count = 0;
  /// The tabular learners' greedy policy, and max_a q(s,a) per state (0 where terminal); the
  /// others' policy is the rule of `document` (policy::GridPolicy).
  std::optional<policy::TabularPolicy> tabular;
  std::vector<double> state_values;
};

/// One learner of `coral grid learn`: its trainer, and which options it takes.
struct GridLearner {
  Learned (*train)(const LearnOptions&, envs::GridWorld&) = nullptr;
  bool fixed_start = false;  ///< episodes start at (5,5) unless --start says otherwise
  std::string no_alpha;      ///< why it takes no --alpha ("": it takes one)
  std::string no_epsilon;    ///< why it takes no --epsilon-start/--epsilon-end ("": it takes them)
  bool presets = false;      ///< it takes --preset
};

/// `train(world, config, on_episode)`'s result, with a progress bar "grid learn ALGO" over
/// `config.episodes` that `on_episode` moves.
template <class Config, class Train>
auto with_progress(const LearnOptions& o, envs::GridWorld& world, const Config& config,
                   Train train) {
  core::Progress bar("grid learn " + o.algo, config.episodes);
  return train(world, config, [&bar](const algos::EpisodeRecord& e) { bar.update(e.episode); });
}

/// The linear ε schedule of the tabular learners (thesis §2.3.2–2.3.3), with the options'.
template <class Schedule>
void linear_epsilon(const LearnOptions& o, Schedule& epsilon, core::Json& learner) {
  epsilon.start = o.epsilon_start.value_or(epsilon.start);
  epsilon.end = o.epsilon_end.value_or(epsilon.end);
  learner.update({{"epsilon_start", epsilon.start},
                  {"epsilon_end", epsilon.end},
                  {"epsilon_schedule", "linear"}});
}

/// The schedule max(base^ln(episode), floor) of linear Sarsa and DQN, with the options'.
void thesis_epsilon(const LearnOptions& o, algos::ThesisEpsilon& e, core::Json& learner) {
  e.base = o.epsilon_start.value_or(e.base);
  e.floor = o.epsilon_end.value_or(e.floor);
  learner.update({{"epsilon_schedule", "max(base^ln(episode), floor)"},
                  {"epsilon_base", e.base},
                  {"epsilon_floor", e.floor}});
}

/// A learner's start: `config` with the options' episodes, seed and gamma, and the settings
/// every learner has (algo, seed, episodes, gamma).
template <class Config>
Learned begin(const LearnOptions& o, Config& config) {
  Learned l;
  config.episodes = l.episode_count = o.episodes.value_or(config.episodes);
  config.seed = o.seed;
  config.gamma = o.gamma.value_or(config.gamma);
  l.learner = {
      {"algo", o.algo}, {"seed", o.seed}, {"episodes", config.episodes}, {"gamma", config.gamma}};
  return l;
}

/// A learner's end: its policy (`kind`, `body`) and the training's episodes.
template <class Result>
Learned finish(Learned l, const char* kind, core::Json body, Result& result) {
  l.document.kind = kind;
  l.document.body = std::move(body);
  l.episodes = std::move(result.episodes);
  l.total_steps = result.total_steps;
  return l;
}

/// A tabular learner's result as a greedy policy (kind "tabular") with its state values.
Learned tabular_learned(const envs::GridWorld& world, algos::TabularResult result, Learned l) {
  policy::TabularPolicy tabular;
  tabular.num_states = world.num_states();
  tabular.num_actions = envs::kNumActions;
  tabular.action_values = result.values.q;
  tabular.actions.resize(world.num_states());
  l.state_values.assign(world.num_states(), 0.0);
  for (int s = 0; s < world.num_states(); ++s) {
    tabular.actions[s] = world.is_terminal(s) ? -1 : result.values.greedy(s);
    l.state_values[s] = world.is_terminal(s) ? 0.0 : result.values.max_value(s);
  }
  auto body = tabular.to_json();
  l.tabular = std::move(tabular);
  return finish(std::move(l), "tabular", std::move(body), result);
}

/// Monte Carlo control, on-policy first visit or off-policy weighted (thesis §2.3.2).
template <algos::mc::MonteCarloMethod method>
Learned train_monte_carlo(const LearnOptions& o, envs::GridWorld& world) {
  constexpr bool on = method == algos::mc::MonteCarloMethod::kOnPolicyFirstVisit;
  auto c =
      on ? algos::mc::MonteCarloConfig::on_policy() : algos::mc::MonteCarloConfig::off_policy();
  Learned l = begin(o, c);
  linear_epsilon(o, c.epsilon, l.learner);
  auto r = with_progress(o, world, c, [](auto& w, const auto& config, const auto& on_episode) {
    return algos::mc::train_monte_carlo(w, method, config, on_episode);
  });
  return tabular_learned(world, std::move(r), std::move(l));
}

/// Sarsa or Q-learning (thesis §2.3.3).
template <algos::td::TdMethod method>
Learned train_td(const LearnOptions& o, envs::GridWorld& world) {
  algos::td::TdConfig c;
  Learned l = begin(o, c);
  c.alpha = o.alpha.value_or(c.alpha);
  l.learner["alpha"] = c.alpha;
  linear_epsilon(o, c.epsilon, l.learner);
  auto r = with_progress(o, world, c, [](auto& w, const auto& config, const auto& on_episode) {
    return algos::td::train_td(w, method, config, on_episode);
  });
  return tabular_learned(world, std::move(r), std::move(l));
}

/// Linear Sarsa over the bearing-pair features (thesis §2.3.4).
Learned train_linear_sarsa(const LearnOptions& o, envs::GridWorld& world) {
  algos::linear::LinearSarsaConfig c;
  Learned l = begin(o, c);
  c.alpha = o.alpha.value_or(c.alpha);
  thesis_epsilon(o, c.epsilon, l.learner);
  l.learner.update({{"alpha", c.alpha},
                    {"features", "bearing-pairs"},
                    {"initial_weights", "uniform(0,1)"},
                    {"test_epsilon", c.test_epsilon}});
  auto r = with_progress(o, world, c, &algos::linear::train_linear_sarsa);
  return finish(std::move(l), policy::kLinearQKind,
                policy::LinearQPolicy{r.values, c.test_epsilon}.to_json(), r);
}

/// Actor–critic: a softmax actor over bearing pairs, a critic over distances (thesis §2.3.5).
Learned train_actor_critic(const LearnOptions& o, envs::GridWorld& world) {
  algos::linear::ActorCriticConfig c;
  Learned l = begin(o, c);
  c.actor_alpha = c.critic_alpha = o.alpha.value_or(c.actor_alpha);
  l.learner.update({{"actor_alpha", c.actor_alpha},
                    {"critic_alpha", c.critic_alpha},
                    {"actor_features", "bearing-pairs"},
                    {"critic_features", "distances"}});
  auto r = with_progress(o, world, c, &algos::linear::train_actor_critic);
  return finish(std::move(l), policy::kSoftmaxLinearKind,
                policy::SoftmaxLinearPolicyBody{r.actor, r.critic}.to_json(), r);
}

/// DQN, the thesis' network or a modern preset (thesis §2.3.6).
Learned train_dqn(const LearnOptions& o, envs::GridWorld& world) {
  const std::string preset = o.preset.empty() ? "thesis" : o.preset;
  auto c = algos::deep::DqnConfig::preset(preset);
  Learned l = begin(o, c);
  c.learning_rate = o.alpha.value_or(c.learning_rate);
  thesis_epsilon(o, c.epsilon, l.learner);
  l.learner.update({{"preset", preset},
                    {"hidden", c.hidden},
                    {"activation", policy::activation_name(c.activation)},
                    {"optimizer", c.optimizer == algos::deep::DqnOptimizer::kSgd ? "sgd" : "adam"},
                    {"learning_rate", c.learning_rate},
                    {"loss", c.loss == algos::deep::DqnLoss::kSquared ? "squared" : "huber"},
                    {"replay_capacity", c.replay_capacity},
                    {"updates_per_episode", c.updates_per_episode},
                    {"update_every_step", c.update_every_step},
                    {"batch_size", c.batch_size},
                    {"target_sync_interval", c.target_sync_interval},
                    {"test_epsilon", c.test_epsilon}});
  auto r = with_progress(o, world, c, &algos::deep::train_dqn);
  l.learner["updates"] = r.updates;
  const policy::MlpQPolicy p{algos::geometry_of(world.config()), std::move(r.network),
                             c.test_epsilon};
  return finish(std::move(l), policy::kMlpQKind, p.to_json(), r);
}

/// The learners, by their --algo names.
const Registry<GridLearner>& learners() {
  using algos::mc::MonteCarloMethod;
  using algos::td::TdMethod;
  const std::string monte_carlo = "Monte Carlo methods average returns; they take no step size";
  static const Registry<GridLearner> table(
      "learner",
      {{"mc-on",
        "on-policy first-visit Monte Carlo",
        {&train_monte_carlo<MonteCarloMethod::kOnPolicyFirstVisit>, true, monte_carlo, "", false}},
       {"mc-off",
        "off-policy weighted Monte Carlo",
        {&train_monte_carlo<MonteCarloMethod::kOffPolicyWeighted>, true, monte_carlo, "", false}},
       {"sarsa", "tabular Sarsa", {&train_td<TdMethod::kSarsa>, false, "", "", false}},
       {"q-learning",
        "tabular Q-learning",
        {&train_td<TdMethod::kQLearning>, false, "", "", false}},
       {"linear-sarsa",
        "Sarsa, linear in bearing pairs",
        {&train_linear_sarsa, false, "", "", false}},
       {"actor-critic",
        "softmax actor, linear critic",
        {&train_actor_critic, false, "",
         "actor-critic explores with its softmax; it has no epsilon", false}},
       {"dqn", "deep Q-network", {&train_dqn, false, "", "", true}}});
  return table;
}

/// Writes metrics.csv: one row per episode.
void write_metrics(const RunFolder& folder, const std::vector<algos::EpisodeRecord>& rows) {
  std::string text = "episode,steps,return\n";
  text.reserve(rows.size() * 16);
  char buf[64];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%d,%.17g\n", r.episode, r.steps, r.ret);
    text += buf;
  }
  folder.write_metrics(text);
}

/// The options a learner does not take are errors (exit status 2).
void check_options(const LearnOptions& o, const GridLearner& learner) {
  if (!o.preset.empty() && !learner.presets) {
    std::vector<std::string> with_presets;
    for (const auto& e : learners().entries())
      if (e.value.presets) with_presets.push_back(e.name);
    throw CLI::ValidationError("--preset", "applies only to --algo " + with_presets.front());
  }
  if (o.alpha && !learner.no_alpha.empty()) throw CLI::ValidationError("--alpha", learner.no_alpha);
  if ((o.epsilon_start || o.epsilon_end) && !learner.no_epsilon.empty())
    throw CLI::ValidationError("--epsilon-start/--epsilon-end", learner.no_epsilon);
}

/// The tabular learners' report: the greedy policy from (5,5), the arrow map, and with --plot
/// max_a q(s,a) with the greedy arrows.
core::Json report_tabular(const LearnOptions& o, const Learned& l, const envs::GridWorld& world,
                          envs::GridWorld& eval_world, core::Json summary, double seconds) {
  const auto& actions = l.tabular->actions;
  const auto eval = algos::evaluate_on_grid(eval_world, o.eval_episodes, o.seed + 1,
                                            [&](int s, core::Rng&) { return actions[s]; });
  const auto& start = eval_world.config().start;
  summary["evaluation"] = {{"episodes", eval.episodes},
                           {"start", core::Json::array({start.i, start.j})},
                           {"success_rate", eval.success_rate},
                           {"obstacle_rate", eval.obstacle_rate},
                           {"mean_steps", eval.mean_steps},
                           {"mean_closest_obstacle_distance", eval.mean_closest_obstacle_distance}};
  if (!o.plot.empty()) {
    draw_value_picture(o.plot, world, l.state_values, actions,
                       o.algo + ", " + std::to_string(l.episode_count) +
                           " episodes: max_a q(s,a) and greedy policy");
  }
  if (o.json) return summary;
  print_arrow_map(std::cout, world, actions);
  std::printf("\n%s: %d episodes, %llu steps in %.2f s (%.1f M steps/s)\n", o.algo.c_str(),
              l.episode_count, static_cast<unsigned long long>(l.total_steps), seconds,
              seconds > 0 ? l.total_steps / seconds / 1e6 : 0.0);
  std::printf(
      "greedy policy from (%d,%d), %d episodes: success %.1f %%, obstacle %.1f %%, mean steps "
      "%.1f, "
      "closest approach to the obstacle %.2f\n",
      start.i, start.j, eval.episodes, 100 * eval.success_rate, 100 * eval.obstacle_rate,
      eval.mean_steps, eval.mean_closest_obstacle_distance);
  return summary;
}

/// The other learners' report: their rule (policy::GridPolicy) from (5,5), and with --plot the
/// histogram of steps to the goal (Figs 2.10, 2.12, 2.13).
core::Json report_rule(const LearnOptions& o, const Learned& l, envs::GridWorld& eval_world,
                       core::Json summary, double seconds) {
  const auto rule = policy::GridPolicy::load(l.document, algos::geometry_of(eval_world.config()));
  const auto eval =
      algos::evaluate_on_grid(eval_world, o.eval_episodes, o.seed + 1,
                              [&](int s, core::Rng& rng) { return rule.choose(s, rng); });
  const auto& start = eval_world.config().start;
  summary["evaluation"] = {{"episodes", eval.episodes},
                           {"rule", rule.description()},
                           {"start", core::Json::array({start.i, start.j})},
                           {"success_rate", eval.success_rate},
                           {"obstacle_rate", eval.obstacle_rate},
                           {"mean_steps", eval.mean_steps},
                           {"mean_steps_to_goal", eval.mean_steps_to_goal},
                           {"mean_closest_obstacle_distance", eval.mean_closest_obstacle_distance}};
  if (!o.plot.empty()) {
    viz::Histogram h;
    for (std::size_t e = 0; e < eval.steps.size(); ++e) {
      if (eval.outcomes[e] == 1) h.values.push_back(eval.steps[e]);
    }
    h.left_out = eval.episodes - static_cast<int>(h.values.size());
    h.title =
        o.algo + ", " + std::to_string(l.episode_count) + " episodes: steps to the goal from (5,5)";
    viz::write_histogram(h, o.plot);
  }
  if (o.json) return summary;
  std::printf("%s: %d episodes, %llu steps in %.2f s\n", o.algo.c_str(), l.episode_count,
              static_cast<unsigned long long>(l.total_steps), seconds);
  std::printf(
      "%s from (%d,%d), %d episodes: success %.1f %%, obstacle %.1f %%, mean steps to the goal "
      "%.1f\n",
      rule.description().c_str(), start.i, start.j, eval.episodes, 100 * eval.success_rate,
      100 * eval.obstacle_rate, eval.mean_steps_to_goal);
  return summary;
}

/// Trains the learner --algo names, writes the run folder and evaluates the learned policy from
/// (5,5) as the thesis tests it: the greedy tabular policy, or the rule of the others (ε-greedy
/// with ε 0.3, or the softmax).
void run_learn(const LearnOptions& o) {
  if (!o.plot.empty()) check_plot_option(o.plot);
  const GridLearner& learner = learners().at(o.algo);
  check_options(o, learner);
  envs::GridWorldConfig env_config;
  // The thesis starts Monte Carlo episodes at (5,5); the others' episodes start anywhere.
  env_config.random_start = o.start.empty() ? !learner.fixed_start : o.start == "random";
  envs::GridWorld world(env_config);
  const RunFolder folder(o.out);

  const auto start_time = std::chrono::steady_clock::now();
  Learned l = learner.train(o, world);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  l.document.env_name = "gridworld";
  l.document.env_config = env_config.to_json();
  l.document.learner_config = l.learner;
  l.document.source = folder.file(RunFolder::kPolicy).string();
  folder.write_policy(l.document);
  folder.write_config("grid learn", l.learner, "gridworld", env_config.to_json());
  write_metrics(folder, l.episodes);

  double last_returns = 0;
  const int n = static_cast<int>(l.episodes.size());
  const int tail = std::min(1000, n);
  for (int k = n - tail; k < n; ++k) last_returns += l.episodes[k].ret;
  core::Json summary = {{"algo", o.algo},
                        {"episodes", l.episode_count},
                        {"seed", o.seed},
                        {"total_steps", l.total_steps},
                        {"wall_seconds", seconds},
                        {"steps_per_second", seconds > 0 ? l.total_steps / seconds : 0.0},
                        {"mean_return_last_1000", tail ? last_returns / tail : 0.0}};
  envs::GridWorldConfig eval_config = env_config;
  eval_config.random_start = false;
  envs::GridWorld eval_world(eval_config);
  summary = l.tabular ? report_tabular(o, l, world, eval_world, std::move(summary), seconds)
                      : report_rule(o, l, eval_world, std::move(summary), seconds);
  folder.write_summary(summary);
  if (o.json) {
    std::cout << summary.dump() << "\n";
    return;
  }
  std::printf("run folder: %s\n", o.out.c_str());
}

void setup_grid_learn(CLI::App& root) {
  CLI::App& grid = command_group(root, "grid", "the single-agent gridworld of the thesis (§2)");
  auto o = std::make_shared<LearnOptions>();
  CLI::App* learn =
      grid.add_subcommand("learn", "learn a policy on the gridworld and write a run folder");
  learn->add_option("--algo", o->algo, learners().names_text())
      ->required()
      ->check(learners().check());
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
