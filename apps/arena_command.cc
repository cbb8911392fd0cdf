// coral arena train|eval|import-table: the benchmark arena of thesis §5.1 (SPEC §4).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "algos/marl/fleet_ppo.h"
#include "algos/marl/marl.h"
#include "algos/marl/presets.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "apps/marl_common.h"
#include "envs/arena/arena.h"
#include "policy/policy_file.h"
#include "policy/shared_actor_file.h"
#include "policy/team_policy_file.h"

namespace coral::apps {
namespace {

constexpr const char* kFleetEnvName = "fleet_arena";

bool fleet_task(const std::string& task) { return task == "any" || task == "assigned"; }

/// What `coral arena train` was told. For the fleet's tasks, a setting left unset is the
/// preset's (algos/marl/presets.h).
struct TrainOptions {
  std::string task, algo, out, preset = "coral";
  std::optional<std::string> curriculum;
  int threads = 1, neighbours = 4, side = 400;
  std::optional<int> robots, max_steps, episodes;
  std::optional<double> goal_scale;
  std::optional<long long> steps;
  double shaping_scale = 1, collision_reward = -1000;
  std::uint64_t seed = 0;
  bool json = false;
  std::optional<bool> shaping, shield, free_goals;
};

/// "2,4,8" → {2, 4, 8}; names the option and the entry that is not a team size.
std::vector<int> parse_curriculum(const std::string& text) {
  std::vector<int> sizes;
  if (text == "none") return sizes;
  std::stringstream in(text);
  std::string field;
  while (std::getline(in, field, ',')) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(field, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != field.size() || n < 1)
      throw CLI::ValidationError("--curriculum",
                                 "\"" + field + "\" is not a team size (a list like 2,4,8)");
    sizes.push_back(n);
  }
  return sizes;
}

// coral arena train --task any|assigned --algo mappo|ippo: algos/marl/fleet_ppo.h.
void run_fleet_train(const TrainOptions& o) {
  if (o.episodes)
    throw CLI::ValidationError("--episodes", "the fleet tasks train for --steps (robot-steps)");
  const auto task = envs::fleet::task_from_name(o.task);
  algos::marl::FleetPpoConfig config =
      algos::marl::fleet_ppo_preset(o.preset, task, o.robots.value_or(0));
  config.variant = algos::marl::ppo_variant_from_name(o.algo.empty() ? "mappo" : o.algo);
  config.env.side = o.side;
  config.env.neighbours = o.neighbours;
  config.env.goal_scale = o.goal_scale.value_or(config.env.goal_scale);
  config.env.max_steps = o.max_steps.value_or(config.env.max_steps);
  config.env.shaping = o.shaping.value_or(config.env.shaping);
  config.env.shield = o.shield.value_or(config.env.shield);
  if (o.free_goals.value_or(false) && task != envs::fleet::Task::kAny)
    throw CLI::ValidationError("--free-goals", "only for --task any (coverage)");
  config.env.free_goals = o.free_goals.value_or(config.env.free_goals);
  config.env.shaping_scale = o.shaping_scale;
  config.env.collision_reward = o.collision_reward;
  if (o.curriculum) config.curriculum = parse_curriculum(*o.curriculum);
  config.robot_steps = o.steps.value_or(config.robot_steps);
  config.threads = o.threads;
  config.seed = o.seed;
  config.validate();
  const RunFolder folder(o.out);
  // The policy runs on the thesis' rewards whatever the training's shaping and collision
  // penalty: the file's env is the task as evaluated.
  envs::fleet::FleetConfig evaluated = config.env;
  evaluated.shaping = false;
  evaluated.shaping_scale = 1;
  evaluated.collision_reward = envs::fleet::FleetConfig{}.collision_reward;
  folder.write_config("coral arena train", config.to_json(), kFleetEnvName, evaluated.to_json());
  std::string csv =
      "update,robots,env_steps,robot_steps,episodes,success_rate,collision_rate,mean_steps,"
      "mean_return,entropy\n";
  const auto result =
      algos::marl::train_fleet_ppo(config, [&](const algos::marl::FleetPpoUpdate& u) {
        char row[256];
        std::snprintf(row, sizeof row, "%d,%d,%lld,%lld,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                      u.update, u.robots, u.env_steps, u.robot_steps, u.episodes, u.success_rate,
                      u.collision_rate, u.mean_steps, u.mean_return, u.entropy);
        csv += row;
        if (u.update % 50 == 0) folder.write_metrics(csv);
        if (!o.json && (u.update % 10 == 0 || u.update == 1)) {
          std::printf(
              "update %d, N = %d, %lld robot-steps: %d episodes, success %.1f %%, collision "
              "%.1f %%, mean steps %.1f, %.0f s\n",
              u.update, u.robots, u.robot_steps, u.episodes, 100 * u.success_rate,
              100 * u.collision_rate, u.mean_steps, u.seconds);
          std::fflush(stdout);
        }
      });
  folder.write_metrics(csv);
  policy::PolicyDocument document;
  document.kind = policy::kSharedActorKind;
  document.env_name = kFleetEnvName;
  document.env_config = evaluated.to_json();
  document.learner_config = config.to_json();
  document.learner_config.erase("threads");  // not part of what was learned
  document.body = result.actor.to_json();
  const auto policy_path = folder.write_policy(document);
  const auto eval = algos::marl::evaluate_fleet(result.actor, evaluated, 200, o.seed + 1);
  const auto& last = result.updates.back();
  const core::Json summary = {{"updates", last.update},
                              {"env_steps", last.env_steps},
                              {"robot_steps", last.robot_steps},
                              {"seconds", last.seconds},
                              {"rollout_seconds", last.rollout_seconds},
                              {"update_seconds", last.update_seconds},
                              {"evaluation", eval.to_json()}};
  folder.write_summary(summary);
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
    return;
  }
  std::printf(
      "200 episodes (N = %d, sampling the softmax): success %.1f %%, collision %.1f %%, timeout "
      "%.1f %%, mean "
      "steps %.1f\npolicy: %s\n",
      config.env.robots, 100 * eval.success_rate, 100 * eval.collision_rate,
      100 * eval.timeout_rate, eval.mean_steps, policy_path.string().c_str());
}

