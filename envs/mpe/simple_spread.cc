#include "envs/mpe/simple_spread.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "envs/mpe/neighbours.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kCollisionDistance = 0.3;  // two agent sizes of 0.15
constexpr double kCaptureRadius = 0.1;      // a landmark is covered by an agent this near

double squared_distance(double ax, double ay, double bx, double by) {
  const double dx = ax - bx, dy = ay - by;
  return dx * dx + dy * dy;
}

double distance(double ax, double ay, double bx, double by) {
  return std::sqrt(squared_distance(ax, ay, bx, by));
}

// The least s ≥ 0 with sqrt(s) ≥ d: sqrt(s) < d exactly when s < it (sqrt is monotonic).
double square_threshold(double d) {
  double s = d * d;
  while (std::sqrt(s) >= d) s = std::nextafter(s, 0.0);
  while (std::sqrt(s) < d) s = std::nextafter(s, 1e300);
  return s;
}

}  // namespace

SpreadScenario::SpreadScenario(SpreadConfig config) : config_(config) {
  core::require(config_.agents >= 1, "simple_spread: agents must be at least 1");
  core::require(config_.local_ratio >= 0 && config_.local_ratio <= 1,
                "simple_spread: local_ratio must lie in [0, 1]");
  core::require(config_.max_cycles >= 1, "simple_spread: max_cycles must be at least 1");
  core::require(config_.agent_neighbors >= 0 && config_.landmark_neighbors >= 0,
                "simple_spread: neighbour counts are positive (0 for all)");
  collision_square_ = square_threshold(kCollisionDistance);
  world_.agents = config_.agents;
  world_.dim_c = 2;
  EntitySpec agent;
  agent.size = 0.15;
  agent.movable = true;
  agent.collide = true;
  EntitySpec landmark;
  landmark.size = 0.05;
  world_.entities.assign(static_cast<std::size_t>(config_.agents), agent);
  world_.entities.insert(world_.entities.end(), static_cast<std::size_t>(config_.agents), landmark);
}

