// coral mpe: MPE's cooperative navigation, simple_spread_v3 (envs/mpe).
//   coral mpe replay FILE.json --out OUT.json   plays a reference episode (envs/mpe/reference.h:
//     params, initial_state, steps[].actions, the format of data/mpe/) from its initial state and
//     writes the same structure with coral's numbers (shortest round-trip text);
//   coral mpe play --agents N --policy random|noop [--episodes K] [--seed S] [--json]   the mean
//     per-agent return and the share of landmarks occupied at the end (envs/mpe/play.h).

#include <cstdio>

#include "apps/command.h"
#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
#include "envs/mpe/play.h"
#include "envs/mpe/reference.h"

namespace coral::apps {
namespace {

struct ReplayArgs {
  std::string file, out;
};

void run_replay(const ReplayArgs& a) {
  const core::Json reference = core::read_json_file(a.file);
  const core::Json result = envs::mpe::replay_reference(reference, a.file);
  core::write_json_file(a.out, result);
  std::printf("replayed %zu steps of %s: %s\n", result["steps"].size(), a.file.c_str(),
              a.out.c_str());
}

struct PlayArgs {
  int agents = 3;
  std::string policy = "random";
  int episodes = 1000;
  std::uint64_t seed = 0;
  bool json = false;
};

void run_play(const PlayArgs& a) {
  envs::mpe::SpreadConfig config;
  config.agents = a.agents;
  core::Rng rng(a.seed ^ 0x9e3779b97f4a7c15ULL);  // the actions' own stream
  envs::mpe::DiscretePolicy policy;
  if (a.policy == "random") {
    policy = [&rng](const envs::mpe::SimpleSpread&, std::span<int> actions) {
      for (int& action : actions) action = rng.uniform_int(0, 4);
    };
  } else {
    policy = [](const envs::mpe::SimpleSpread&, std::span<int> actions) {
      for (int& action : actions) action = 0;
    };
  }
  const auto result = envs::mpe::play(config, policy, a.episodes, a.seed);
  if (a.json) {
    core::Json line = {{"agents", a.agents},
                       {"policy", a.policy},
                       {"episodes", result.episodes},
                       {"seed", a.seed},
                       {"mean_return", result.mean_return},
                       {"occupied", result.occupied}};
    std::printf("%s\n", line.dump().c_str());
  } else {
    std::printf(
        "simple_spread, %d agents, policy %s, %d episodes: mean per-agent return %.2f, "
        "landmarks occupied at the end %.1f %%\n",
        a.agents, a.policy.c_str(), result.episodes, result.mean_return, 100 * result.occupied);
  }
}

void setup_mpe(CLI::App& root) {
  CLI::App& mpe = command_group(root, "mpe", "MPE's cooperative navigation, simple_spread_v3");
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* replay = mpe.add_subcommand(
      "replay", "play a reference episode from its initial state and write coral's numbers");
  replay->add_option("file", a->file, "the reference episode (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  replay->add_option("--out", a->out, "where to write the replay (JSON)")->required();
  replay->callback([a] { run_replay(*a); });

  auto p = std::make_shared<PlayArgs>();
  CLI::App* play = mpe.add_subcommand(
      "play", "episodes with a fixed policy: mean per-agent return, landmarks occupied");
  play->add_option("--agents", p->agents, "agents (and landmarks), default 3")
      ->check(CLI::Range(1, 1000));
  play->add_option("--policy", p->policy, "random (uniform actions) or noop")
      ->check(CLI::IsMember({"random", "noop"}));
  play->add_option("--episodes", p->episodes, "episodes, default 1000")
      ->check(CLI::Range(1, 100000000));
  play->add_option("--seed", p->seed, "seed of the resets and the random actions, default 0");
  play->add_flag("--json", p->json, "print one JSON line");
  play->callback([p] { run_play(*p); });
}

CORAL_REGISTER_COMMAND("mpe", setup_mpe);

}  // namespace
}  // namespace coral::apps
