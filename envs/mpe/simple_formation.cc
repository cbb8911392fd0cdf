#include "envs/mpe/simple_formation.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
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

// A number in [0, 4) that grows with find_angle(dx, dy) (the "diamond angle": one division, no
// atan2), by at most as much: in each quadrant its derivative by the angle is in [1/2, 1]. Like
// find_angle, dy = −0.0 counts as dy ≥ 0. NaN for dx = dy = 0 and for NaN.
double diamond(double dx, double dy) {
  // Quadrants 0 … 3 counterclockwise from +x; in each, the share of |dx| + |dy| that the angle
  // has passed. Without branches: the quadrant of an agent is random.
  const double ax = std::fabs(dx), ay = std::fabs(dy);
  const bool upper = !(dy < 0), right = dx >= 0;
  const double quadrant = upper ? (right ? 0.0 : 1.0) : (right ? 3.0 : 2.0);
  const double passed = upper == right ? ay : ax;
  return quadrant + passed / (ax + ay);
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
  // Python's min of every agent's find_angle, with atan2 for only the agents that can hold it:
  // those whose diamond angle is within kNear of the smallest, or NaN (an agent on the
  // landmark). Any other agent's angle is more than kNear larger, far beyond atan2's error, so
  // min would not take it. min starts from agent 0's angle: NaN there stays; NaN later is never
  // taken.
  constexpr double kNear = 1e-9;
  constexpr int kKept = 16;  // diamonds kept on the stack, computed again beyond
  const int n = config_.agents;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  if (std::isnan(px[0] - px[n]) || std::isnan(py[0] - py[n]))
    return find_angle(px[0] - px[n], py[0] - py[n]);
  double kept[kKept];
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double d = diamond(px[i] - px[n], py[i] - py[n]);
    if (i < kKept) kept[i] = d;
    lowest = std::min(lowest, d);
  }
  double theta = 0;
  bool first = true;
  for (int i = 0; i < n; ++i) {  // Python's min: the first of equal angles
    const double dx = px[i] - px[n], dy = py[i] - py[n];
    const double d = i < kKept ? kept[i] : diamond(dx, dy);
    if (d > lowest + kNear || std::isnan(dx) || std::isnan(dy)) continue;
    const double angle = find_angle(dx, dy);
    if (first || angle < theta) theta = angle;
    first = false;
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
