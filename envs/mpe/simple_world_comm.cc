#include "envs/mpe/simple_world_comm.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "envs/mpe/options.h"
#include "envs/mpe/simple_tag.h"

namespace coral::envs::mpe {

namespace {

constexpr double kAdversarySize = 0.075, kGoodSize = 0.045;
constexpr double kObstacleSize = 0.2, kFoodSize = 0.03, kForestSize = 0.3;
constexpr double kAdversaryAccel = 3.0, kGoodAccel = 4.0;
constexpr double kAdversaryMaxSpeed = 1.0, kGoodMaxSpeed = 1.3;
constexpr int kDimC = 4;
constexpr int kCatch = 5, kFood = 2;

// Who is in which forest: on the stack when few, else a per-thread buffer that only grows (no
// allocation once it has its size).
class Flags {
 public:
  explicit Flags(int need) {
    if (need > kStack) {
      thread_local std::vector<unsigned char> heap;
      if (heap.size() < static_cast<std::size_t>(need)) heap.resize(static_cast<std::size_t>(need));
      data_ = heap.data();
    }
  }
  unsigned char* data() { return data_; }

 private:
  static constexpr int kStack = 1024;
  unsigned char stack_[kStack];
  unsigned char* data_ = stack_;
};

}  // namespace

WorldCommScenario::WorldCommScenario(WorldCommConfig config) : config_(config) {
  core::require(config_.good >= 1, "simple_world_comm: num_good must be at least 1");
  core::require(config_.adversaries >= 0,
                "simple_world_comm: num_adversaries must not be negative");
  core::require(config_.obstacles >= 0, "simple_world_comm: num_obstacles must not be negative");
  core::require(config_.food >= 1, "simple_world_comm: num_food must be at least 1");
  core::require(config_.forests >= 0, "simple_world_comm: num_forests must not be negative");
  core::require(config_.max_cycles >= 1, "simple_world_comm: max_cycles must be at least 1");
  agents_ = config_.adversaries + config_.good;
  world_.agents = agents_;
  world_.dim_c = kDimC;
  for (int i = 0; i < agents_; ++i) {
    EntitySpec agent;
    agent.movable = true;
    agent.collide = true;
    agent.silent = i > 0;
    agent.size = adversary(i) ? kAdversarySize : kGoodSize;
    agent.accel = adversary(i) ? kAdversaryAccel : kGoodAccel;
    agent.max_speed = adversary(i) ? kAdversaryMaxSpeed : kGoodMaxSpeed;
    world_.entities.push_back(agent);
  }
  EntitySpec obstacle, food, forest;
  obstacle.size = kObstacleSize;
  obstacle.collide = true;
  food.size = kFoodSize;
  forest.size = kForestSize;
  auto& entities = world_.entities;
  entities.insert(entities.end(), static_cast<std::size_t>(config_.obstacles), obstacle);
  entities.insert(entities.end(), static_cast<std::size_t>(config_.food), food);
  entities.insert(entities.end(), static_cast<std::size_t>(config_.forests), forest);
}

std::shared_ptr<const WorldCommScenario> simple_world_comm(WorldCommConfig config) {
  return std::make_shared<const WorldCommScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_world_comm(Options& options) {
  // MPE2's raw_env(num_good, num_adversaries, num_obstacles, num_food, max_cycles, num_forests,
  // continuous_actions, render_mode, dynamic_rescaling, benchmark_data).
  WorldCommConfig c;
  c.good = options.integer("num_good", 2, 1, 1000);
  c.adversaries = options.integer("num_adversaries", 4, 0, 1000);
  c.obstacles = options.integer("num_obstacles", 1, 0, 1000);
  c.food = options.integer("num_food", 2, 1, 1000);
  c.forests = options.integer("num_forests", 2, 0, 1000);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  return simple_world_comm(c);
}

std::string WorldCommScenario::agent_name(int i) const {
  if (i == 0) return "leadadversary_0";
  return adversary(i) ? "adversary_" + std::to_string(i - 1)
                      : "agent_" + std::to_string(i - config_.adversaries);
}

int WorldCommScenario::observation_size(int i) const {
  const int landmarks = config_.obstacles + config_.food + config_.forests;
  const int prey_seen = config_.good - (adversary(i) ? 0 : 1);
  return 4 + 2 * landmarks + 2 * (agents_ - 1) + 2 * prey_seen + config_.forests +
         (predator_view(i) ? kDimC : 0);
}

void WorldCommScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then obstacles, food, forests
    const double bound = m < agents_ ? 1.0 : 0.9;
    const double x = rng.uniform(-bound, bound);
    const double y = rng.uniform(-bound, bound);
    worlds.set_position(e, m, {x, y});
  }
}

double WorldCommScenario::distance(const Worlds& worlds, int e, int a, int b) const {
  const double dx = worlds.xs(e)[a] - worlds.xs(e)[b], dy = worlds.ys(e)[a] - worlds.ys(e)[b];
  return std::sqrt(dx * dx + dy * dy);
}

bool WorldCommScenario::touch(const Worlds& worlds, int e, int a, int b) const {
  const auto& entities = world_.entities;
  return distance(worlds, e, a, b) <
         entities[static_cast<std::size_t>(a)].size + entities[static_cast<std::size_t>(b)].size;
}

