#include "envs/mpe/collect_treasure.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kCollectorSize = 0.05, kDepositSize = 0.075, kTreasureSize = 0.025;
constexpr double kBound = 0.95;           // treasures appear in [−0.95, 0.95)²
constexpr double kRespawnProb = 1.0;      // MPE2's respawn_prob
constexpr double kDeadPosition = -999.0;  // where MPE2 puts a picked-up treasure
constexpr double kDeadKey = 1e6;          // MPE2's sort key of a dead treasure
constexpr double kTouchReward = 5.0;
constexpr double kShaping = 0.1;
constexpr int kMaxTypes = 6;  // MPE2's colour palette
constexpr int kInline = 64;   // entities whose observation's sort needs no heap

// Sorts order[0..n) by keys (Python's sorted: stable, by `<`) without allocating: insertion sort
// for short runs, then bottom-up merges through spare[0..n) (the left run first on equal keys).
void merge_sort_by(int* order, const double* keys, int n, int* spare) {
  constexpr int kRun = 16;
  for (int first = 0; first < n; first += kRun) {
    const int end = std::min(n, first + kRun);
    for (int k = first + 1; k < end; ++k) {
      const int item = order[k];
      int j = k;
      while (j > first && keys[item] < keys[order[j - 1]]) {
        order[j] = order[j - 1];
        --j;
      }
      order[j] = item;
    }
  }
  int* from = order;
  int* to = spare;
  for (int width = kRun; width < n; width *= 2) {
    for (int first = 0; first < n; first += 2 * width) {
      const int mid = std::min(n, first + width), end = std::min(n, first + 2 * width);
      int a = first, b = mid, out = first;
      while (a < mid && b < end) to[out++] = keys[from[b]] < keys[from[a]] ? from[b++] : from[a++];
      while (a < mid) to[out++] = from[a++];
      while (b < end) to[out++] = from[b++];
    }
    std::swap(from, to);
  }
  if (from != order) std::copy(from, from + n, order);
}

// Python's sorted for keys without NaN (a total order, where every stable sort agrees): each
// item's place is the count of items before it, so no branch depends on the keys (their order
// is random from one environment to the next). False, and nothing changed, if a key is NaN.
constexpr int kRanked = 16;
bool ranked_sort(int* order, const double* keys, int n, int* spare) {
  double k[kRanked];
  bool ordered = true;
  for (int a = 0; a < n; ++a) {
    k[a] = keys[order[a]];
    ordered = ordered && !std::isnan(k[a]);
  }
  if (!ordered) return false;
  for (int a = 0; a < n; ++a) {
    int place = 0;  // the items before a that are not larger, after a that are smaller
    for (int b = 0; b < a; ++b) place += static_cast<int>(k[b] <= k[a]);
    for (int b = a + 1; b < n; ++b) place += static_cast<int>(k[b] < k[a]);
    spare[place] = order[a];
  }
  std::copy(spare, spare + n, order);
  return true;
}

// Python's sorted without allocating: ranked_sort for a few keys, else merge_sort_by.
void stable_sort_by(int* order, const double* keys, int n, int* spare) {
  if (n <= kRanked && ranked_sort(order, keys, n, spare)) return;
  merge_sort_by(order, keys, n, spare);
}

// n floats of the one-hot of `hot` (none when hot is outside 0..n−1: MPE2's `arange(n) == None`).
float* one_hot(int hot, int n, float* o) {
  for (int k = 0; k < n; ++k) *o++ = k == hot ? 1.0f : 0.0f;
  return o;
}

}  // namespace

CollectTreasureScenario::CollectTreasureScenario(CollectTreasureConfig config) : config_(config) {
  core::require(config_.collectors >= 1, "collect_treasure: num_collectors must be >= 1");
  core::require(config_.deposits >= 1, "collect_treasure: num_deposits must be >= 1");
  core::require(config_.deposits <= kMaxTypes,
                "collect_treasure: at most 6 deposit types are supported (num_deposits)");
  core::require(config_.treasures >= 1, "collect_treasure: num_treasures must be >= 1");
  core::require(config_.max_cycles >= 1, "collect_treasure: max_cycles must be at least 1");
  world_.agents = config_.collectors + config_.deposits;
  world_.dim_c = 2;  // unused: every agent is silent
  world_.memory_ints = config_.collectors + 2 * config_.treasures;
  EntitySpec collector;
  collector.size = kCollectorSize;
  collector.mass = 1.0;
  collector.movable = true;
  collector.collide = false;
  collector.accel = 1.5;
  collector.max_speed = 1.0;
  collector.silent = true;
  EntitySpec deposit = collector;
  deposit.size = kDepositSize;
  deposit.mass = 2.25;
  EntitySpec treasure;
  treasure.size = kTreasureSize;
  treasure.movable = false;
  treasure.collide = false;
  world_.entities.assign(static_cast<std::size_t>(config_.collectors), collector);
  world_.entities.insert(world_.entities.end(), static_cast<std::size_t>(config_.deposits),
                         deposit);
  world_.entities.insert(world_.entities.end(), static_cast<std::size_t>(config_.treasures),
                         treasure);
}

