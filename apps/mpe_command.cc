// coral mpe: MPE2's particle environments, every scenario (envs/mpe; --scenario NAME and
// --option key=value choose one and its options, apps/mpe_scenes.h; simple_spread_v3 by default).
//   coral mpe replay FILE.json --out OUT.json   plays a reference episode (envs/mpe/reference.h:
//     params, initial_state, steps[].actions, the format of data/mpe/) from its initial state and
//     writes the same structure with coral's numbers (shortest round-trip text);
//   coral mpe play [--scenario NAME --option K=V…] --policy random|noop|assignment|FILE
//     [--episodes K] [--seed S] [--json] [--png F --gif F]   simple_spread: the mean per-agent
//     return, the share of landmarks occupied at the end, the collisions per agent and the final
//     distances (envs/mpe/play.h; assignment is envs/mpe/assignment_baseline.h); another
//     scenario: each role's mean return per agent and the episodes' length;
//   coral mpe bench [--scenario NAME --option K=V…] [--envs E] [--steps S] [--threads T] [--json]
//     steps per second of a batch of E environments on T threads (envs/mpe/speed.h);
//   coral mpe train / eval   MAPPO / IPPO on simple_spread_v3 (algos/marl/mappo.h).

#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "algos/marl/mappo.h"
#include "algos/marl/presets.h"
#include "apps/command.h"
#include "apps/mpe_scenes.h"
#include "apps/mpe_train.h"
#include "apps/run_folder.h"
#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
#include "envs/mpe/assignment_baseline.h"
#include "envs/mpe/play.h"
#include "envs/mpe/reference.h"
#include "envs/mpe/scripted.h"
#include "envs/mpe/simple_spread.h"
#include "envs/mpe/speed.h"
#include "policy/policy_file.h"
#include "policy/shared_actor_file.h"
#include "viz/figure.h"
#include "viz/particles.h"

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
  ScenarioArgs scenario;
  std::optional<int> agents;
  std::vector<std::string> policies = {"random"};  ///< --policy's entries
  /// The entries joined by commas (what the output names).
  std::string policy() const {
    std::string out;
    for (const auto& p : policies) out += (out.empty() ? "" : ",") + p;
    return out;
  }
  int episodes = 1000;
  std::uint64_t seed = 0;
  bool json = false;
  std::string gif, png;    // the first episode drawn
  bool file_only = false;  // eval: --policy is a file even when it is named like a built-in
};

// The first episode of a play as viz draws it.
viz::ParticleEpisode episode_picture(const envs::mpe::EpisodeTrace& trace, const PlayArgs& a,
                                     int agents) {
  viz::ParticleEpisode picture;
  picture.title = "simple_spread, N = " + std::to_string(agents) + ", policy " +
                  std::filesystem::path(a.policy()).filename().string() + ", seed " +
                  std::to_string(a.seed);
  for (const auto& frame : trace.agents) {
    std::vector<viz::ParticleEpisode::Point> points;
    for (const auto& p : frame) points.emplace_back(p.x, p.y);
    picture.frames.push_back(std::move(points));
  }
  for (const auto& l : trace.landmarks) picture.landmarks.emplace_back(l.x, l.y);
  const int steps = static_cast<int>(trace.agents.size()) - 1;
  for (int t = 0; t <= steps; ++t) {
    char caption[96];
    std::snprintf(caption, sizeof caption, "t = %d / %d   return %.2f", t, steps,
                  trace.returns[static_cast<std::size_t>(t)]);
    picture.captions.emplace_back(caption);
  }
  char caption[96];
  std::snprintf(caption, sizeof caption, "mean per-agent return %.2f over %d steps",
                trace.returns.back(), steps);
  picture.caption = caption;
  return picture;
}

