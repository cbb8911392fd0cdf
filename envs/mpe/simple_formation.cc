#include "envs/mpe/simple_formation.h"
#include "envs/mpe/exact_fp.h"

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kTargetRadius = 0.5;
constexpr double kTwoPi = 2 * 3.141592653589793;  // 2 * np.pi

// MPE2's _find_angle: atan2 in [0, 2π).
double find_angle(double dx, double dy) {
  double angle = std::atan2(dy, dx);
  if (angle < 0) angle += kTwoPi;
  return angle;
}

}  // namespace

FormationScenario::FormationScenario(FormationConfig config)
    : TargetScenario(config, "simple_formation") {
  world_.agents = config_.agents;
  world_.dim_c = 0;
  EntitySpec agent;
  agent.size = 0.05;
  agent.movable = true;
  agent.collide = true;
  agent.silent = true;
  EntitySpec landmark;
  landmark.size = 0.03;
  world_.entities.assign(static_cast<std::size_t>(config_.agents), agent);
  world_.entities.push_back(landmark);
}

std::shared_ptr<const FormationScenario> simple_formation(FormationConfig config) {
  return std::make_shared<const FormationScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_formation(Options& options) {
  return simple_formation(read_targets_config(options));
}

void FormationScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int i = 0; i < config_.agents; ++i) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, i, {x, y});
  }
  const double x = rng.uniform(-0.5, 0.5);
  const double y = rng.uniform(-0.5, 0.5);
  worlds.set_position(e, config_.agents, {x, y});
}

double FormationScenario::theta_min(const Worlds& worlds, int e) const {
  const int n = config_.agents;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  double theta = 0;
  for (int i = 0; i < n; ++i) {  // Python's min: the first of equal angles
    const double angle = find_angle(px[i] - px[n], py[i] - py[n]);
    if (i == 0 || angle < theta) theta = angle;
  }
  return theta;
}

Vec2 FormationScenario::target_at(const Worlds& worlds, int e, double theta_min, int k) const {
  const int n = config_.agents;
  const double ideal_sep = kTwoPi / n;
  const double angle = theta_min + static_cast<double>(k) * ideal_sep;
  // landmark + 0.5 · [cos, sin]
  return {worlds.xs(e)[n] + kTargetRadius * std::cos(angle),
          worlds.ys(e)[n] + kTargetRadius * std::sin(angle)};
}

Vec2 FormationScenario::target(const Worlds& worlds, int e, int k) const {
  return target_at(worlds, e, theta_min(worlds, e), k);
}

void FormationScenario::targets(const Worlds& worlds, int e, Vec2* out) const {
  const double theta = theta_min(worlds, e);
  for (int k = 0; k < config_.agents; ++k) out[k] = target_at(worlds, e, theta, k);
}

}  // namespace coral::envs::mpe
