#include "envs/mpe/simple_tag.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "envs/mpe/neighbours.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kAdversarySize = 0.075, kGoodSize = 0.05, kObstacleSize = 0.2;
constexpr double kAdversaryAccel = 3.0, kGoodAccel = 4.0;
constexpr double kAdversaryMaxSpeed = 1.0, kGoodMaxSpeed = 1.3;
constexpr int kReward = 10;

// Integers for the neighbour lists: on the stack when few, else a per-thread buffer that only
// grows (no allocation once it has its size).
class Scratch {
 public:
  explicit Scratch(int need) {
    if (need > kStack) {
      thread_local std::vector<int> heap;
      if (heap.size() < static_cast<std::size_t>(need)) heap.resize(static_cast<std::size_t>(need));
      data_ = heap.data();
    }
  }
  int* data() { return data_; }

 private:
  static constexpr int kStack = 256;
  int stack_[kStack];
  int* data_ = stack_;
};

}  // namespace

double tag_bound(double x) {
  if (x < 0.9) return 0.0;
  if (x < 1.0) return (x - 0.9) * 10;
  return std::min(std::exp(2 * x - 2), 10.0);  // Python's min: the first unless 10 is less
}

TagScenario::TagScenario(TagConfig config) : config_(config) {
  core::require(config_.good >= 0, "simple_tag: num_good must not be negative");
  core::require(config_.adversaries >= 0, "simple_tag: num_adversaries must not be negative");
  core::require(config_.good + config_.adversaries >= 1,
                "simple_tag: num_good + num_adversaries must be at least 1");
  core::require(config_.obstacles >= 0, "simple_tag: num_obstacles must not be negative");
  core::require(config_.max_cycles >= 1, "simple_tag: max_cycles must be at least 1");
  core::require(config_.agent_neighbors >= 0,
                "simple_tag: num_agent_neighbors must be positive (0 for all)");
  core::require(config_.landmark_neighbors >= 0,
                "simple_tag: num_landmark_neighbors must be positive (0 for all)");
  agents_ = config_.adversaries + config_.good;
  world_.agents = agents_;
  world_.dim_c = 2;
  for (int i = 0; i < agents_; ++i) {
    EntitySpec agent;
    agent.movable = true;
    agent.collide = true;
    agent.silent = true;
    agent.size = adversary(i) ? kAdversarySize : kGoodSize;
    agent.accel = adversary(i) ? kAdversaryAccel : kGoodAccel;
    agent.max_speed = adversary(i) ? kAdversaryMaxSpeed : kGoodMaxSpeed;
    world_.entities.push_back(agent);
  }
  EntitySpec obstacle;
  obstacle.size = kObstacleSize;
  obstacle.collide = true;
  world_.entities.insert(world_.entities.end(), static_cast<std::size_t>(config_.obstacles),
                         obstacle);
}

std::shared_ptr<const TagScenario> simple_tag(TagConfig config) {
  return std::make_shared<const TagScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_tag(Options& options) {
  TagConfig c;
  c.good = options.integer("num_good", 1, 0, 1000);
  c.adversaries = options.integer("num_adversaries", 3, 0, 1000);
  c.obstacles = options.integer("num_obstacles", 2, 0, 1000);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  c.curriculum = options.flag("curriculum", false);
  c.terminate_on_success = options.flag("terminate_on_success", false);
  c.agent_neighbors = options.optional_integer("num_agent_neighbors", 1, 1000).value_or(0);
  c.landmark_neighbors = options.optional_integer("num_landmark_neighbors", 1, 1000).value_or(0);
  if (c.good + c.adversaries < 1)
    throw core::Error("simple_tag_v3: options num_good and num_adversaries are both 0",
                      "the world needs at least one agent");
  return simple_tag(c);
}

std::string TagScenario::agent_name(int i) const {
  return adversary(i) ? "adversary_" + std::to_string(i)
                      : "agent_" + std::to_string(i - config_.adversaries);
}

int TagScenario::observation_size(int i) const {
  const int landmarks = kept(config_.obstacles, config_.landmark_neighbors);
  const int others = kept(agents_ - 1, config_.agent_neighbors);
  const int velocities =
      config_.agent_neighbors ? config_.agent_neighbors : config_.good - (adversary(i) ? 0 : 1);
  return 4 + 2 * landmarks + 2 * others + 2 * velocities;
}

void TagScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then obstacles
    const double bound = m < agents_ ? 1.0 : 0.9;
    const double x = rng.uniform(-bound, bound);
    const double y = rng.uniform(-bound, bound);
    worlds.set_position(e, m, {x, y});
  }
}

void TagScenario::prepare(Worlds& worlds, int e) const {
  if (!config_.curriculum) return;
  const double f = kStageFactor[std::clamp(worlds.stage(), 0, 2)];
  for (int i = config_.adversaries; i < agents_; ++i)
    worlds.set_motion(e, i, kGoodAccel * f, kGoodMaxSpeed * f);
}