// Every agent runs the shared actor on its own observation (decentralized execution).
envs::mpe::DiscretePolicy file_policy(const std::string& path,
                                      const envs::mpe::SpreadConfig& config, core::Rng& rng) {
  const auto document = policy::read_policy_file(path);
  auto actor = std::make_shared<policy::SharedActorPolicy>(policy::read_shared_actor(document));
  if (!document.env_name.empty() && document.env_name != "simple_spread_v3")
    throw core::Error(path + ": env.name is \"" + document.env_name + "\", not simple_spread_v3");
  if (actor->is_continuous())
    throw core::Error(path + ": a continuous policy (action_rule deterministic)",
                      "play it with --option continuous_actions=true");
  if (actor->observation_size() != 6 * config.agents || actor->num_actions() != 5)
    throw core::Error(path + ": policy.observation_size is " +
                          std::to_string(actor->observation_size()) + " and num_actions " +
                          std::to_string(actor->num_actions()) + "; simple_spread with " +
                          std::to_string(config.agents) + " agents observes " +
                          std::to_string(6 * config.agents) + " numbers and has 5 actions",
                      "play with the --agents the policy was trained for");
  const auto size = static_cast<std::size_t>(6 * config.agents);
  auto obs = std::make_shared<std::vector<float>>(size * static_cast<std::size_t>(config.agents));
  return [actor, obs, size, &rng](const envs::mpe::Env& env, std::span<int> actions) {
    env.observe_all(*obs);  // every agent's at once, then each acts on its own
    for (std::size_t i = 0; i < actions.size(); ++i)
      actions[i] = actor->act(std::span<const float>(*obs).subspan(i * size, size), rng);
  };
}

void run_spread_play(const PlayArgs& a, const envs::mpe::SpreadConfig& config) {
  core::Rng rng(a.seed ^ 0x9e3779b97f4a7c15ULL);  // the actions' own stream
  envs::mpe::DiscretePolicy policy;
  if (a.file_only) {
    policy = file_policy(a.policy(), config, rng);
  } else if (a.policy() == "random") {
    policy = [&rng](const envs::mpe::Env&, std::span<int> actions) {
      for (int& action : actions) action = rng.uniform_int(0, 4);
    };
  } else if (a.policy() == "noop") {
    policy = [](const envs::mpe::Env&, std::span<int> actions) {
      for (int& action : actions) action = 0;
    };
  } else if (a.policy() == "assignment" || a.policy() == "scripted") {  // simple_spread's scripted
    policy = envs::mpe::AssignmentBaseline();
  } else {
    policy = file_policy(a.policy(), config, rng);
  }
  const bool draw = !a.gif.empty() || !a.png.empty();
  envs::mpe::EpisodeTrace trace;
  const auto result = envs::mpe::play(config, policy, a.episodes, a.seed, draw ? &trace : nullptr);
  if (draw) {
    const auto picture = episode_picture(trace, a, config.agents);
    for (const auto& path : {a.gif, a.png})
      if (!path.empty()) viz::render_episode(path, picture);
  }
  if (a.json) {
    core::Json line = {
        {"agents", config.agents},           {"policy", a.policy()},
        {"episodes", result.episodes},       {"seed", a.seed},
        {"mean_return", result.mean_return}, {"occupied", result.occupied},
        {"collisions", result.collisions},   {"final_distance", result.final_distance}};
    std::printf("%s\n", line.dump().c_str());
  } else {
    std::printf(
        "simple_spread, %d agents, policy %s, %d episodes: mean per-agent return %.2f, "
        "landmarks occupied at the end %.1f %% (closest agent %.3f away), collisions per agent "
        "%.2f\n",
        config.agents, a.policy().c_str(), result.episodes, result.mean_return,
        100 * result.occupied, result.final_distance, result.collisions);
  }
}

// random, noop, scripted (every agent) or scripted:ROLE+ROLE (those roles, the others random).
envs::mpe::DiscretePolicy scene_policy(const PlayArgs& a, const envs::mpe::Scenario& scenario,
                                       core::Rng& rng) {
  if (a.file_only || names_group_policies(a.policies) ||
      std::filesystem::is_regular_file(a.policy()))
    return group_policy(scenario, a.policies, rng);
  try {
    if (a.policy() == "random") return envs::mpe::random_policy(rng);
    if (a.policy() == "noop") return envs::mpe::noop_policy();
    if (a.policy() == "scripted") return envs::mpe::scripted_policy(scenario);
    if (a.policy().starts_with("scripted:")) {
      std::set<std::string> roles;
      std::stringstream list(a.policy().substr(9));
      for (std::string r; std::getline(list, r, '+');) roles.insert(r);
      return envs::mpe::team_policy(scenario, roles, rng);
    }
  } catch (const core::Error& e) {
    throw CLI::ValidationError(std::string("--policy: ") + e.what());
  }
  throw CLI::ValidationError("--policy " + a.policy() + " plays simple_spread_v3; " +
                             scenario.name() + " plays random, noop, scripted or scripted:ROLE");
}