void WorldCommScenario::observe_agent(const Worlds& worlds, int e, int i,
                                      const unsigned char* inside, float* o) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const double* vx = worlds.vxs(e);
  const double* vy = worlds.vys(e);
  const int n = agents_, forests = config_.forests;
  const unsigned char* mine = inside + static_cast<std::ptrdiff_t>(i) * (forests + 1);
  const bool leader = i == 0;
  *o++ = static_cast<float>(vx[i]);
  *o++ = static_cast<float>(vy[i]);
  *o++ = static_cast<float>(px[i]);
  *o++ = static_cast<float>(py[i]);
  for (int m = n; m < worlds.entities(); ++m) {  // obstacles, food, forests
    *o++ = static_cast<float>(px[m] - px[i]);
    *o++ = static_cast<float>(py[m] - py[i]);
  }
  // Whether i sees k: a forest they share, neither in any forest, or i the leader.
  auto sees = [&](int k) {
    const unsigned char* theirs = inside + static_cast<std::ptrdiff_t>(k) * (forests + 1);
    for (int f = 0; f < forests; ++f)
      if (mine[f] && theirs[f]) return true;
    return (!mine[forests] && !theirs[forests]) || leader;
  };
  for (int k = 0; k < n; ++k) {
    if (k == i) continue;
    const bool seen = sees(k);
    *o++ = seen ? static_cast<float>(px[k] - px[i]) : 0.0f;
    *o++ = seen ? static_cast<float>(py[k] - py[i]) : 0.0f;
  }
  auto velocities = [&] {
    for (int k = 0; k < n; ++k) {
      if (k == i || adversary(k)) continue;
      const bool seen = sees(k);
      *o++ = seen ? static_cast<float>(vx[k]) : 0.0f;
      *o++ = seen ? static_cast<float>(vy[k]) : 0.0f;
    }
  };
  auto flags = [&] {
    for (int f = 0; f < forests; ++f) *o++ = mine[f] ? 1.0f : -1.0f;
  };
  if (predator_view(i)) {
    velocities();
    flags();
    const double* c = worlds.comm(e, 0);  // the leader's words
    for (int q = 0; q < kDimC; ++q) *o++ = static_cast<float>(c[q]);
  } else {
    flags();
    velocities();
  }
}

void WorldCommScenario::observe(const Worlds& worlds, int e, float* out) const {
  // Per agent: in forest f (forests numbers), then in any forest.
  const int forests = config_.forests;
  Flags flags(agents_ * (forests + 1));
  unsigned char* inside = flags.data();
  for (int a = 0; a < agents_; ++a) {
    unsigned char* row = inside + static_cast<std::ptrdiff_t>(a) * (forests + 1);
    row[forests] = 0;
    for (int f = 0; f < forests; ++f) {
      row[f] = touch(worlds, e, a, first_forest() + f);
      row[forests] |= row[f];
    }
  }
  for (int i = 0; i < agents_; ++i)
    observe_agent(worlds, e, i, inside, out + observation_offset(i));
}

void WorldCommScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int adversaries = config_.adversaries;
  for (int i = 0; i < agents_; ++i) {
    double rew = 0;  // MPE2's integer 0: the first subtraction of a float gives the same number
    if (adversary(i)) {
      double nearest = distance(worlds, e, adversaries, i);  // MPE2: a − agent, squared alike
      for (int g = adversaries + 1; g < agents_; ++g)
        nearest = std::min(nearest, distance(worlds, e, g, i));
      rew -= 0.1 * nearest;
      for (int g = adversaries; g < agents_; ++g)
        for (int a = 0; a < adversaries; ++a)
          if (touch(worlds, e, g, a)) rew += kCatch;
    } else {
      for (int a = 0; a < adversaries; ++a)
        if (touch(worlds, e, a, i)) rew -= kCatch;
      rew -= 2 * tag_bound(std::fabs(worlds.xs(e)[i]));
      rew -= 2 * tag_bound(std::fabs(worlds.ys(e)[i]));
      const int food = first_food(), foods = config_.food;
      for (int f = food; f < food + foods; ++f)
        if (touch(worlds, e, i, f)) rew += kFood;
      double nearest = distance(worlds, e, food, i);  // MPE2: food − agent
      for (int f = food + 1; f < food + foods; ++f)
        nearest = std::min(nearest, distance(worlds, e, f, i));
      rew -= 0.05 * nearest;
    }
    out[i] = rew;
  }
}

int WorldCommScenario::collisions(const Worlds& worlds, int e, int agent) const {
  if (!adversary(agent)) return 0;
  int hits = 0;
  for (int g = config_.adversaries; g < agents_; ++g) hits += touch(worlds, e, g, agent);
  return hits;
}

Colour WorldCommScenario::colour(const Worlds&, int, int m) const {
  if (m < agents_) {
    Colour c = adversary(m) ? Colour{0.95, 0.45, 0.45} : Colour{0.45, 0.95, 0.45};
    if (m == 0) c = {c.r - 0.3, c.g - 0.3, c.b - 0.3};
    return c;
  }
  if (m >= first_forest()) return {0.6, 0.9, 0.6};
  if (m >= first_food()) return {0.15, 0.15, 0.65};
  return {0.25, 0.25, 0.25};
}

}  // namespace coral::envs::mpe