std::shared_ptr<const SpreadScenario> simple_spread(SpreadConfig config) {
  return std::make_shared<const SpreadScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_spread(Options& options) {
  SpreadConfig c;
  c.agents = options.integer("N", 3, 1, 1000);
  c.local_ratio = options.real("local_ratio", 0.5, 0.0, 1.0);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  c.curriculum = options.flag("curriculum", false);
  c.terminate_on_success = options.flag("terminate_on_success", false);
  c.agent_neighbors = options.optional_integer("num_agent_neighbors", 1, 1000).value_or(0);
  c.landmark_neighbors = options.optional_integer("num_landmark_neighbors", 1, 1000).value_or(0);
  return simple_spread(c);
}

int SpreadScenario::observation_size(int) const {
  return 4 + 2 * seen_landmarks() + 4 * seen_agents();
}

void SpreadScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void SpreadScenario::observe_partial(const Worlds& worlds, int e, int i, float* o) const {
  const int n = config_.agents;
  *o++ = static_cast<float>(worlds.vxs(e)[i]);
  *o++ = static_cast<float>(worlds.vys(e)[i]);
  *o++ = static_cast<float>(worlds.xs(e)[i]);
  *o++ = static_cast<float>(worlds.ys(e)[i]);
  constexpr int kStack = 64;
  int stack[2 * kStack];
  thread_local std::vector<int> heap;
  int* scratch = stack;
  const int need = 2 * n + std::max(seen_agents(), seen_landmarks());
  if (need > 2 * kStack) {
    heap.resize(static_cast<std::size_t>(need));
    scratch = heap.data();
  }
  int* candidates = scratch;
  int* chosen = scratch + n;
  for (int j = 0; j < n; ++j) candidates[j] = n + j;  // the landmarks
  int count = config_.landmark_neighbors
                  ? nearest(worlds, e, i, {candidates, static_cast<std::size_t>(n)},
                            config_.landmark_neighbors, chosen)
                  : n;
  const int* landmarks = config_.landmark_neighbors ? chosen : candidates;
  o = relative_positions(worlds, e, i, {landmarks, static_cast<std::size_t>(count)},
                         seen_landmarks(), o);
  int others = 0;
  for (int k = 0; k < n; ++k)
    if (k != i) candidates[others++] = k;
  count = config_.agent_neighbors
              ? nearest(worlds, e, i, {candidates, static_cast<std::size_t>(others)},
                        config_.agent_neighbors, chosen)
              : others;
  const int* agents = config_.agent_neighbors ? chosen : candidates;
  o = relative_positions(worlds, e, i, {agents, static_cast<std::size_t>(count)}, seen_agents(), o);
  std::fill_n(o, 2 * seen_agents(), 0.0f);  // the communication of silent agents (and padding)
}

void SpreadScenario::observe(const Worlds& worlds, int e, float* out) const {
  const int n = config_.agents;
  if (config_.agent_neighbors || config_.landmark_neighbors) {
    const int size = observation_size(0);
    for (int i = 0; i < n; ++i)
      observe_partial(worlds, e, i, out + static_cast<std::ptrdiff_t>(size) * i);
    return;
  }
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const double* vx = worlds.vxs(e);
  const double* vy = worlds.vys(e);
  for (int i = 0; i < n; ++i) {
    float* o = out + static_cast<std::ptrdiff_t>(6 * n) * i;
    const double x = px[i], y = py[i];
    *o++ = static_cast<float>(vx[i]);
    *o++ = static_cast<float>(vy[i]);
    *o++ = static_cast<float>(x);
    *o++ = static_cast<float>(y);
    for (int j = n; j < 2 * n; ++j) {  // landmarks
      *o++ = static_cast<float>(px[j] - x);
      *o++ = static_cast<float>(py[j] - y);
    }
    for (int k = 0; k < n; ++k) {
      if (k == i) continue;
      *o++ = static_cast<float>(px[k] - x);
      *o++ = static_cast<float>(py[k] - y);
    }
    std::fill_n(o, 2 * (n - 1), 0.0f);  // communication, always zero
  }
}

void SpreadScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int n = config_.agents;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  // min_i sqrt(s_i) = sqrt(min_i s_i): sqrt is correctly rounded, hence monotonic, so the
  // nearest agent's distance is the same number with one square root per landmark.
  double global = 0.0;
  for (int j = n; j < 2 * n; ++j) {
    double nearest = squared_distance(px[0], py[0], px[j], py[j]);
    for (int i = 1; i < n; ++i)
      nearest = std::min(nearest, squared_distance(px[i], py[i], px[j], py[j]));
    global -= std::sqrt(nearest);
  }
  // Collisions: each pair once (|p_k − p_i| is the same number both ways), sqrt(s) < 0.3 tested
  // as s < collision_square_ (the same answer for every s, see the constructor).
  int hits[64];
  std::vector<int> many;
  int* h = hits;
  if (n > 64) {
    many.assign(static_cast<std::size_t>(n), 0);
    h = many.data();
  } else {
    std::fill_n(hits, n, 0);
  }
  for (int i = 0; i < n; ++i) {
    for (int k = i + 1; k < n; ++k) {
      if (squared_distance(px[k], py[k], px[i], py[i]) < collision_square_) {
        ++h[i];
        ++h[k];
      }
    }
  }
  const double lambda = config_.local_ratio;
  const bool penalty = !config_.curriculum || worlds.stage() >= 1;  // stage 0: no collision term
  for (int i = 0; i < n; ++i) {
    if (!penalty) h[i] = 0;
    // MPE2 counts down from the integer 0 (rew = 0; rew -= 1.0 * hit): +0.0 without a hit,
    // which decides the sign of a zero reward when local_ratio is 1. (Written as a branch:
    // GCC folds `g + (0.0 - h)·λ` into `g − h·λ`, which is −0.0 there.)
    const double local = h[i] == 0 ? 0.0 : -static_cast<double>(h[i]);
    out[i] = global * (1 - lambda) + local * lambda;
  }
}

bool SpreadScenario::terminal(const Worlds& worlds, int e) const {
  if (!config_.terminate_on_success) return false;
  const int n = config_.agents;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int j = n; j < 2 * n; ++j) {
    double nearest = distance(px[0], py[0], px[j], py[j]);
    for (int i = 1; i < n; ++i) nearest = std::min(nearest, distance(px[i], py[i], px[j], py[j]));
    if (nearest >= kCaptureRadius) return false;
  }
  return true;
}

int SpreadScenario::collisions(const Worlds& worlds, int e, int agent) const {
  int hits = 0;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int k = 0; k < config_.agents; ++k)
    hits += k != agent && distance(px[k], py[k], px[agent], py[agent]) < kCollisionDistance;
  return hits;
}

}  // namespace coral::envs::mpe