void run_train(const TrainOptions& o) {
  const bool fleet = fleet_task(o.task), ppo = o.algo == "mappo" || o.algo == "ippo";
  if (!o.algo.empty() && fleet != ppo)
    throw CLI::ValidationError("--algo", fleet ? "the fleet tasks (any, assigned) train with "
                                                 "mappo or ippo"
                                               : "the thesis' tasks (landmarks, stations) train "
                                                 "with maac, hq or cq");
  if (fleet) return run_fleet_train(o);
  const int robots = o.robots.value_or(2);
  if (robots > 16) throw CLI::ValidationError("--robots", "the thesis' tasks take 1 to 16 robots");
  if (o.steps || o.curriculum || o.shaping || o.shield || o.free_goals || o.goal_scale ||
      o.max_steps)
    throw CLI::ValidationError(
        "--steps/--curriculum/--shaping/--shield/--free-goals/--goal-scale/--max-steps",
        "only for --task any|assigned (the thesis' tasks are the thesis' whatever --preset)");
  const std::string algo = o.algo.empty() ? "maac" : o.algo;
  const int episodes = o.episodes.value_or(5000);
  const auto training =
      train_arena_team(o.task, robots, marl_methods().at(algo), episodes, o.seed, RunFolder(o.out));
  const auto& result = training.result;
  const auto& eval = training.evaluation;
  const double seconds = training.seconds;
  const auto blocks = algos::marl::block_statistics({result.episodes}, 200);
  if (o.json) {
    std::cout << core::Json{{"task", o.task},
                            {"robots", robots},
                            {"algo", algo},
                            {"episodes", episodes},
                            {"wall_seconds", seconds},
                            {"steps", result.total_steps},
                            {"evaluation",
                             {{"episodes", eval.episodes},
                              {"success_rate", eval.success_rate},
                              {"collision_rate", eval.collision_rate},
                              {"timeout_rate", eval.timeout_rate},
                              {"mean_steps", eval.mean_steps}}}}
                     .dump()
              << "\n";
    return;
  }
  std::printf("arena, task %s, %d robots, %s: %d episodes, %llu steps in %.2f s\n", o.task.c_str(),
              robots, algo.c_str(), episodes, static_cast<unsigned long long>(result.total_steps),
              seconds);
  print_blocks(std::cout, blocks);
  std::printf(
      "200 random starts with the learned policy: success %.1f %%, collision %.1f %%, timeout %.1f "
      "%%, "
      "mean steps %.1f\npolicy: %s/policy.json\n",
      100 * eval.success_rate, 100 * eval.collision_rate, 100 * eval.timeout_rate, eval.mean_steps,
      o.out.c_str());
}

