#include "envs/mpe/simple_reference.h"
#include "envs/mpe/exact_fp.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

// MPE2's landmark colours (Python literals, float64).
constexpr double kColor[ReferenceScenario::kLandmarks][3] = {
    {0.75, 0.25, 0.25}, {0.25, 0.75, 0.25}, {0.25, 0.25, 0.75}};
constexpr int kDimC = 10;

}  // namespace

ReferenceScenario::ReferenceScenario(ReferenceConfig config) : config_(config) {
  core::require(config_.local_ratio >= 0 && config_.local_ratio <= 1,
                "simple_reference: local_ratio must lie in [0, 1]");
  core::require(config_.max_cycles >= 1, "simple_reference: max_cycles must be at least 1");
  world_.agents = kAgents;
  world_.dim_c = kDimC;
  world_.memory_ints = kAgents;
  EntitySpec agent;
  agent.size = 0.05;
  agent.movable = true;
  agent.collide = false;
  agent.silent = false;
  EntitySpec landmark;
  landmark.size = 0.05;
  world_.entities = {agent, agent, landmark, landmark, landmark};
}

std::shared_ptr<const ReferenceScenario> simple_reference(ReferenceConfig config) {
  return std::make_shared<const ReferenceScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_reference(Options& options) {
  ReferenceConfig c;
  c.local_ratio = options.real("local_ratio", 0.5, 0.0, 1.0);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  return simple_reference(c);
}

std::vector<MemoryField> ReferenceScenario::memory() const { return {{"goal", true, 0, kAgents}}; }

void ReferenceScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int i = 0; i < kAgents; ++i) worlds.ints(e)[i] = static_cast<int>(rng.below(kLandmarks));
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void ReferenceScenario::prepare(Worlds& worlds, int e) const {
  for (int i = 0; i < kAgents; ++i) {
    const int goal = worlds.ints(e)[i];
    if (goal < 0 || goal >= kLandmarks)
      throw core::Error("simple_reference: memory.goal[" + std::to_string(i) + "] is " +
                        std::to_string(goal) + ", not a landmark's index (0, 1 or 2)");
  }
}

void ReferenceScenario::observe(const Worlds& worlds, int e, float* out) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int i = 0; i < kAgents; ++i) {
    float* o = out + observation_offset(i);
    const double x = px[i], y = py[i];
    *o++ = static_cast<float>(worlds.vxs(e)[i]);
    *o++ = static_cast<float>(worlds.vys(e)[i]);
    for (int j = kAgents; j < kAgents + kLandmarks; ++j) {
      *o++ = static_cast<float>(px[j] - x);
      *o++ = static_cast<float>(py[j] - y);
    }
    for (const double c : kColor[worlds.ints(e)[i]]) *o++ = static_cast<float>(c);
    const double* c = worlds.comm(e, 1 - i);
    for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(c[k]);
  }
}

void ReferenceScenario::reward(const Worlds& worlds, int e, double* out) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  // r_i = -np.sqrt(np.sum(np.square(goal_a − goal_b))): the other agent minus i's goal landmark.
  double own[kAgents];
  for (int i = 0; i < kAgents; ++i) {
    const int j = 1 - i, g = kAgents + worlds.ints(e)[i];
    const double dx = px[j] - px[g], dy = py[j] - py[g];
    own[i] = -std::sqrt(dx * dx + dy * dy);
  }
  // Python's sum() starts from the integer 0 (0 + -0.0 is +0.0), then the mean over 2 agents.
  double sum = 0.0;
  for (const double r : own) sum = sum + r;
  const double global = sum / kAgents;
  const double lambda = config_.local_ratio;
  for (int i = 0; i < kAgents; ++i) out[i] = global * (1 - lambda) + own[i] * lambda;
}

Colour ReferenceScenario::colour(const Worlds& worlds, int e, int m) const {
  // Agent i is the other's goal_a, so it wears the colour of the other's goal landmark.
  const int j = m < kAgents ? worlds.ints(e)[1 - m] : m - kAgents;
  return {kColor[j][0], kColor[j][1], kColor[j][2]};
}

}  // namespace coral::envs::mpe