std::shared_ptr<const CollectTreasureScenario> collect_treasure(CollectTreasureConfig config) {
  return std::make_shared<const CollectTreasureScenario>(config);
}

std::shared_ptr<const Scenario> make_collect_treasure(Options& options) {
  CollectTreasureConfig c;
  c.collectors = options.integer("num_collectors", 6, 1, 1000);
  c.deposits = options.integer("num_deposits", 2, 1, kMaxTypes);
  c.treasures = options.integer("num_treasures", 6, 1, 1000);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  return collect_treasure(c);
}

std::string CollectTreasureScenario::agent_name(int i) const {
  return i < config_.collectors ? "collector_" + std::to_string(i)
                                : "deposit_" + std::to_string(i - config_.collectors);
}

int CollectTreasureScenario::observation_size(int i) const {
  const int types = config_.deposits;
  const int others = world_.agents - 1;
  return 4 + (i < config_.collectors ? types : 0) + others * (4 + 2 * types) +
         config_.treasures * (2 + types);
}

std::vector<MemoryField> CollectTreasureScenario::memory() const {
  return {{"holding", true, holding_offset(), config_.collectors},
          {"type", true, type_offset(), config_.treasures},
          {"alive", true, alive_offset(), config_.treasures}};
}

double CollectTreasureScenario::distance(const Worlds& worlds, int e, int a, int b) const {
  // MPE2's np.sqrt(np.sum(np.square(p_a − p_b))): dx² + dy², the same number either way round.
  const double dx = worlds.xs(e)[a] - worlds.xs(e)[b];
  const double dy = worlds.ys(e)[a] - worlds.ys(e)[b];
  return std::sqrt(dx * dx + dy * dy);
}

bool CollectTreasureScenario::touching(const Worlds& worlds, int e, int a, int b) const {
  const auto& ents = world_.entities;
  return distance(worlds, e, a, b) <
         ents[static_cast<std::size_t>(a)].size + ents[static_cast<std::size_t>(b)].size;
}

void CollectTreasureScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  int* mem = worlds.ints(e);
  for (int i = 0; i < world_.agents; ++i) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, i, {x, y});
  }
  for (int c = 0; c < config_.collectors; ++c) mem[holding_offset() + c] = -1;
  for (int t = 0; t < config_.treasures; ++t) {
    mem[type_offset() + t] = rng.uniform_int(0, config_.deposits - 1);
    const double x = rng.uniform(-kBound, kBound);
    const double y = rng.uniform(-kBound, kBound);
    worlds.set_position(e, treasure_entity(t), {x, y});
    mem[alive_offset() + t] = 1;
  }
}

void CollectTreasureScenario::prepare(Worlds& worlds, int e) const {
  // A given start (a recorded episode's memory) must name types that exist.
  const int* mem = worlds.ints(e);
  const int types = config_.deposits;
  // `want` ends with the types' range when last_type is set.
  auto fail = [&](const char* field, int k, int value, const char* want, bool last_type) {
    throw core::Error("collect_treasure: memory." + std::string(field) + "[" + std::to_string(k) +
                      "] is " + std::to_string(value) + ", not " + want +
                      (last_type ? std::to_string(types - 1) : std::string()));
  };
  for (int c = 0; c < config_.collectors; ++c) {
    const int h = mem[holding_offset() + c];
    if (h < -1 || h >= types) fail("holding", c, h, "-1 (none) or a type 0..", true);
  }
  for (int t = 0; t < config_.treasures; ++t) {
    const int ty = mem[type_offset() + t], a = mem[alive_offset() + t];
    if (ty < 0 || ty >= types) fail("type", t, ty, "a type 0..", true);
    if (a != 0 && a != 1) fail("alive", t, a, "0 or 1", false);
  }
}

