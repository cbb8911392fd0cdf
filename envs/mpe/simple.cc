#include "envs/mpe/simple.h"
#include "envs/mpe/exact_fp.h"

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

SimpleScenario::SimpleScenario(SimpleConfig config) : config_(config) {
  core::require(config_.max_cycles >= 1, "simple: max_cycles must be at least 1");
  world_.agents = 1;
  EntitySpec agent;
  agent.size = 0.05;
  agent.movable = true;
  EntitySpec landmark;
  landmark.size = 0.05;
  world_.entities = {agent, landmark};
}

std::shared_ptr<const SimpleScenario> simple(SimpleConfig config) {
  return std::make_shared<const SimpleScenario>(config);
}

std::shared_ptr<const Scenario> make_simple(Options& options) {
  const auto common = options.common();
  return simple({common.max_cycles, common.continuous_actions});
}

void SimpleScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int m = 0; m < 2; ++m) {  // the agent, then the landmark
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void SimpleScenario::observe(const Worlds& worlds, int e, float* out) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  out[0] = static_cast<float>(worlds.vxs(e)[0]);
  out[1] = static_cast<float>(worlds.vys(e)[0]);
  out[2] = static_cast<float>(px[1] - px[0]);
  out[3] = static_cast<float>(py[1] - py[0]);
}

void SimpleScenario::reward(const Worlds& worlds, int e, double* out) const {
  const double dx = worlds.xs(e)[0] - worlds.xs(e)[1], dy = worlds.ys(e)[0] - worlds.ys(e)[1];
  out[0] = -(dx * dx + dy * dy);
}

}  // namespace coral::envs::mpe