bool TagScenario::touch(const Worlds& worlds, int e, int a, int b) const {
  const double dx = worlds.xs(e)[a] - worlds.xs(e)[b], dy = worlds.ys(e)[a] - worlds.ys(e)[b];
  const auto& entities = world_.entities;
  return std::sqrt(dx * dx + dy * dy) <
         entities[static_cast<std::size_t>(a)].size + entities[static_cast<std::size_t>(b)].size;
}

void TagScenario::observe_agent(const Worlds& worlds, int e, int i, float* o) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const double* vx = worlds.vxs(e);
  const double* vy = worlds.vys(e);
  const int n = agents_, l = config_.obstacles;
  const int ka = config_.agent_neighbors, kl = config_.landmark_neighbors;
  *o++ = static_cast<float>(vx[i]);
  *o++ = static_cast<float>(vy[i]);
  *o++ = static_cast<float>(px[i]);
  *o++ = static_cast<float>(py[i]);
  Scratch scratch(std::max(n, l) + std::max(std::min(ka, n), std::min(kl, l)));
  int* candidates = scratch.data();
  int* chosen = candidates + std::max(n, l);
  // The obstacles.
  for (int j = 0; j < l; ++j) candidates[j] = n + j;
  int count = l;
  const int* seen = candidates;
  if (kl) {
    count = nearest(worlds, e, i, {candidates, static_cast<std::size_t>(l)}, kl, chosen);
    seen = chosen;
  }
  o = relative_positions(worlds, e, i, {seen, static_cast<std::size_t>(count)}, kept(l, kl), o);
  // The other agents' positions, then the prey's velocities.
  int others = 0;
  for (int k = 0; k < n; ++k)
    if (k != i) candidates[others++] = k;
  if (!ka) {
    o = relative_positions(worlds, e, i, {candidates, static_cast<std::size_t>(others)}, others, o);
    for (int q = 0; q < others; ++q) {
      const int k = candidates[q];
      if (adversary(k)) continue;
      *o++ = static_cast<float>(vx[k]);
      *o++ = static_cast<float>(vy[k]);
    }
    return;
  }
  count = nearest(worlds, e, i, {candidates, static_cast<std::size_t>(others)}, ka, chosen);
  o = relative_positions(worlds, e, i, {chosen, static_cast<std::size_t>(count)}, ka, o);
  for (int q = 0; q < count; ++q) {
    const int k = chosen[q];
    *o++ = adversary(k) ? 0.0f : static_cast<float>(vx[k]);
    *o++ = adversary(k) ? 0.0f : static_cast<float>(vy[k]);
  }
  std::fill_n(o, 2 * (ka - count), 0.0f);
}

void TagScenario::observe(const Worlds& worlds, int e, float* out) const {
  for (int i = 0; i < agents_; ++i) observe_agent(worlds, e, i, out + observation_offset(i));
}

void TagScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int adversaries = config_.adversaries;
  // A predator's reward counts every touching (prey, predator) pair: the same for all of them.
  int catches = 0;
  for (int g = adversaries; g < agents_; ++g)
    for (int a = 0; a < adversaries; ++a) catches += touch(worlds, e, g, a);
  for (int a = 0; a < adversaries; ++a) out[a] = static_cast<double>(kReward * catches);
  for (int g = adversaries; g < agents_; ++g) {
    // MPE2: rew = 0 (an integer); rew -= 10 per predator touching; rew -= bound(|x|), bound(|y|).
    double rew = 0;
    for (int a = 0; a < adversaries; ++a)
      if (touch(worlds, e, a, g)) rew -= kReward;
    rew -= tag_bound(std::fabs(worlds.xs(e)[g]));
    rew -= tag_bound(std::fabs(worlds.ys(e)[g]));
    out[g] = rew;
  }
}

bool TagScenario::terminal(const Worlds& worlds, int e) const {
  if (!config_.terminate_on_success) return false;
  for (int g = config_.adversaries; g < agents_; ++g) {
    bool caught = false;
    for (int a = 0; a < config_.adversaries && !caught; ++a) caught = touch(worlds, e, g, a);
    if (!caught) return false;
  }
  return true;
}

int TagScenario::collisions(const Worlds& worlds, int e, int agent) const {
  if (!adversary(agent)) return 0;
  int hits = 0;
  for (int g = config_.adversaries; g < agents_; ++g) hits += touch(worlds, e, g, agent);
  return hits;
}

Colour TagScenario::colour(const Worlds&, int, int m) const {
  if (m >= agents_) return {0.25, 0.25, 0.25};
  return adversary(m) ? Colour{0.85, 0.35, 0.35} : Colour{0.35, 0.85, 0.35};
}

}  // namespace coral::envs::mpe
