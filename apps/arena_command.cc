// coral arena train|eval|import-table: the benchmark arena of thesis §5.1 (SPEC §4).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "algos/marl/marl.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "apps/marl_common.h"
#include "envs/arena/arena.h"
#include "policy/policy_file.h"
#include "policy/team_policy_file.h"

namespace coral::apps {
namespace {

struct TrainOptions {
  std::string task, algo = "maac", out;
  int robots = 2, episodes = 5000;
  std::uint64_t seed = 0;
  bool json = false;
};

void run_train(const TrainOptions& o) {
  const auto training = train_arena_team(o.task, o.robots, marl_methods().at(o.algo), o.episodes,
                                         o.seed, RunFolder(o.out));
  const auto& result = training.result;
  const auto& eval = training.evaluation;
  const double seconds = training.seconds;
  const auto blocks = algos::marl::block_statistics({result.episodes}, 200);
  if (o.json) {
    std::cout << core::Json{{"task", o.task},
                            {"robots", o.robots},
                            {"algo", o.algo},
                            {"episodes", o.episodes},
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
              o.robots, o.algo.c_str(), o.episodes,
              static_cast<unsigned long long>(result.total_steps), seconds);
  print_blocks(std::cout, blocks);
  std::printf(
      "200 random starts with the learned policy: success %.1f %%, collision %.1f %%, timeout %.1f "
      "%%, "
      "mean steps %.1f\npolicy: %s/policy.json\n",
      100 * eval.success_rate, 100 * eval.collision_rate, 100 * eval.timeout_rate, eval.mean_steps,
      o.out.c_str());
}

struct EvalOptions {
  std::string policy;
  int episodes = 200;
  std::uint64_t seed = 0;
  bool greedy = false, json = false;
};

void run_eval(const EvalOptions& o) {
  const auto document = policy::read_policy_file(o.policy);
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
  train->add_option("--task", t->task, "landmarks or stations")
      ->required()
      ->check(CLI::IsMember({"landmarks", "stations"}));
  train->add_option("--robots", t->robots, "robots (default 2, the thesis')")
      ->check(CLI::Range(1, 16));
  train->add_option("--algo", t->algo, "maac (default), hq or cq")->check(marl_methods().check());
  train->add_option("--episodes", t->episodes, "training episodes (default 5000)")
      ->check(CLI::PositiveNumber);
  train->add_option("--seed", t->seed, "seed (default 0)");
  train->add_option("--out", t->out, "run folder")->required();
  train->add_flag("--json", t->json, "print the result as JSON");
  train->callback([t] { run_train(*t); });

  auto e = std::make_shared<EvalOptions>();
  CLI::App* eval = arena.add_subcommand("eval", "run a policy file from random starts");
  eval->add_option("--policy", e->policy, "policy file")->required();
  eval->add_option("--episodes", e->episodes, "episodes (default 200)")->check(CLI::PositiveNumber);
  eval->add_option("--seed", e->seed, "seed (default 0)");
  eval->add_flag("--greedy", e->greedy, "take the most preferred action instead of sampling");
  eval->add_flag("--json", e->json, "print the result as JSON");
  eval->callback([e] { run_eval(*e); });

  auto i = std::make_shared<ImportOptions>();
  CLI::App* import =
      arena.add_subcommand("import-table", "turn the thesis' Table 5.1 into a policy file");
  import->add_option("csv", i->csv, "the table (shared/data/table5_1.csv)")->required();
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