// A scenario with continuous_actions: a continuous policy file (or files), random (uniform
// numbers), or any discrete choice of scene_policy played as its one-hot continuous actions.
envs::mpe::ContinuousPolicy continuous_scene_policy(const PlayArgs& a,
                                                    const envs::mpe::Scenario& scenario,
                                                    core::Rng& rng) {
  if (a.file_only || names_group_policies(a.policies) ||
      std::filesystem::is_regular_file(a.policy()))
    return group_continuous_policy(scenario, a.policies, rng);
  if (a.policy() == "random") return envs::mpe::random_continuous_policy(rng);
  return envs::mpe::one_hot_policy(scenario, scene_policy(a, scenario, rng));
}

// Any other scenario: each role's mean return per agent, the episodes' length.
void run_scene_play(const PlayArgs& a, std::shared_ptr<const envs::mpe::Scenario> scenario) {
  core::Rng rng(a.seed ^ 0x9e3779b97f4a7c15ULL);  // the actions' own stream
  const bool draw = !a.gif.empty() || !a.png.empty();
  envs::mpe::SceneTrace trace;
  const auto result =
      scenario->continuous_actions()
          ? envs::mpe::play_scenario(scenario, continuous_scene_policy(a, *scenario, rng),
                                     a.episodes, a.seed, draw ? &trace : nullptr)
          : envs::mpe::play_scenario(scenario, scene_policy(a, *scenario, rng), a.episodes, a.seed,
                                     draw ? &trace : nullptr);

  if (draw) {
    const auto picture = scene_picture(
        trace, *scenario,
        scenario->name() + ", policy " + a.policy() + ", seed " + std::to_string(a.seed));
    for (const auto& path : {a.gif, a.png})
      if (!path.empty()) viz::render_episode(path, picture);
  }
  core::Json returns = core::Json::object();
  std::string text;
  for (const auto& [name, value] : envs::mpe::returns_per_role(*scenario, result)) {
    returns[name] = value;
    char part[96];
    std::snprintf(part, sizeof part, "%s%s %.3f", text.empty() ? "" : ", ", name.c_str(), value);
    text += part;
  }
  if (a.json) {
    const core::Json line = {{"scenario", scenario->name()}, {"policy", a.policy()},
                             {"episodes", result.episodes},  {"seed", a.seed},
                             {"returns", returns},           {"episode_steps", result.steps}};
    std::printf("%s\n", line.dump().c_str());
  } else {
    std::printf("%s, policy %s, %d episodes of %.1f steps: mean return per agent: %s\n",
                scenario->name().c_str(), a.policy().c_str(), result.episodes, result.steps,
                text.c_str());
  }
}

// Whether --policy's first file is a continuous actor (its scenario then plays continuous
// actions unless --option says otherwise).
bool continuous_policy_file(const PlayArgs& a) {
  const std::string& first = a.policies.front();
  const auto eq = first.find('=');
  const std::string path = eq == std::string::npos ? first : first.substr(eq + 1);
  if (!std::filesystem::is_regular_file(path)) return false;
  const auto document = policy::read_policy_file(path);
  return document.kind == policy::kSharedActorKind &&
         core::get_field_or<std::string>(document.body, "action_rule", path, "greedy") ==
             "deterministic";
}

