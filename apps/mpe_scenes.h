#pragma once
/// \file
/// What `coral mpe` shares between its subcommands for any MPE2 scenario (envs/mpe/registry.h):
/// `--scenario NAME --option key=value …` read into a scenario, and a played episode drawn as a
/// picture (agents in their colours and sizes, landmarks, treasures that come and go, what the
/// speakers say in the captions).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/json.h"
#include "core/rng.h"
#include "envs/mpe/play.h"
#include "envs/mpe/scenario.h"
#include "viz/particles.h"

namespace coral::apps {

struct ScenarioArgs {
  std::string name = "simple_spread_v3";
  std::vector<std::string> options;  ///< key=value
};

/// Adds --scenario and --option to `command`.
void add_scenario_options(CLI::App& command, ScenarioArgs& args);

/// The --option pairs (and --agents as N) as MPE2's keyword arguments; throws
/// CLI::ValidationError naming an option given twice or malformed.
core::Json scenario_options(const ScenarioArgs& args, std::optional<int> agents);

/// The scenario the arguments name, `agents` (the command's --agents, where given) as its N;
/// throws CLI::ValidationError (exit 2) naming a wrong scenario or option and the accepted ones.
std::shared_ptr<const envs::mpe::Scenario> make_scenario(const ScenarioArgs& args,
                                                         std::optional<int> agents);

/// Whether `--policy` names trained policies for groups of agents: several entries, or
/// ROLE=FILE.
bool names_group_policies(const std::vector<std::string>& policies);

/// Every agent runs a shared-actor policy file on its own observation (decentralized): `FILE`
/// for every agent, or ROLE=SOURCE for each role of the scenario (agent names without their
/// index: adversary, agent, speaker, …; as `coral mpe train` writes policy_ROLE.json), SOURCE a
/// policy file, `scripted` (the scenario's scripted policy for that role's agents) or `random`:
/// any pair of teams plays (a cross-play). Throws core::Error naming the file, the role and the
/// sizes when a policy does not fit its agents, and the roles still to give when one is missing.
/// The returned policy keeps its own state (the scripted one's): one per environment.
envs::mpe::DiscretePolicy group_policy(const envs::mpe::Scenario& scenario,
                                       const std::vector<std::string>& policies, core::Rng& rng);
/// The same for a scenario with continuous_actions and deterministic (continuous) actors, as
/// `coral mpe train --algo maddpg|matd3|masac|…` writes them.
envs::mpe::ContinuousPolicy group_continuous_policy(const envs::mpe::Scenario& scenario,
                                                    const std::vector<std::string>& policies,
                                                    core::Rng& rng);

/// The first episode of a play as viz draws it.
viz::ParticleEpisode scene_picture(const envs::mpe::SceneTrace& trace,
                                   const envs::mpe::Scenario& scenario, const std::string& title);

}  // namespace coral::apps
