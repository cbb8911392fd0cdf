#include "apps/mpe_scenes.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"
#include "envs/mpe/options.h"
#include "envs/mpe/registry.h"
#include "envs/mpe/scripted.h"
#include "policy/shared_actor_file.h"

namespace coral::apps {

namespace mpe = envs::mpe;

void add_scenario_options(CLI::App& command, ScenarioArgs& args) {
  std::string names;
  for (const auto& name : mpe::scenario_names()) names += (names.empty() ? "" : ", ") + name;
  command.add_option("--scenario", args.name,
                     "MPE2's scenario by module name (default simple_spread_v3): " + names);
  command.add_option("--option", args.options,
                     "one of the scenario's options as MPE2's keyword arguments, key=value "
                     "(e.g. N=5, local_ratio=0.3, num_good=2, continuous_actions=true); "
                     "repeatable");
}

core::Json scenario_options(const ScenarioArgs& args, std::optional<int> agents) {
  try {
    core::Json options = core::Json::object();
    for (const auto& text : args.options) {
      auto [key, value] = mpe::parse_option(text);
      if (options.contains(key)) throw core::Error("--option " + key + " is given twice");
      options[key] = std::move(value);
    }
    if (agents) {
      if (options.contains("N"))
        throw core::Error("--agents and --option N both give N", "give one of them");
      options["N"] = *agents;
    }
    return options;
  } catch (const core::Error& e) {
    throw CLI::ValidationError(e.what());
  }
}

std::shared_ptr<const mpe::Scenario> make_scenario(const ScenarioArgs& args,
                                                   std::optional<int> agents) {
  const core::Json options = scenario_options(args, agents);
  try {
    return mpe::make_scenario(args.name, options, "--option ");
  } catch (const core::Error& e) {
    throw CLI::ValidationError(e.what());
  }
}

bool names_group_policies(const std::vector<std::string>& policies) {
  return policies.size() > 1 ||
         (policies.size() == 1 && policies[0].find('=') != std::string::npos);
}

namespace {

// The file's actor, checked against the agents of `role` (their observation and actions).
std::shared_ptr<policy::SharedActorPolicy> role_actor(const mpe::Scenario& scenario,
                                                      const std::string& role,
                                                      const std::string& path) {
  const auto document = policy::read_policy_file(path);
  auto actor = std::make_shared<policy::SharedActorPolicy>(policy::read_shared_actor(document));
  const bool continuous = scenario.continuous_actions();
  if (actor->is_continuous() != continuous)
    throw core::Error(path + ": a " + (actor->is_continuous() ? "continuous" : "discrete") +
                          " policy (action_rule " +
                          (actor->is_continuous() ? "deterministic" : "greedy or sample") +
                          "), and " + scenario.name() + "'s actions are " +
                          (continuous ? "continuous" : "discrete"),
                      actor->is_continuous() ? "play it with --option continuous_actions=true"
                                             : "drop continuous_actions=true");
  const mpe::ActionLayout layout = mpe::action_layout(scenario.world());
  for (int i = 0; i < scenario.agents(); ++i) {
    if (!role.empty() && mpe::role(scenario.agent_name(i)) != role) continue;
    const int obs = scenario.observation_size(i),
              actions = continuous ? layout.width[static_cast<std::size_t>(i)]
                                   : layout.discrete[static_cast<std::size_t>(i)];
    if (actor->observation_size() != obs || actor->num_actions() != actions)
      throw core::Error(path + ": policy.observation_size is " +
                            std::to_string(actor->observation_size()) + " and num_actions " +
                            std::to_string(actor->num_actions()) + "; " + scenario.agent_name(i) +
                            " of " + scenario.name() + " observes " + std::to_string(obs) +
                            " numbers and has " + std::to_string(actions) +
                            (continuous ? " action numbers" : " actions"),
                        "give each role the policy trained for it (ROLE=FILE)");
  }
  return actor;
}

// Where each agent's actions come from: a policy file's actor, the scenario's scripted policy, or
// uniformly random choices.
struct AgentSources {
  std::vector<std::shared_ptr<policy::SharedActorPolicy>> actor;  // null: scripted or random
  std::vector<char> scripted;
  bool any_scripted = false;
};

// Each agent's source from --policy FILE, or ROLE=FILE|scripted|random entries (every role named).
AgentSources agent_sources(const mpe::Scenario& scenario,
                           const std::vector<std::string>& policies) {
  const auto n = static_cast<std::size_t>(scenario.agents());
  AgentSources out;
  out.actor.resize(n);
  out.scripted.assign(n, 0);
  if (!names_group_policies(policies)) {
    out.actor.assign(n, role_actor(scenario, "", policies.at(0)));
    return out;
  }
  std::vector<char> given(n, 0);
  for (const auto& entry : policies) {
    const auto eq = entry.find('=');
    if (eq == std::string::npos)
      throw core::Error("--policy " + entry +
                        ": with several policies each is ROLE=FILE, ROLE=scripted or ROLE=random");
    const std::string role = entry.substr(0, eq), source = entry.substr(eq + 1);
    std::shared_ptr<policy::SharedActorPolicy> actor;
    if (source != "scripted" && source != "random") actor = role_actor(scenario, role, source);
    bool found = false;
    for (std::size_t i = 0; i < n; ++i)
      if (mpe::role(scenario.agent_name(static_cast<int>(i))) == role) {
        out.actor[i] = actor;
        out.scripted[i] = source == "scripted";
        out.any_scripted = out.any_scripted || source == "scripted";
        given[i] = found = true;
      }
    if (!found)
      throw core::Error("--policy " + entry + ": " + scenario.name() + " has no role " + role);
  }
  std::set<std::string> missing;
  for (std::size_t i = 0; i < n; ++i)
    if (!given[i]) missing.insert(mpe::role(scenario.agent_name(static_cast<int>(i))));
  if (!missing.empty()) {
    std::string list;
    for (const auto& r : missing) list += (list.empty() ? "" : ", ") + r;
    throw core::Error("--policy: no policy for " + list,
                      "give ROLE=FILE, ROLE=scripted or ROLE=random for every role");
  }
  return out;
}

std::vector<int> observation_offsets(const mpe::Scenario& scenario) {
  std::vector<int> offsets;
  for (int i = 0; i <= scenario.agents(); ++i) offsets.push_back(scenario.observation_offset(i));
  return offsets;
}

// Agent i's observation out of every agent's.
std::span<const float> own(const std::vector<float>& all, const std::vector<int>& offsets,
                           std::size_t i) {
  const auto begin = static_cast<std::size_t>(offsets[i]);
  return std::span<const float>(all).subspan(begin,
                                             static_cast<std::size_t>(offsets[i + 1]) - begin);
}

}  // namespace

mpe::DiscretePolicy group_policy(const mpe::Scenario& scenario,
                                 const std::vector<std::string>& policies, core::Rng& rng) {
  const AgentSources sources = agent_sources(scenario, policies);
  const std::vector<int> offsets = observation_offsets(scenario);
  auto obs = std::make_shared<std::vector<float>>(static_cast<std::size_t>(offsets.back()));
  auto chosen = std::make_shared<std::vector<int>>(sources.actor.size());
  mpe::DiscretePolicy scripted;
  if (sources.any_scripted) scripted = mpe::scripted_policy(scenario);
  return [sources, offsets, obs, chosen, scripted, &rng](const mpe::Env& env,
                                                         std::span<int> actions) mutable {
    env.observe_all(*obs);  // every agent's at once, then each acts on its own
    if (scripted) scripted(env, *chosen);
    for (std::size_t i = 0; i < actions.size(); ++i) {
      if (sources.actor[i]) {
        actions[i] = sources.actor[i]->act(own(*obs, offsets, i), rng);
      } else {
        actions[i] =
            sources.scripted[i]
                ? (*chosen)[i]
                : rng.uniform_int(0, env.world().discrete_actions(static_cast<int>(i)) - 1);
      }
    }
  };
}

mpe::ContinuousPolicy group_continuous_policy(const mpe::Scenario& scenario,
                                              const std::vector<std::string>& policies,
                                              core::Rng& rng) {
  const AgentSources sources = agent_sources(scenario, policies);
  const std::vector<int> offsets = observation_offsets(scenario);
  const mpe::ActionLayout layout = mpe::action_layout(scenario.world());
  auto obs = std::make_shared<std::vector<float>>(static_cast<std::size_t>(offsets.back()));
  mpe::ContinuousPolicy scripted;
  if (sources.any_scripted)
    scripted = mpe::one_hot_policy(scenario, mpe::scripted_policy(scenario));
  return [sources, offsets, layout, obs, scripted, &rng](const mpe::Env& env,
                                                         std::span<float> actions) mutable {
    env.observe_all(*obs);
    if (scripted) scripted(env, actions);
    for (std::size_t i = 0; i < sources.actor.size(); ++i) {
      const auto action = actions.subspan(static_cast<std::size_t>(layout.offset[i]),
                                          static_cast<std::size_t>(layout.width[i]));
      if (sources.actor[i]) {
        sources.actor[i]->act_continuous(own(*obs, offsets, i), action);
      } else if (!sources.scripted[i]) {
        for (float& a : action) a = static_cast<float>(rng.uniform());
      }
    }
  };
}

namespace {

// MPE2 paints colour × 200 (of 255).
std::uint8_t channel(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 200));
}