void run_play(const PlayArgs& given) {
  PlayArgs a = given;
  bool stated = false;
  for (const auto& option : a.scenario.options)
    stated = stated || option.starts_with("continuous_actions=");
  if (!stated && continuous_policy_file(a)) a.scenario.options.push_back("continuous_actions=true");
  const auto scenario = make_scenario(a.scenario, a.agents);
  const auto* spread = dynamic_cast<const envs::mpe::SpreadScenario*>(scenario.get());
  if (spread != nullptr && !names_group_policies(a.policies) && !scenario->continuous_actions()) {
    run_spread_play(a, spread->config());
  } else {
    run_scene_play(a, scenario);
  }
}

struct BenchArgs {
  ScenarioArgs scenario;
  std::optional<int> agents;
  int envs = 1;
  long long steps = 0;  // 0: 500 000 environment steps in all
  int threads = 1;
  std::uint64_t seed = 0;
  bool json = false;
};

void run_bench(const BenchArgs& a) {
  const auto scenario = make_scenario(a.scenario, a.agents);
  const long long steps = a.steps > 0 ? a.steps : (500000 + a.envs - 1) / a.envs;
  const auto r = envs::mpe::measure_speed(scenario, a.envs, a.threads, steps, a.seed);
  if (a.json) {
    const core::Json line = {{"scenario", scenario->name()},
                             {"agents", r.agents},
                             {"envs", r.envs},
                             {"threads", r.threads},
                             {"steps", r.steps},
                             {"seconds", r.seconds},
                             {"env_steps_per_s", r.env_steps_per_s},
                             {"agent_steps_per_s", r.agent_steps_per_s}};
    std::printf("%s\n", line.dump().c_str());
  } else {
    std::printf(
        "%s, %d agents, %d environments on %d thread(s): %.0f environment steps/s, "
        "%.0f agent steps/s (%.3f µs per agent step; %lld batch steps in %.2f s)\n",
        scenario->name().c_str(), r.agents, r.envs, r.threads, r.env_steps_per_s,
        r.agent_steps_per_s, 1e6 / r.agent_steps_per_s, r.steps, r.seconds);
  }
}

/// The preset's settings with what the command line gave over them.
algos::marl::MappoConfig train_config(const TrainArgs& a) {
  algos::marl::MappoConfig config = algos::marl::mappo_preset(a.preset);
  config.variant = algos::marl::ppo_variant_from_name(a.algo);
  config.critic = algos::marl::critic_kind_from_name(a.critic);
  const auto scenario = make_scenario(a.scenario, a.agents);
  const auto* spread = dynamic_cast<const envs::mpe::SpreadScenario*>(scenario.get());
  if (spread == nullptr)
    throw CLI::ValidationError("coral mpe train learns simple_spread_v3; " + scenario->name() +
                               " plays, replays and benches (coral mpe play / replay / bench)");
  const auto& c = spread->config();
  if (c.continuous_actions || c.curriculum || c.terminate_on_success || c.agent_neighbors ||
      c.landmark_neighbors)
    throw CLI::ValidationError(
        "coral mpe train takes simple_spread_v3's N, local_ratio and max_cycles; "
        "continuous_actions, curriculum, terminate_on_success and the neighbour options are "
        "for play, replay and bench");
  config.env = c;
  config.env_steps = a.steps.value_or(config.env_steps);
  config.envs = a.envs.value_or(config.envs);
  config.epochs = a.epochs.value_or(config.epochs);
  config.minibatches = a.minibatches.value_or(config.minibatches);
  config.actor_lr = config.critic_lr = a.lr.value_or(config.actor_lr);
  config.entropy = a.entropy.value_or(config.entropy);
  config.hidden = a.hidden.value_or(config.hidden);
  config.time_feature = a.time_feature.value_or(config.time_feature);
  config.assigned_landmark = a.assigned_landmark.value_or(config.assigned_landmark);
  config.threads = a.threads;
  config.seed = a.seed;
  return config;
}

core::Json spread_env_json(const envs::mpe::SpreadConfig& c) {
  return {{"N", c.agents},
          {"local_ratio", c.local_ratio},
          {"max_cycles", c.max_cycles},
          {"continuous_actions", c.continuous_actions}};
}

