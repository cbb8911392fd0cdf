#include "envs/mpe/simple_line.h"
#include "envs/mpe/exact_fp.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kTotalSep = 1.25;
constexpr double kPi = 3.141592653589793;    // np.pi
constexpr double kTurn = 5 * (kPi / 180.0);  // np.radians(5): 5 · (π/180), 0.08726646259971647

}  // namespace

LineScenario::LineScenario(LineConfig config) : TargetScenario(config, "simple_line") {
  world_.agents = config_.agents;
  world_.dim_c = 0;
  world_.memory_reals = 2;  // direction
  EntitySpec agent;
  agent.size = 0.03;
  agent.movable = true;
  agent.collide = true;
  agent.silent = true;
  EntitySpec landmark;
  landmark.size = 0.02;
  world_.entities.assign(static_cast<std::size_t>(config_.agents), agent);
  world_.entities.push_back(landmark);
  world_.entities.push_back(landmark);
  ideal_sep_ = config_.agents > 1 ? kTotalSep / (config_.agents - 1) : 0.0;
}

std::shared_ptr<const LineScenario> simple_line(LineConfig config) {
  return std::make_shared<const LineScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_line(Options& options) {
  return simple_line(read_targets_config(options));
}

std::vector<MemoryField> LineScenario::memory() const { return {{"direction", false, 0, 2}}; }

void LineScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  const int n = config_.agents;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, i, {x, y});
  }
  const double lx = rng.uniform(-0.25, 0.25);
  const double ly = rng.uniform(-0.25, 0.25);
  worlds.set_position(e, n, {lx, ly});
  // Landmark 1 kTotalSep away in a random direction, turned by 5° until it is inside the square
  // (there is always an arc of at least 16° where it is: the loop ends within 72 turns).
  double theta = rng.uniform(0.0, 2 * kPi);
  double dx = std::cos(theta), dy = std::sin(theta);
  double x = lx + kTotalSep * dx, y = ly + kTotalSep * dy;
  while (!(std::abs(x) < 1.0 && std::abs(y) < 1.0)) {
    theta += kTurn;
    dx = std::cos(theta);
    dy = std::sin(theta);
    x = lx + kTotalSep * dx;
    y = ly + kTotalSep * dy;
  }
  worlds.set_position(e, n + 1, {x, y});
  worlds.reals(e)[0] = dx;
  worlds.reals(e)[1] = dy;
}

Vec2 LineScenario::target(const Worlds& worlds, int e, int k) const {
  const int n = config_.agents;
  const double along = static_cast<double>(k) * ideal_sep_;  // i * ideal_sep, then * direction
  return {worlds.xs(e)[n] + along * worlds.reals(e)[0],
          worlds.ys(e)[n] + along * worlds.reals(e)[1]};
}

void LineScenario::targets(const Worlds& worlds, int e, Vec2* out) const {
  for (int k = 0; k < config_.agents; ++k) out[k] = target(worlds, e, k);
}

}  // namespace coral::envs::mpe