void CollectTreasureScenario::post_step(Worlds& worlds, int e, Draws& draws) const {
  int* mem = worlds.ints(e);
  int* holding = mem + holding_offset();
  int* type = mem + type_offset();
  int* alive = mem + alive_offset();
  for (int t = 0; t < config_.treasures; ++t) {
    const int m = treasure_entity(t);
    if (alive[t]) {
      for (int c = 0; c < config_.collectors; ++c) {
        if (holding[c] < 0 && touching(worlds, e, m, c)) {
          alive[t] = 0;
          holding[c] = type[t];
          worlds.set_position(e, m, {kDeadPosition, kDeadPosition});
          break;
        }
      }
    } else if (draws.uniform(0.0, 1.0) <= kRespawnProb) {
      const double x = draws.uniform(-kBound, kBound);
      const double y = draws.uniform(-kBound, kBound);
      worlds.set_position(e, m, {x, y});
      type[t] = draws.integer(config_.deposits);
      alive[t] = 1;
    }
  }
  // Delivery: the deposit of a type is the only one that takes it (MPE2 loops over all deposits
  // for the first whose d_i matches).
  for (int c = 0; c < config_.collectors; ++c)
    if (holding[c] >= 0 && touching(worlds, e, c, deposit_entity(holding[c]))) holding[c] = -1;
}

void CollectTreasureScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int* mem = worlds.ints(e);
  const int* holding = mem + holding_offset();
  const int* alive = mem + alive_offset();
  const int nc = config_.collectors;
  // MPE2's global term, rew = 0.0; rew += 5.0 per touch: collecting, then depositing.
  double collecting = 0.0;
  for (int t = 0; t < config_.treasures; ++t) {
    if (!alive[t]) continue;
    for (int c = 0; c < nc; ++c)
      if (holding[c] < 0 && touching(worlds, e, c, treasure_entity(t))) collecting += kTouchReward;
  }
  double depositing = 0.0;
  for (int d = 0; d < config_.deposits; ++d)
    for (int c = 0; c < nc; ++c)
      if (holding[c] == d && touching(worlds, e, c, deposit_entity(d))) depositing += kTouchReward;
  const double global = collecting + depositing;

  for (int c = 0; c < nc; ++c) {
    double rew = 0.0;
    for (int other = 0; other < nc; ++other)
      if (other != c && touching(worlds, e, c, other)) rew -= kTouchReward;
    if (holding[c] < 0) {
      bool any = false;
      double nearest = 0.0;
      for (int t = 0; t < config_.treasures; ++t) {
        if (!alive[t]) continue;
        const double d = distance(worlds, e, treasure_entity(t), c);
        if (!any || d < nearest) nearest = d;
        any = true;
      }
      if (any) rew -= kShaping * nearest;
    } else {
      rew -= kShaping * distance(worlds, e, deposit_entity(holding[c]), c);
    }
    out[c] = rew + global;
  }

  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int d = 0; d < config_.deposits; ++d) {
    const int self = deposit_entity(d);
    double rew = 0.0;
    bool any = false;
    double nearest = 0.0;
    for (int c = 0; c < nc; ++c) {
      if (holding[c] != d) continue;
      const double dist = distance(worlds, e, c, self);
      if (!any || dist < nearest) nearest = dist;
      any = true;
    }
    if (any) {
      rew -= kShaping * nearest;
    } else {
      // np.mean(axis=0) of the collectors' positions: summed in order, then divided (checked
      // against numpy 1.24); np.linalg.norm of a 2-vector: sqrt(dx·dx + dy·dy) (OpenBLAS's ddot
      // adds the two products without a fused multiply-add; checked likewise).
      double cx = px[0], cy = py[0];
      for (int c = 1; c < nc; ++c) {
        cx = cx + px[c];
        cy = cy + py[c];
      }
      cx = cx / nc;
      cy = cy / nc;
      const double dx = cx - px[self], dy = cy - py[self];
      rew -= kShaping * std::sqrt(dx * dx + dy * dy);
    }
    out[config_.collectors + d] = rew + global;
  }
}