void run_train(const TrainArgs& a) {
  if (a.algo == "iql" || a.algo == "vdn" || a.algo == "qmix") return run_value_train(a);
  if (a.algo != "mappo" && a.algo != "ippo") return run_actor_critic_train(a);
  // simple_spread keeps its recipe's trainer (algos/marl/mappo.h); every other scenario, and
  // a team against an opponent, the PPO learner on the learners' interface.
  if (!a.opponents.empty() || make_scenario(a.scenario, a.agents)->name() != "simple_spread_v3")
    return run_ppo_train(a);
  if (a.warmup)
    throw CLI::ValidationError("--warmup is the off-policy learners' (iql, vdn, qmix, maddpg, …)");
  if (a.batch)
    throw CLI::ValidationError(
        "--batch is the off-policy learners' (iql, vdn, qmix, maddpg, …); PPO's "
        "minibatches are --minibatches");
  const algos::marl::MappoConfig config = train_config(a);
  const RunFolder folder(a.out);
  folder.write_config("coral mpe train", config.to_json(), "simple_spread_v3",
                      spread_env_json(config.env));
  // metrics.csv and policy.json are the same whatever --threads (timings go to summary.json).
  std::string csv = "update,env_steps,mean_return,occupied,entropy\n";
  const auto result = algos::marl::train_mappo(config, [&](const algos::marl::MappoUpdate& u) {
    char row[160];
    std::snprintf(row, sizeof row, "%d,%lld,%.17g,%.17g,%.17g\n", u.update, u.env_steps,
                  u.mean_return, u.occupied, u.entropy);
    csv += row;
    // The curve so far, every 100 updates: a long run can be watched, and a stopped one keeps it.
    if (u.update % 100 == 0) folder.write_metrics(csv);
    if (!a.json && (u.update % 20 == 0 || u.update == 1)) {
      std::printf("update %d, %lld steps: mean per-agent return %.2f, occupied %.1f %%, %.0f s\n",
                  u.update, u.env_steps, u.mean_return, 100 * u.occupied, u.seconds);
      std::fflush(stdout);
    }
  });
  folder.write_metrics(csv);
  policy::PolicyDocument document;
  document.kind = policy::kSharedActorKind;
  document.env_name = "simple_spread_v3";
  document.env_config = spread_env_json(config.env);
  document.learner_config = config.to_json();
  document.learner_config.erase("threads");  // not part of what was learned
  document.body = result.actor.to_json();
  const auto policy_path = folder.write_policy(document);
  const auto& last = result.updates.back();
  const core::Json summary = {{"updates", last.update},
                              {"env_steps", last.env_steps},
                              {"final_mean_return", last.mean_return},
                              {"final_occupied", last.occupied},
                              {"seconds", last.seconds},
                              {"rollout_seconds", last.rollout_seconds},
                              {"update_seconds", last.update_seconds}};
  folder.write_summary(summary);
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("policy written to %s\n", policy_path.string().c_str());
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
  add_scenario_options(*play, p->scenario);
  play->add_option("--agents", p->agents,
                   "the scenario's N (simple_spread: agents and landmarks, default 3)")
      ->check(CLI::Range(1, 1000));
  play->add_option("--policy", p->policies,
                   "random (uniform actions), noop, scripted (the scenario's hand-written "
                   "baseline, envs/mpe/scripted.h; simple_spread's is assignment), "
                   "scripted:ROLE[+ROLE] (those roles scripted, the others random), assignment "
                   "(MPE.md's centralized baseline for simple_spread: Hungarian assignment at the "
                   "reset, 3-step lookahead), a shared-actor policy file every agent runs, or "
                   "ROLE=FILE for each role (repeatable, or comma-separated)")
      ->delimiter(',')
      ->check([](const std::string& p) {
        const bool named = p == "random" || p == "noop" || p == "assignment" || p == "scripted" ||
                           p.starts_with("scripted:");
        const auto eq = p.find('=');
        const std::string file = eq == std::string::npos ? p : p.substr(eq + 1);
        return named || std::filesystem::is_regular_file(file)
                   ? std::string()
                   : "--policy " + p +
                         ": not random, noop, scripted, scripted:ROLE, assignment, "
                         "a policy file or ROLE=FILE";
      });
  play->add_option("--episodes", p->episodes, "episodes, default 1000")
      ->check(CLI::Range(1, 100000000));
  play->add_option("--seed", p->seed, "seed of the resets and the random actions, default 0");
  play->add_flag("--json", p->json, "print one JSON line");
  play->add_option("--gif", p->gif, "draw the first episode as an animated GIF")
      ->check([](const std::string& path) {
        return viz::lower_extension(path) == ".gif" ? std::string() : "--gif wants a .gif file";
      });
  play->add_option("--png", p->png, "draw the first episode's trails as a still (.png or .svg)")
      ->check([](const std::string& path) {
        const auto ext = viz::lower_extension(path);
        return ext == ".png" || ext == ".svg" ? std::string() : "--png wants a .png or .svg file";
      });
  play->callback([p] { run_play(*p); });

  auto b = std::make_shared<BenchArgs>();
  CLI::App* bench = mpe.add_subcommand(
      "bench", "steps per second of a batch of environments with random actions");
  add_scenario_options(*bench, b->scenario);
  bench
      ->add_option("--agents", b->agents,
                   "the scenario's N (simple_spread: agents and landmarks, default 3)")
      ->check(CLI::Range(1, 1000));
  bench->add_option("--envs", b->envs, "environments stepped together, default 1")
      ->check(CLI::Range(1, 1000000));
  bench
      ->add_option("--steps", b->steps,
                   "batch steps to time, default 500 000 environment steps in all")
      ->check(CLI::Range(1LL, 1000000000LL));
  bench->add_option("--threads", b->threads, "threads, default 1")->check(CLI::Range(1, 1024));
  bench->add_option("--seed", b->seed, "seed of the resets and the actions, default 0");
  bench->add_flag("--json", b->json, "print one JSON line");
  bench->callback([b] { run_bench(*b); });

  auto ev = std::make_shared<PlayArgs>();
  ev->episodes = 200;
  ev->file_only = true;
  CLI::App* eval = mpe.add_subcommand(
      "eval", "a trained shared actor, every agent on its own observation (decentralized)");
  eval->add_option("--policy", ev->policies,
                   "the policy file (DIR/policy.json of mpe train), or ROLE=FILE for each role "
                   "(DIR/policy_ROLE.json), ROLE=scripted or ROLE=random (one team against "
                   "another: a cross-play); repeatable, or comma-separated")
      ->required()
      ->delimiter(',')
      ->check([](const std::string& p) {
        const auto eq = p.find('=');
        const std::string file = eq == std::string::npos ? p : p.substr(eq + 1);
        const bool builtin = eq != std::string::npos && (file == "scripted" || file == "random");
        return builtin || std::filesystem::is_regular_file(file)
                   ? std::string()
                   : "--policy " + p + ": no such file " + file;
      });
  add_scenario_options(*eval, ev->scenario);
  eval->add_option("--agents", ev->agents, "agents (and landmarks), default 3")
      ->check(CLI::Range(1, 1000));
  eval->add_option("--episodes", ev->episodes, "episodes, default 200")
      ->check(CLI::Range(1, 100000000));
  eval->add_option("--seed", ev->seed, "seed of the resets, default 0");
  eval->add_flag("--json", ev->json, "print one JSON line");
  eval->callback([ev] { run_play(*ev); });

  auto tr = std::make_shared<TrainArgs>();
  CLI::App* train = mpe.add_subcommand(
      "train",
      "MAPPO or IPPO (simple_spread's recipe: algos/marl/mappo.h; any other scenario: "
      "algos/marl/ppo_learner.h), IQL, VDN or QMIX (algos/marl/value_decomposition.h) with "
      "discrete actions, or MADDPG, MATD3, MASAC and their independent forms with continuous "
      "actions (algos/marl/actor_critic.h), on any MPE scenario, teams against --opponent");
  train
      ->add_option("--algo", tr->algo,
                   "mappo (centralized critic), ippo, iql (independent Q), vdn (Q summed), "
                   "qmix (Q mixed on the global state); continuous: maddpg, matd3 (twin "
                   "critics, delayed actor), masac (soft actor-critic), iddpg, itd3, isac "
                   "(critics on the agent's own observation); default mappo")
      ->check(CLI::IsMember({"mappo", "ippo", "iql", "vdn", "qmix", "maddpg", "matd3", "masac",
                             "iddpg", "itd3", "isac"}));
  train
      ->add_option("--critic", tr->critic,
                   "MAPPO's critic: concat (every observation concatenated, the paper's) or "
                   "pooled (entities pooled: any order and count), default concat")
      ->check(CLI::IsMember({"concat", "pooled"}));
  add_scenario_options(*train, tr->scenario);
  train->add_option("--agents", tr->agents, "agents (and landmarks), default 3")
      ->check(CLI::Range(1, 64));
  train
      ->add_option("--preset", tr->preset,
                   "the settings to start from: coral (default; reaches the assignment "
                   "baseline) or paper (the MAPPO paper's MPE settings); the options below "
                   "override them (algos/marl/presets.h)")
      ->check(CLI::IsMember({"coral", "paper"}));
  train
      ->add_option("--steps", tr->steps,
                   "environment steps in all (mappo, ippo: coral 3 000 000, paper 2 000 000; the "
                   "off-policy learners 500 000)")
      ->check(CLI::Range(1LL, 10'000'000'000LL));
  train->add_option("--envs", tr->envs, "rollout environments (coral 32, paper 128)")
      ->check(CLI::Range(1, 65536));
  train
      ->add_option("--epochs", tr->epochs,
                   "PPO epochs per rollout (simple_spread: coral 5, paper 10; other scenarios 10)")
      ->check(CLI::Range(1, 1000));
  train
      ->add_option(
          "--minibatches", tr->minibatches,
          "minibatches per epoch (simple_spread: 1, they must divide envs × 25 × agents; other "
          "scenarios 4)")
      ->check(CLI::Range(1, 4096));
  train->add_option("--lr", tr->lr, "Adam's learning rate, actor and critic, default 7e-4")
      ->check(CLI::Range(1e-6f, 1.0f));
  train->add_option("--entropy", tr->entropy, "entropy bonus coefficient, default 0.01")
      ->check(CLI::Range(0.0f, 10.0f));
  train->add_option("--hidden", tr->hidden, "units per hidden layer, default 64")
      ->check(CLI::Range(1, 4096));
  train
      ->add_option("--batch", tr->batch,
                   "off-policy learners: transitions per minibatch, default 256")
      ->check(CLI::Range(1, 1 << 20));
  train
      ->add_option("--warmup", tr->warmup,
                   "off-policy learners: transitions collected before the first update "
                   "(iql, vdn, qmix 2 000; maddpg, matd3, masac 10 000, with random actions)")
      ->check(CLI::Range(0, 1 << 30));
  train->add_option("--opponent", tr->opponents,
                    "ROLE=FILE|scripted|random plays that role (a frozen policy file, the "
                    "scripted baseline, random actions) while the other roles learn (every algo "
                    "but simple_spread's MAPPO recipe); repeatable. Without it every team learns "
                    "at once");
  add_preset_flag(
      *train, "time-feature", tr->time_feature,
      "the critic also reads the elapsed fraction of the episode (coral on, paper off)");
  add_preset_flag(*train, "assigned-landmark", tr->assigned_landmark,
                  "the actor also reads the landmark the optimal assignment, computed from the "
                  "agent's own observation, gives it (coral on, paper off)");
  train->add_option("--threads", tr->threads, "threads stepping the environments, default 1")
      ->check(CLI::Range(1, 1024));
  train->add_option("--seed", tr->seed, "seed, default 0");
  train->add_option("--out", tr->out, "the run folder")->required();
  train->add_flag("--json", tr->json, "print the summary as one JSON line");
  train->callback([tr] { run_train(*tr); });
}

CORAL_REGISTER_COMMAND("mpe", setup_mpe);

}  // namespace
}  // namespace coral::apps