viz::Rgb rgb(const mpe::Colour& c) { return {channel(c.r), channel(c.g), channel(c.b)}; }

viz::ParticleEpisode::Point point(const mpe::Vec2& p) { return {p.x, p.y}; }

// "t = 3 / 25  return −1.20  speaker_0 says B".
std::string caption(const mpe::SceneTrace& trace, const mpe::Scenario& scenario, std::size_t t) {
  char head[96];
  std::snprintf(head, sizeof head, "t = %zu / %zu   return %.2f", t, trace.entities.size() - 1,
                trace.returns[t]);
  std::string out = head;
  for (int i = 0; i < scenario.agents(); ++i) {
    const int word = trace.words[t][static_cast<std::size_t>(i)];
    if (word < 0) continue;
    out += "   " + scenario.agent_name(i) + " says " +
           (word < 26 ? std::string(1, static_cast<char>('A' + word)) : std::to_string(word));
  }
  return out;
}

}  // namespace

viz::ParticleEpisode scene_picture(const mpe::SceneTrace& trace, const mpe::Scenario& scenario,
                                   const std::string& title) {
  core::require(!trace.entities.empty(), "mpe play: no frame to draw");
  const auto agents = static_cast<std::size_t>(scenario.agents());
  const auto entities = trace.entities.front().size();
  viz::ParticleEpisode picture;
  picture.title = title;
  const auto& colours = trace.colours.back();  // as the episode ends (a holder's colour, …)
  for (std::size_t t = 0; t < trace.entities.size(); ++t) {
    const auto& frame = trace.entities[t];
    std::vector<viz::ParticleEpisode::Point> a, l;
    for (std::size_t m = 0; m < entities; ++m) {
      (m < agents ? a : l).push_back(point(frame[m]));
    }
    picture.frames.push_back(std::move(a));
    picture.landmark_frames.push_back(std::move(l));
    picture.captions.push_back(caption(trace, scenario, t));
  }
  for (std::size_t m = 0; m < entities; ++m) {
    (m < agents ? picture.agent_sizes : picture.landmark_sizes).push_back(trace.sizes[m]);
    (m < agents ? picture.agent_colours : picture.landmark_colours).push_back(rgb(colours[m]));
  }
  for (std::size_t m = agents; m < entities; ++m) {  // where each is drawn: landmark_frames
    const auto& first = trace.entities[0][m];
    picture.landmarks.push_back(std::isfinite(first.x) ? point(first)
                                                       : viz::ParticleEpisode::Point{0, 0});
  }
  picture.caption = picture.captions.back();
  return picture;
}

}  // namespace coral::apps
