// coral marl train: multi-agent learning on the two-agent gridworld of thesis §3 (and N agents),
// one run folder per seed, seeds in parallel threads, Fig 3.2's block statistics.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

#include "algos/marl/marl.h"
#include "apps/command.h"
#include "apps/grid_common.h"
#include "apps/marl_common.h"
#include "envs/multigrid/multigrid.h"
#include "policy/policy_file.h"

namespace coral::apps {
namespace {

struct MarlOptions {
  std::string algo;
  int episodes = 5000;
  int seeds = 1;
  std::uint64_t first_seed = 0;
  int agents = 2;
  int size = 30;
  std::string features;
  int threads = 0;
  std::string out, plot;
  bool json = false;
  std::optional<double> alpha, beta, actor_lr, critic_lr, gamma, epsilon_start, epsilon_end;
};

void run_marl(const MarlOptions& o) {
  if (!o.plot.empty()) check_plot_option(o.plot);
  algos::marl::MarlConfig base;
  base.method = marl_methods().at(o.algo);
  base.episodes = o.episodes;
  base.features = o.features.empty()
                      ? (o.agents == 2 && o.size == 30 ? policy::TeamFeatureSet::kBearings
                                                       : policy::TeamFeatureSet::kLocal)
                      : policy::team_feature_set_from_name(o.features);
  if (base.method == algos::marl::MarlMethod::kCentralizedQ && o.agents > 2) {
    throw CLI::ValidationError(
        "--agents", "centralized Q learns over 4^N joint actions; use hq or maac for N > 2");
  }
  if (base.features != policy::TeamFeatureSet::kLocal && o.agents != 2) {
    throw CLI::ValidationError(
        "--features", "the bearings and distances features are defined for two agents; use local");
  }
  if (o.alpha) base.alpha = *o.alpha;
  if (o.beta) base.beta = *o.beta;
  if (o.actor_lr) base.actor_lr = *o.actor_lr;
  if (o.critic_lr) base.critic_lr = *o.critic_lr;
  if (o.gamma) base.gamma = *o.gamma;
  if (o.epsilon_start) base.epsilon_start = *o.epsilon_start;
  if (o.epsilon_end) base.epsilon_end = *o.epsilon_end;
  const envs::CoverageConfig env_config = o.agents == 2 && o.size == 30
                                              ? envs::thesis_multigrid()
                                              : envs::multigrid(o.agents, o.size, o.size);

  const RunFolder folder(o.out);
  std::vector<algos::marl::MarlResult> results(
      o.seeds, algos::marl::MarlResult{
                   policy::TeamPolicy(
                       "none", policy::TeamFeatures(policy::TeamFeatureSet::kLocal, {{1, 1}}, 1, 1),
                       policy::ActionRule::kSoftmax, false),
                   {},
                   0});
  std::vector<double> seconds(o.seeds, 0.0);
  std::atomic<int> next{0};
  std::vector<std::string> errors(o.seeds);
  auto worker = [&] {
    for (int k = next++; k < o.seeds; k = next++) {
      try {
        algos::marl::MarlConfig config = base;
        config.seed = o.first_seed + static_cast<std::uint64_t>(k);
        envs::CoverageWorld world(env_config);
        const auto start = std::chrono::steady_clock::now();
        results[k] = algos::marl::train_marl(world, config);
        seconds[k] =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        write_marl_run_folder(folder.folder("seed-" + std::to_string(config.seed)), "marl train",
                              config, env_config, results[k], seconds[k]);
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    }
  };
  const int threads = std::max(
      1, std::min(o.seeds, o.threads > 0 ? o.threads
                                         : static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw core::Error(e);
  }

  std::vector<std::vector<algos::marl::MarlEpisode>> runs;
  std::uint64_t steps = 0;
  double total_seconds = 0;
  for (const auto& r : results) {
    runs.push_back(r.episodes);
    steps += r.total_steps;
  }
  for (double s : seconds) total_seconds += s;
  const auto blocks = algos::marl::block_statistics(runs, 200);
  write_blocks_csv(folder.file(RunFolder::kBlocks), blocks);
  if (!o.plot.empty()) draw_fig_3_2(o.plot, {{o.algo, blocks}}, o.agents);
  const auto& last = blocks.back();
  if (o.json) {
    std::cout << core::Json{{"algo", o.algo},
                            {"agents", o.agents},
                            {"seeds", o.seeds},
                            {"episodes", o.episodes},
                            {"features", policy::team_feature_set_name(base.features)},
                            {"steps", steps},
                            {"ns_per_step", steps ? total_seconds / steps * 1e9 : 0.0},
                            {"final_block",
                             {{"mean", last.mean},
                              {"std", last.std},
                              {"success_rate", last.success_rate}}}}
                     .dump()
              << "\n";
    return;
  }
  std::printf(
      "%s, %d agents, %d seeds × %d episodes (%s features): return per block of 200 episodes (Fig "
      "3.2)\n",
      o.algo.c_str(), o.agents, o.seeds, o.episodes,
      policy::team_feature_set_name(base.features).c_str());
  print_blocks(std::cout, blocks);
  std::printf(
      "%llu steps, %.0f ns per step (training time per seed: %.3f s on average; %d threads)\n",
      static_cast<unsigned long long>(steps), steps ? total_seconds / steps * 1e9 : 0.0,
      total_seconds / o.seeds, threads);
  std::printf("run folders: %s/seed-*, blocks: %s/blocks.csv\n", o.out.c_str(), o.out.c_str());
}

void setup_marl(CLI::App& root) {
  CLI::App& marl =
      command_group(root, "marl", "multi-agent learning on the gridworld of thesis §3");
  auto o = std::make_shared<MarlOptions>();
  CLI::App* train =
      marl.add_subcommand("train", "train cq, hq or maac over several seeds; Fig 3.2's statistics");
  train->add_option("--algo", o->algo, marl_methods().described_text())
      ->required()
      ->check(marl_methods().check());
  train->add_option("--episodes", o->episodes, "episodes per seed (default 5000)")
      ->check(CLI::PositiveNumber);
  train->add_option("--seeds", o->seeds, "number of seeds (runs), default 1")
      ->check(CLI::Range(1, 10000));
  train->add_option("--first-seed", o->first_seed,
                    "the first seed (default 0): seeds are first, first+1, ...");
  train->add_option("--agents", o->agents, "agents and goals (default 2: the thesis' task)")
      ->check(CLI::Range(1, 64));
  train->add_option("--size", o->size, "grid side (default 30)")->check(CLI::Range(4, 10000));
  train
      ->add_option(
          "--features", o->features,
          "bearings (thesis), distances (Table 3.2) or local (N agents); default bearings for the "
          "thesis' task, local otherwise")
      ->check(CLI::IsMember({"bearings", "distances", "local"}));
  train
      ->add_option("--threads", o->threads,
                   "threads for the seeds (default: all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  train->add_option("--out", o->out, "folder for the run folders and blocks.csv")->required();
  train->add_option("--plot", o->plot, "draw Fig 3.2 (.png or .svg)");
  train->add_flag("--json", o->json, "print the final block as JSON");
  train->add_option("--alpha", o->alpha, "Q methods' step size (default 0.05)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--beta", o->beta, "hysteretic decrease rate (default 0.005)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--actor-lr", o->actor_lr, "MAAC actor step size (default 0.0025)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--critic-lr", o->critic_lr, "MAAC critic step size (default 0.05)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--gamma", o->gamma, "discount (default 0.99)")->check(CLI::Range(0.0, 1.0));
  train->add_option("--epsilon-start", o->epsilon_start, "Q methods: first episode's epsilon (0.8)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--epsilon-end", o->epsilon_end, "Q methods: last episode's epsilon (0.1)")
      ->check(CLI::Range(0.0, 1.0));
  train->callback([o] { run_marl(*o); });
}

}  // namespace

CORAL_REGISTER_COMMAND("marl train", setup_marl);

}  // namespace coral::apps
