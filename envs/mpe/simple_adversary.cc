#include "envs/mpe/simple_adversary.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "envs/mpe/neighbours.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr int kAdversary = 0;  // MPE2's num_adversaries = 1, agent 0

// |a − b| as MPE2's np.sqrt(np.sum(np.square(a − b))) computes it for 2-vectors.
double distance(double ax, double ay, double bx, double by) {
  const double dx = ax - bx, dy = ay - by;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

AdversaryScenario::AdversaryScenario(AdversaryConfig config) : config_(config) {
  core::require(config_.good >= 1, "simple_adversary: N (good agents) must be at least 1");
  core::require(config_.max_cycles >= 1, "simple_adversary: max_cycles must be at least 1");
  core::require(config_.agent_neighbors >= 0,
                "simple_adversary: num_agent_neighbors must be positive (0 for all)");
  core::require(config_.landmark_neighbors >= 0,
                "simple_adversary: num_landmark_neighbors must be positive (0 for all)");
  world_.agents = config_.good + 1;
  world_.dim_c = 2;
  world_.memory_ints = 1;
  EntitySpec agent;
  agent.size = 0.15;
  agent.movable = true;
  agent.collide = false;
  agent.silent = true;
  EntitySpec landmark;
  landmark.size = 0.08;
  world_.entities.assign(static_cast<std::size_t>(world_.agents), agent);
  world_.entities.insert(world_.entities.end(), static_cast<std::size_t>(config_.good), landmark);
}

std::shared_ptr<const AdversaryScenario> simple_adversary(AdversaryConfig config) {
  return std::make_shared<const AdversaryScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_adversary(Options& options) {
  AdversaryConfig c;
  c.good = options.integer("N", 2, 1, 1000);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  c.agent_neighbors = options.optional_integer("num_agent_neighbors", 1, 1000).value_or(0);
  c.landmark_neighbors = options.optional_integer("num_landmark_neighbors", 1, 1000).value_or(0);
  return simple_adversary(c);
}

std::string AdversaryScenario::agent_name(int i) const {
  return i == kAdversary ? "adversary_0" : "agent_" + std::to_string(i - 1);
}

int AdversaryScenario::landmark_slots() const {
  return kept(config_.good, config_.landmark_neighbors);
}

int AdversaryScenario::agent_slots() const {
  return kept(config_.good, config_.agent_neighbors);  // the N other agents
}

int AdversaryScenario::observation_size(int i) const {
  return (i == kAdversary ? 0 : 2) + 2 * landmark_slots() + 2 * agent_slots();
}

std::vector<MemoryField> AdversaryScenario::memory() const { return {{"goal", true, 0, 1}}; }

void AdversaryScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  worlds.ints(e)[0] = static_cast<int>(rng.below(static_cast<std::uint64_t>(config_.good)));
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void AdversaryScenario::prepare(Worlds& worlds, int e) const {
  const int goal = worlds.ints(e)[0];
  if (goal < 0 || goal >= config_.good)
    throw core::Error("simple_adversary: memory.goal is " + std::to_string(goal) +
                      ", not a landmark's index (0.." + std::to_string(config_.good - 1) + ")");
}

void AdversaryScenario::observe(const Worlds& worlds, int e, float* out) const {
  const int agents = world_.agents, n = config_.good;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const int goal = agents + worlds.ints(e)[0];  // the goal's entity
  // Candidates and the chosen nearest ones; grown once per thread, then reused.
  thread_local std::vector<int> scratch;
  const auto need = static_cast<std::size_t>(2 * agents);
  if (scratch.size() < need) scratch.resize(need);
  int* candidates = scratch.data();
  int* chosen = candidates + agents;
  for (int i = 0; i < agents; ++i) {
    float* o = out + observation_offset(i);
    const double x = px[i], y = py[i];
    if (i != kAdversary) {  // the goal, private to the good agents and always observed
      *o++ = static_cast<float>(px[goal] - x);
      *o++ = static_cast<float>(py[goal] - y);
    }
    for (int j = 0; j < n; ++j) candidates[j] = agents + j;  // the landmarks
    int count = n;
    const int* seen = candidates;
    if (config_.landmark_neighbors) {
      count = nearest(worlds, e, i, {candidates, static_cast<std::size_t>(n)},
                      config_.landmark_neighbors, chosen);
      seen = chosen;
    }
    o = relative_positions(worlds, e, i, {seen, static_cast<std::size_t>(count)}, landmark_slots(),
                           o);
    int others = 0;
    for (int k = 0; k < agents; ++k)
      if (k != i) candidates[others++] = k;
    count = others;
    seen = candidates;
    if (config_.agent_neighbors) {
      count = nearest(worlds, e, i, {candidates, static_cast<std::size_t>(others)},
                      config_.agent_neighbors, chosen);
      seen = chosen;
    }
    relative_positions(worlds, e, i, {seen, static_cast<std::size_t>(count)}, agent_slots(), o);
  }
}

void AdversaryScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int agents = world_.agents;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const int goal = agents + worlds.ints(e)[0];
  const double gx = px[goal], gy = py[goal];
  // Σ over the adversaries from Python's integer 0: 0 + d is d (d ≥ +0, never −0.0).
  const double adversary = distance(px[kAdversary], py[kAdversary], gx, gy);
  // Python's min: the first least; equal distances are the same number, so any least.
  double nearest_good = distance(px[1], py[1], gx, gy);
  for (int i = 2; i < agents; ++i)
    nearest_good = std::min(nearest_good, distance(px[i], py[i], gx, gy));
  const double good = -nearest_good + adversary;
  out[kAdversary] = -adversary;
  for (int i = 1; i < agents; ++i) out[i] = good;
}

Colour AdversaryScenario::colour(const Worlds& worlds, int e, int m) const {
  const int agents = world_.agents;
  if (m == 0) return {0.85, 0.35, 0.35};
  if (m < agents) return {0.35, 0.35, 0.85};
  return m == agents + worlds.ints(e)[0] ? Colour{0.15, 0.65, 0.15} : Colour{0.15, 0.15, 0.15};
}

}  // namespace coral::envs::mpe