struct EvalOptions {
  std::string policy, task, shield;
  int episodes = 200, robots = 0, max_steps = 0, escape_after = 0;
  std::uint64_t seed = 0;
  bool greedy = false, json = false;
};

// A shared actor of the fleet tasks, on any team size.
void run_fleet_eval(const EvalOptions& o, const policy::PolicyDocument& document) {
  auto env = envs::fleet::FleetConfig::from_json(document.env_config, o.policy);
  if (!o.task.empty() && envs::fleet::task_from_name(o.task) != env.task)
    throw CLI::ValidationError(
        "--task", o.policy + " was trained for --task " + envs::fleet::task_name(env.task));
  if (o.robots > 0) env.robots = o.robots;
  if (o.max_steps > 0) env.max_steps = o.max_steps;
  if (!o.shield.empty()) env.shield = o.shield == "on";
  env.validate();
  const auto actor = policy::read_shared_actor(document);
  if (o.escape_after > 0 && env.task != envs::fleet::Task::kAssigned && !env.free_goals)
    throw CLI::ValidationError("--escape-after",
                               "the detour needs each robot's goal (task assigned, or task any "
                               "trained with --free-goals)");
  algos::marl::FleetRecovery recovery;
  recovery.escape_after = o.escape_after;
  const auto e = algos::marl::evaluate_fleet(actor, env, o.episodes, o.seed, o.greedy, recovery);
  if (o.json) {
    auto out = e.to_json();
    out["robots"] = env.robots;
    out["escape_after"] = o.escape_after;
    out["task"] = envs::fleet::task_name(env.task);
    out["shield"] = env.shield;
    std::cout << out.dump() << "\n";
    return;
  }
  std::printf(
      "fleet arena, task %s, %d robots, %d episodes (%s): success %.1f %%, collision %.1f %%, "
      "timeout %.1f %%, mean steps %.1f\n",
      envs::fleet::task_name(env.task).c_str(), env.robots, e.episodes,
      o.greedy ? "greedy" : "sampling the softmax", 100 * e.success_rate, 100 * e.collision_rate,
      100 * e.timeout_rate, e.mean_steps);
}

void run_eval(const EvalOptions& o) {
  const auto document = policy::read_policy_file(o.policy);
  if (document.env_name == kFleetEnvName) return run_fleet_eval(o, document);
  if (o.robots > 0 || !o.task.empty() || o.max_steps > 0 || !o.shield.empty() || o.escape_after > 0)
    throw CLI::ValidationError("--robots/--task/--max-steps/--shield/--escape-after",
                               "only for fleet policies (coral arena train --task any|assigned)");
  policy::require_team_policy(document);  // before its arena: a gridworld's is no arena
  const auto env = envs::CoverageConfig::from_json(document.env_config);
  const auto team = policy::team_policy_from_document(document, env.num_agents);
  envs::CoverageWorld world(env);
  const auto e = algos::marl::evaluate_team(world, team, o.episodes, o.seed, o.greedy);
  const core::Json out = {{"episodes", e.episodes},
                          {"success_rate", e.success_rate},
                          {"collision_rate", e.collision_rate},
                          {"timeout_rate", e.timeout_rate},
                          {"mean_steps", e.mean_steps}};
  if (o.json) {
    std::cout << out.dump() << "\n";
  } else {
    std::printf(
        "%s, %d episodes from random starts (%s): success %.1f %%, collision %.1f %%, timeout %.1f "
        "%%, "
        "mean steps %.1f\n",
        env.name.c_str(), e.episodes, o.greedy ? "greedy" : "sampling the softmax",
        100 * e.success_rate, 100 * e.collision_rate, 100 * e.timeout_rate, e.mean_steps);
  }
}

struct ImportOptions {
  std::string csv, task, out;
};

