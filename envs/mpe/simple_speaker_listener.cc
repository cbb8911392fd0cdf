#include "envs/mpe/simple_speaker_listener.h"
#include "envs/mpe/exact_fp.h"

#include <string>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

// MPE2's landmark colours (Python literals, float64).
constexpr double kColor[SpeakerListenerScenario::kLandmarks][3] = {
    {0.65, 0.15, 0.15}, {0.15, 0.65, 0.15}, {0.15, 0.15, 0.65}};

}  // namespace

SpeakerListenerScenario::SpeakerListenerScenario(SpeakerListenerConfig config) : config_(config) {
  core::require(config_.max_cycles >= 1, "simple_speaker_listener: max_cycles must be at least 1");
  world_.agents = 2;
  world_.dim_c = 3;
  world_.memory_ints = 1;
  EntitySpec speaker;
  speaker.size = 0.075;
  speaker.movable = false;
  speaker.collide = false;
  speaker.silent = false;
  EntitySpec listener;
  listener.size = 0.075;
  listener.movable = true;
  listener.collide = false;
  listener.silent = true;
  EntitySpec landmark;
  landmark.size = 0.04;
  world_.entities = {speaker, listener, landmark, landmark, landmark};
}

std::shared_ptr<const SpeakerListenerScenario> simple_speaker_listener(
    SpeakerListenerConfig config) {
  return std::make_shared<const SpeakerListenerScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_speaker_listener(Options& options) {
  const auto common = options.common();
  return simple_speaker_listener({common.max_cycles, common.continuous_actions});
}

std::vector<MemoryField> SpeakerListenerScenario::memory() const { return {{"goal", true, 0, 1}}; }

void SpeakerListenerScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  worlds.ints(e)[0] = static_cast<int>(rng.below(kLandmarks));
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void SpeakerListenerScenario::prepare(Worlds& worlds, int e) const {
  const int goal = worlds.ints(e)[0];
  if (goal < 0 || goal >= kLandmarks)
    throw core::Error("simple_speaker_listener: memory.goal is " + std::to_string(goal) +
                      ", not a landmark's index (0, 1 or 2)");
}

void SpeakerListenerScenario::observe(const Worlds& worlds, int e, float* out) const {
  // The speaker: the goal landmark's colour.
  float* o = out + observation_offset(kSpeaker);
  for (const double c : kColor[worlds.ints(e)[0]]) *o++ = static_cast<float>(c);
  // The listener: its velocity, the landmarks relative to it, the speaker's communication.
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  o = out + observation_offset(kListener);
  const double x = px[kListener], y = py[kListener];
  *o++ = static_cast<float>(worlds.vxs(e)[kListener]);
  *o++ = static_cast<float>(worlds.vys(e)[kListener]);
  for (int j = 2; j < 2 + kLandmarks; ++j) {
    *o++ = static_cast<float>(px[j] - x);
    *o++ = static_cast<float>(py[j] - y);
  }
  const double* c = worlds.comm(e, kSpeaker);
  for (int k = 0; k < 3; ++k) *o++ = static_cast<float>(c[k]);
}

void SpeakerListenerScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int g = 2 + worlds.ints(e)[0];
  // MPE2: -np.sum(np.square(listener − goal)), the same for both agents.
  const double dx = worlds.xs(e)[kListener] - worlds.xs(e)[g];
  const double dy = worlds.ys(e)[kListener] - worlds.ys(e)[g];
  const double r = -(dx * dx + dy * dy);
  out[kSpeaker] = r;
  out[kListener] = r;
}

Colour SpeakerListenerScenario::colour(const Worlds& worlds, int e, int m) const {
  const auto landmark = [](int j) { return Colour{kColor[j][0], kColor[j][1], kColor[j][2]}; };
  if (m >= agents()) return landmark(m - agents());
  if (m == kSpeaker) return {0.25, 0.25, 0.25};
  const Colour goal = landmark(worlds.ints(e)[0]);  // the listener: its goal's, lightened
  return {goal.r + 0.45, goal.g + 0.45, goal.b + 0.45};
}

}  // namespace coral::envs::mpe