void CollectTreasureScenario::observe_agent(const Worlds& worlds, int e, int i, float* o) const {
  const int na = world_.agents, nc = config_.collectors, types = config_.deposits;
  const int nt = config_.treasures;
  const int* mem = worlds.ints(e);
  const int* holding = mem + holding_offset();
  const int* type = mem + type_offset();
  const int* alive = mem + alive_offset();
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const double* vx = worlds.vxs(e);
  const double* vy = worlds.vys(e);
  const double x = px[i], y = py[i];
  *o++ = static_cast<float>(x);
  *o++ = static_cast<float>(y);
  *o++ = static_cast<float>(vx[i]);
  *o++ = static_cast<float>(vy[i]);
  if (i < nc) o = one_hot(holding[i], types, o);

  // Sort keys by entity index; order holds entity indices. On the stack for up to kInline
  // entities, else in buffers of the calling thread that grow once.
  double inline_keys[kInline];
  int inline_order[2 * kInline];
  double* keys = inline_keys;
  int* order = inline_order;
  int* spare = inline_order + kInline;
  const auto entities = static_cast<std::size_t>(worlds.entities());
  if (entities > static_cast<std::size_t>(kInline)) {
    thread_local std::vector<double> heap_keys;
    thread_local std::vector<int> heap_order;
    if (heap_keys.size() < entities) {
      heap_keys.resize(entities);
      heap_order.resize(2 * entities);
    }
    keys = heap_keys.data();
    order = heap_order.data();
    spare = order + entities;
  }

  int count = 0;
  for (int a = 0; a < na; ++a) {
    if (a == i) continue;
    keys[a] = distance(worlds, e, a, i);
    order[count++] = a;
  }
  stable_sort_by(order, keys, count, spare);
  for (int k = 0; k < count; ++k) {
    const int a = order[k];
    *o++ = static_cast<float>(px[a] - x);
    *o++ = static_cast<float>(py[a] - y);
    *o++ = static_cast<float>(vx[a]);
    *o++ = static_cast<float>(vy[a]);
    if (a < nc) {
      o = one_hot(-1, types, o);
      o = one_hot(holding[a], types, o);
    } else {
      o = one_hot(a - nc, types, o);
      o = one_hot(-1, types, o);
    }
  }

  for (int t = 0; t < nt; ++t) {
    const int m = treasure_entity(t);
    keys[m] = alive[t] ? distance(worlds, e, m, i) : kDeadKey;
    order[t] = m;
  }
  stable_sort_by(order, keys, nt, spare);
  for (int k = 0; k < nt; ++k) {
    const int m = order[k];
    const int t = m - treasure_entity(0);
    if (alive[t]) {
      *o++ = static_cast<float>(px[m] - x);
      *o++ = static_cast<float>(py[m] - y);
      o = one_hot(type[t], types, o);
    } else {
      o = one_hot(-1, 2 + types, o);  // zero padding
    }
  }
}

void CollectTreasureScenario::observe(const Worlds& worlds, int e, float* out) const {
  for (int i = 0; i < world_.agents; ++i) {
    observe_agent(worlds, e, i, out);
    out += observation_size(i);
  }
}

namespace {

// MPE2's palette of treasure types.
constexpr double kTypeColour[kMaxTypes][3] = {{0.212, 0.408, 0.776}, {0.945, 0.553, 0.000},
                                              {0.169, 0.627, 0.173}, {0.839, 0.149, 0.157},
                                              {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294}};

Colour type_colour(int type, double scale) {
  const double* c = kTypeColour[type];
  return {scale * c[0], scale * c[1], scale * c[2]};
}

}  // namespace

Colour CollectTreasureScenario::colour(const Worlds& worlds, int e, int m) const {
  const int* ints = worlds.ints(e);
  if (m < config_.collectors) {  // what it holds, darker, or light grey
    const int holding = ints[holding_offset() + m];
    return holding >= 0 ? type_colour(holding, 0.85) : Colour{0.85, 0.85, 0.85};
  }
  if (m < agents()) {  // deposit d: its type's colour × 0.35 (MPE2 scales after)
    const Colour c = type_colour(m - config_.collectors, 1.0);
    return {c.r * 0.35, c.g * 0.35, c.b * 0.35};
  }
  return type_colour(ints[type_offset() + m - agents()], 1.0);
}

bool CollectTreasureScenario::visible(const Worlds& worlds, int e, int m) const {
  return m < agents() || worlds.ints(e)[alive_offset() + m - agents()] != 0;
}

}  // namespace coral::envs::mpe
