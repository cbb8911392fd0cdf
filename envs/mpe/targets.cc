#include "envs/mpe/targets.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr double kSuccessDistance = 0.05;  // MPE2's DIST_THRESHOLD
constexpr double kClipHigh = 2.0;
constexpr int kMaxAgents = 1000;

// numpy's pairwise_sum of a block.
double pairwise(const double* a, int n) {
  if (n < 8) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += a[i];
    return sum;
  }
  if (n <= 128) {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = a[j];
    int i = 8;
    for (; i < n - n % 8; i += 8)
      for (int j = 0; j < 8; ++j) r[j] += a[i + j];
    double sum = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) sum += a[i];
    return sum;
  }
  int half = n / 2;
  half -= half % 8;
  return pairwise(a, half) + pairwise(a + half, n - half);
}

// Every permutation of 0 … N − 1, in lexicographic order.
template <int N>
constexpr auto permutations() {
  constexpr int count = [] {
    int f = 1;
    for (int k = 2; k <= N; ++k) f *= k;
    return f;
  }();
  std::array<std::array<signed char, N>, count> out{};
  std::array<signed char, N> p{};
  for (int k = 0; k < N; ++k) p[k] = static_cast<signed char>(k);
  for (auto& row : out) {
    row = p;
    std::next_permutation(p.begin(), p.end());
  }
  return out;
}

// The optimum of an N × N table by trying every assignment, when it is clear: every cost
// finite and the second best at least kClear·(1 + the largest cost) more. Then it is scipy's
// answer too (scipy's is optimal up to its rounding, some 1e-15 of the costs); otherwise false
// and the caller runs the augmenting paths.
template <int N>
bool clear_optimum(const double* costs, int* column_of_row) {
  static constexpr auto kOrders = permutations<N>();
  constexpr double kClear = 1e-9;
  double largest = 0;
  for (int k = 0; k < N * N; ++k) {
    if (!std::isfinite(costs[k])) return false;
    largest = std::max(largest, std::fabs(costs[k]));
  }
  // Every assignment's sum, padded to lanes of 4 with +inf; the least in 4 independent lanes
  // (no chain of dependent comparisons); clear when no other sum is within the margin of it.
  constexpr std::size_t kCount = kOrders.size(), kPadded = (kCount + 3) / 4 * 4;
  double sums[kPadded];
  for (std::size_t q = 0; q < kCount; ++q) {
    double sum = 0;
    for (int r = 0; r < N; ++r) sum += costs[r * N + kOrders[q][static_cast<std::size_t>(r)]];
    sums[q] = sum;
  }
  for (std::size_t q = kCount; q < kPadded; ++q) sums[q] = std::numeric_limits<double>::infinity();
  double lanes[4] = {sums[0], sums[1], sums[2], sums[3]};
  for (std::size_t q = 4; q < kPadded; q += 4)
    for (std::size_t l = 0; l < 4; ++l) lanes[l] = std::min(lanes[l], sums[q + l]);
  const double best = std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
  const double within = best + kClear * (1 + largest);
  int near = 0;
  std::size_t pick = 0;
  for (std::size_t q = 0; q < kCount; ++q) {
    near += sums[q] <= within;
    pick = sums[q] == best ? q : pick;
  }
  if (near != 1) return false;
  for (int r = 0; r < N; ++r) column_of_row[r] = kOrders[pick][static_cast<std::size_t>(r)];
  return true;
}

}  // namespace

void assign_like_scipy(const double* costs, int n, int* column_of_row, const AssignmentWork& w) {
  using Tried = bool (*)(const double*, int*);
  static constexpr Tried kTried[] = {clear_optimum<1>, clear_optimum<2>, clear_optimum<3>,
                                     clear_optimum<4>};
  if (n >= 1 && n <= 4 && kTried[n - 1](costs, column_of_row)) return;
  assign_by_augmenting_paths(costs, n, column_of_row, w);
}

void assign_by_augmenting_paths(const double* costs, int n, int* column_of_row,
                                const AssignmentWork& w) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    w.u[k] = 0.0;
    w.v[k] = 0.0;
    w.path[k] = -1;
    w.col_of_row[k] = -1;
    w.row_of_col[k] = -1;
  }
  for (int row = 0; row < n; ++row) {
    // One shortest augmenting path from `row` (Dijkstra over the reduced costs).
    for (int k = 0; k < n; ++k) {
      w.remaining[k] = n - 1 - k;
      w.shortest[k] = kInf;
      w.row_seen[k] = 0;
      w.col_seen[k] = 0;
    }
    int left = n, i = row, sink = -1;
    double reached = 0;
    while (sink < 0) {
      w.row_seen[i] = 1;
      int pick = -1;
      double lowest = kInf;
      const double* c = costs + static_cast<std::ptrdiff_t>(i) * n;
      for (int k = 0; k < left; ++k) {
        const int j = w.remaining[k];
        const double r = reached + c[j] - w.u[i] - w.v[j];
        if (r < w.shortest[j]) {
          w.path[j] = i;
          w.shortest[j] = r;
        }
        if (w.shortest[j] < lowest || (w.shortest[j] == lowest && w.row_of_col[j] < 0)) {
          lowest = w.shortest[j];
          pick = k;
        }
      }
      reached = lowest;
      if (!(reached < kInf)) throw core::Error("assignment: a cost is not finite");
      const int j = w.remaining[pick];
      if (w.row_of_col[j] < 0) {
        sink = j;
      } else {
        i = w.row_of_col[j];
      }
      w.col_seen[j] = 1;
      w.remaining[pick] = w.remaining[--left];
    }
    // The dual update, then the path's augmentation.
    w.u[row] += reached;
    for (int k = 0; k < n; ++k)
      if (w.row_seen[k] && k != row) w.u[k] += reached - w.shortest[w.col_of_row[k]];
    for (int j = 0; j < n; ++j)
      if (w.col_seen[j]) w.v[j] -= reached - w.shortest[j];
    for (int j = sink;;) {
      const int r = w.path[j];
      w.row_of_col[j] = r;
      const int previous = w.col_of_row[r];
      w.col_of_row[r] = j;
      j = previous;
      if (r == row) break;
    }
  }
  for (int k = 0; k < n; ++k) column_of_row[k] = w.col_of_row[k];
}