/// Table 5.1 (SPEC §4): 41 rows, columns land_agent1, land_agent2, station_agent1,
/// station_agent2; each column a robot's actor weights [bias, block(+x)×10, …, block(−y)×10].
void run_import(const ImportOptions& o) {
  std::ifstream in(o.csv);
  if (!in) throw core::Error("cannot open " + o.csv);
  std::string header;
  std::getline(in, header);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  const std::string expected = "land_agent1,land_agent2,station_agent1,station_agent2";
  if (header != expected)
    throw core::Error(o.csv + ": the header is \"" + header + "\", expected \"" + expected + "\"");
  std::vector<std::vector<double>> columns(4);
  std::string line;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream fields(line);
    std::string field;
    for (int c = 0; c < 4; ++c) {
      if (!std::getline(fields, field, ','))
        throw core::Error(o.csv + ":" + std::to_string(number) + ": expected 4 numbers");
      try {
        std::size_t used = 0;
        columns[c].push_back(std::stod(field, &used));
        if (used != field.size()) throw std::invalid_argument(field);
      } catch (const std::exception&) {
        throw core::Error(o.csv + ":" + std::to_string(number) + ": \"" + field +
                          "\" is not a number");
      }
    }
  }
  for (const auto& column : columns) {
    if (column.size() != 41) {
      throw core::Error(o.csv + ": " + std::to_string(column.size()) +
                        " rows of weights, expected 41 (1 + 4 actions × 10 features)");
    }
  }
  const auto env = envs::arena_for(envs::arena_task_from_name(o.task), 2);
  envs::CoverageWorld world(env);
  algos::marl::MarlConfig config;
  config.features = policy::TeamFeatureSet::kBearings;
  policy::TeamPolicy team("table5.1", algos::marl::make_team_features(world, config),
                          policy::ActionRule::kSoftmax, false);
  const int first = o.task == "landmarks" ? 0 : 2;
  team.weights()[0].set_weights(columns[first]);
  team.weights()[1].set_weights(columns[first + 1]);
  policy::PolicyDocument document;
  document.kind = policy::kTeamLinearKind;
  document.env_name = env.name;
  document.env_config = env.to_json();
  document.learner_config = {{"source", "thesis Table 5.1"}, {"file", o.csv}, {"task", o.task}};
  document.body = team.to_json();
  policy::write_policy_file(o.out, document);
  std::printf("Table 5.1 (%s) written to %s\n", o.task.c_str(), o.out.c_str());
}

