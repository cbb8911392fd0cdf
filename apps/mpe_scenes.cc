#include "apps/mpe_scenes.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "envs/mpe/options.h"
#include "envs/mpe/registry.h"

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