namespace {

// Points `work` at 3n doubles, 4n ints and 2n flags.
AssignmentWork work_in(double* reals, int* ints, char* flags, int n) {
  return {reals,        reals + n,    reals + 2 * n, ints,     ints + n,
          ints + 2 * n, ints + 3 * n, flags,         flags + n};
}

}  // namespace

void ScipyAssignment::solve(const double* costs, int n, int* column_of_row) {
  const auto size = static_cast<std::size_t>(n);
  if (reals_.size() < 3 * size) reals_.resize(3 * size);
  if (ints_.size() < 4 * size) ints_.resize(4 * size);
  if (flags_.size() < 2 * size) flags_.resize(2 * size);
  assign_like_scipy(costs, n, column_of_row,
                    work_in(reals_.data(), ints_.data(), flags_.data(), n));
}

double numpy_sum(const double* a, int n) { return pairwise(a, n); }

TargetMatcher::TargetMatcher(int n) : n_(n) {
  if (n <= kInline) {
    targets_ = inline_targets_;
    distances_ = inline_distances_;
    clipped_ = inline_reals_ + 3 * kInline;
    column_ = inline_ints_ + 4 * kInline;
    work_ = work_in(inline_reals_, inline_ints_, inline_flags_, n);
    return;
  }
  struct Heap {
    std::vector<Vec2> targets;
    std::vector<double> distances, reals;
    std::vector<int> ints;
    std::vector<char> flags;
  };
  thread_local Heap heap;
  const auto size = static_cast<std::size_t>(n);
  if (heap.targets.size() < size) {
    heap.targets.resize(size);
    heap.distances.resize(size * size);
    heap.reals.resize(4 * size);
    heap.ints.resize(5 * size);
    heap.flags.resize(2 * size);
  }
  targets_ = heap.targets.data();
  distances_ = heap.distances.data();
  clipped_ = heap.reals.data() + 3 * size;
  column_ = heap.ints.data() + 4 * size;
  work_ = work_in(heap.reals.data(), heap.ints.data(), heap.flags.data(), n);
}

Matching TargetMatcher::match(const Worlds& worlds, int e) {
  const int n = n_;
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const double dx = px[i] - targets_[k].x, dy = py[i] - targets_[k].y;
      distances_[static_cast<std::ptrdiff_t>(i) * n + k] = std::sqrt(dx * dx + dy * dy);
    }
  }
  assign_like_scipy(distances_, n, column_, work_);
  Matching m;
  m.success = true;
  for (int i = 0; i < n; ++i) {
    const double d = distances_[static_cast<std::ptrdiff_t>(i) * n + column_[i]];
    m.success = m.success && d < kSuccessDistance;
    // np.clip(d, 0, 2): max(d, 0) then min(., 2), as numpy compares (d > 0 ? d : 0).
    const double low = d > 0.0 ? d : 0.0;
    clipped_[i] = low < kClipHigh ? low : kClipHigh;
  }
  m.reward = -(numpy_sum(clipped_, n) / n);
  return m;
}

TargetsConfig read_targets_config(Options& options) {
  TargetsConfig c;
  c.agents = options.integer("N", 4, 1, kMaxAgents);
  const auto common = options.common();
  c.max_cycles = common.max_cycles;
  c.continuous_actions = common.continuous_actions;
  c.terminate_on_success = options.flag("terminate_on_success", false);
  return c;
}

TargetScenario::TargetScenario(TargetsConfig config, const char* scenario) : config_(config) {
  core::require(config_.agents >= 1, std::string(scenario) + ": N must be at least 1");
  core::require(config_.max_cycles >= 1, std::string(scenario) + ": max_cycles must be at least 1");
}

Matching TargetScenario::evaluate(const Worlds& worlds, int e) const {
  TargetMatcher matcher(config_.agents);
  targets(worlds, e, matcher.targets());
  return matcher.match(worlds, e);
}

void TargetScenario::observe(const Worlds& worlds, int e, float* out) const {
  const int n = config_.agents, m = n + landmarks();
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  for (int i = 0; i < n; ++i) {
    *out++ = static_cast<float>(worlds.vxs(e)[i]);
    *out++ = static_cast<float>(worlds.vys(e)[i]);
    *out++ = static_cast<float>(px[i]);
    *out++ = static_cast<float>(py[i]);
    for (int j = n; j < m; ++j) {
      *out++ = static_cast<float>(px[j] - px[i]);
      *out++ = static_cast<float>(py[j] - py[i]);
    }
  }
}

void TargetScenario::reward(const Worlds& worlds, int e, double* out) const {
  // SimpleEnv with local_ratio 0: global · (1 − 0) + 0.0 · 0 (scenario.reward is 0.0).
  const double shared = evaluate(worlds, e).reward + 0.0;
  for (int i = 0; i < config_.agents; ++i) out[i] = shared;
}

bool TargetScenario::terminal(const Worlds& worlds, int e) const {
  // MPE2 tests the distances its reward matched at this step; the same numbers again.
  return config_.terminate_on_success && evaluate(worlds, e).success;
}

}  // namespace coral::envs::mpe