void setup_arena(CLI::App& root) {
  CLI::App& arena = command_group(
      root, "arena", "the benchmark arena of thesis §5.1 (two Spheros, landmarks and stations)");
  auto t = std::make_shared<TrainOptions>();
  CLI::App* train = arena.add_subcommand("train", "learn a task's policy in the simulated arena");
  train
      ->add_option("--task", t->task,
                   "landmarks or stations (the thesis'), any or assigned (the fleet's: goals drawn "
                   "per episode)")
      ->required()
      ->check(CLI::IsMember({"landmarks", "stations", "any", "assigned"}));
  train
      ->add_option("--robots", t->robots,
                   "robots: the thesis' tasks 1 to 16 (default 2); the fleet's up to 256 (default "
                   "16 for assigned, 8 for any; --preset thesis 2)")
      ->check(CLI::Range(1, 256));
  train
      ->add_option("--algo", t->algo,
                   "maac (default), hq or cq for the thesis' tasks; mappo (default) or ippo for "
                   "the fleet's")
      ->check(CLI::IsMember({"maac", "hq", "cq", "mappo", "ippo"}));
  train
      ->add_option("--preset", t->preset,
                   "fleet: the settings to start from: coral (default; the README's recipes) or "
                   "thesis (the thesis' rewards and moves); the options below override them "
                   "(algos/marl/presets.h)")
      ->check(CLI::IsMember({"coral", "thesis"}));
  train->add_option("--episodes", t->episodes, "training episodes (default 5000)")
      ->check(CLI::PositiveNumber);
  train
      ->add_option("--steps", t->steps,
                   "fleet: robot-steps in all (coral: 1.5 M per robot for assigned, 4 M for any; "
                   "thesis 4 M)")
      ->check(CLI::PositiveNumber);
  train->add_option("--curriculum", t->curriculum,
                    "fleet: team sizes trained before --robots, e.g. 2,4 (equal shares of "
                    "--steps), or none (coral: 4, 8, … below --robots; thesis none)");
  add_preset_flag(*train, "shaping", t->shaping,
                  "fleet: potential-based shaping toward the goals while training (coral on, "
                  "thesis off)");
  add_preset_flag(*train, "shield", t->shield,
                  "fleet: a move that could touch another robot is not made (no collisions); "
                  "the policy file keeps it, so eval runs it too (coral on, thesis off)");
  add_preset_flag(*train, "free-goals", t->free_goals,
                  "fleet, task any: goals another robot holds are left out of the k nearest a "
                  "robot sees; the policy file keeps it (coral on for any, thesis off)");
  train
      ->add_option("--shaping-scale", t->shaping_scale,
                   "fleet: the shaping potential's scale (default 1: a move toward the goal "
                   "earns a step's cost)")
      ->check(CLI::PositiveNumber);
  train->add_option("--collision-reward", t->collision_reward,
                    "fleet: a collider's reward while training (default −1000, the thesis')");
  train
      ->add_option("--goal-scale", t->goal_scale,
                   "fleet: also see each goal within this many units, clipped (coral 8, thesis 0: "
                   "off)")
      ->check(CLI::NonNegativeNumber);
  train->add_option("--neighbours", t->neighbours, "fleet: k nearest goals/robots seen (default 4)")
      ->check(CLI::Range(1, 64));
  train
      ->add_option("--max-steps", t->max_steps,
                   "fleet: steps before a timeout (coral 500, thesis 3000)")
      ->check(CLI::PositiveNumber);
  train->add_option("--side", t->side, "fleet: the arena's side (default 400)")
      ->check(CLI::Range(10, 100000));
  train->add_option("--threads", t->threads, "fleet: threads of the update (default 1)")
      ->check(CLI::Range(1, 256));
  train->add_option("--seed", t->seed, "seed (default 0)");
  train->add_option("--out", t->out, "run folder")->required();
  train->add_flag("--json", t->json, "print the result as JSON");
  train->callback([t] { run_train(*t); });

  auto e = std::make_shared<EvalOptions>();
  CLI::App* eval = arena.add_subcommand("eval", "run a policy file from random starts");
  eval->add_option("--policy", e->policy, "policy file")->required();
  eval->add_option("--episodes", e->episodes, "episodes (default 200)")->check(CLI::PositiveNumber);
  eval->add_option("--seed", e->seed, "seed (default 0)");
  eval->add_option("--robots", e->robots, "fleet policies: team size (default the training's)")
      ->check(CLI::Range(1, 256));
  eval->add_option("--task", e->task, "fleet policies: any or assigned (must be the policy's)")
      ->check(CLI::IsMember({"any", "assigned"}));
  eval->add_option("--max-steps", e->max_steps, "fleet policies: steps before a timeout")
      ->check(CLI::PositiveNumber);
  eval->add_option("--shield", e->shield, "fleet policies: on or off (default the training's)")
      ->check(CLI::IsMember({"on", "off"}));
  eval->add_option("--escape-after", e->escape_after,
                   "fleet, task assigned (or any with free goals): a robot standing off its goal "
                   "this many steps follows a detour around the others, as on the platform "
                   "(default 0: the policy alone)")
      ->check(CLI::Range(0, 100000));
  eval->add_flag("--greedy", e->greedy, "take the most preferred action instead of sampling");
  eval->add_flag("--json", e->json, "print the result as JSON");
  eval->callback([e] { run_eval(*e); });

  auto i = std::make_shared<ImportOptions>();
  CLI::App* import =
      arena.add_subcommand("import-table", "turn the thesis' Table 5.1 into a policy file");
  import->add_option("csv", i->csv, "the table (data/table5_1.csv in the repository)")->required();
  import->add_option("--task", i->task, "landmarks or stations")
      ->required()
      ->check(CLI::IsMember({"landmarks", "stations"}));
  import->add_option("--out", i->out, "policy file to write")->required();
  import->callback([i] { run_import(*i);
});
}  // namespace

}  // namespace coral::apps

CORAL_REGISTER_COMMAND("arena", setup_arena);

}  // namespace coral::apps
