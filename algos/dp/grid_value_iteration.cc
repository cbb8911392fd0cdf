#include "algos/dp/grid_value_iteration.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::algos::dp {

namespace {

/// The per-grid constants of a sweep.
struct Stencil {
  int rows, cols;
  double gamma, p_intended, p_side;  // p(a), and p((a+1)&3) = p((a+3)&3)
  double step_reward;
  const double* reward;          // reward on entering, per state
  const std::uint8_t* terminal;  // per state
};

/// The backed-up value of a cell from its four neighbours' values (v*) and entering rewards
/// (r*), directions in the thesis' order: 0 = +i (next row), 1 = +j, 2 = −i, 3 = −j.
/// With u_d = r_d + γ v_d and equal side probabilities p_s, the action values are
/// q_a = p_a u_a + p_s (u_{a+1} + u_{a+3}); actions a and a+2 share the side term, so their
/// maximum is max(p_a u_a, p_a u_{a+2}) + (p_s u_{a+1} + p_s u_{a+3}) (rounding is monotonic,
/// so taking the max first is exact): two maxima instead of four action values, and the
/// products p_a u, p_s u can be computed once per cell.
inline double combine_scaled(double a0, double a1, double a2, double a3, double b0, double b1,
                             double b2, double b3) {
  const double m02 = a0 < a2 ? a2 : a0, m13 = a1 < a3 ? a3 : a1;
  const double c02 = m02 + (b1 + b3), c13 = m13 + (b0 + b2);
  return c02 < c13 ? c13 : c02;
}

inline double combine(double pa, double ps, double u0, double u1, double u2, double u3) {
  return combine_scaled(pa * u0, pa * u1, pa * u2, pa * u3, ps * u0, ps * u1, ps * u2, ps * u3);
}

inline double backup(const Stencil& g, double r0, double v0, double r1, double v1, double r2,
                     double v2, double r3, double v3) {
  return combine(g.p_intended, g.p_side, r0 + g.gamma * v0, r1 + g.gamma * v1, r2 + g.gamma * v2,
                 r3 + g.gamma * v3);
}

/// Cells of the padded grid that need special treatment in a synchronous sweep.
struct SparseCells {
  const std::ptrdiff_t*
      special;  ///< padded indices whose entering reward differs from the step reward
  const double* special_reward;
  std::ptrdiff_t specials;
  const std::ptrdiff_t* terminal;  ///< padded indices of terminal cells, ascending
  std::ptrdiff_t terminals;
};

// The sweeps come in AVX-512, AVX2 and baseline clones, one chosen by the processor when the
// program is loaded (an ifunc resolver the dynamic loader runs). Under ThreadSanitizer there is one
// version only: the resolver would be instrumented too, and it runs before the sanitizer's runtime
// is up, so the program would crash as it loads. (Every clone gives the same bits.)
#if defined(__SANITIZE_THREAD__)
#define CORAL_SWEEP_CLONES
#else
#define CORAL_SWEEP_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

/// The synchronous sweep over a padded grid: (rows+2) × (cols+2) cells whose border holds copies
/// of the grid's edge cells, so that a move off the grid ("stay in place") reads the cell's own
/// value and every neighbour is a fixed offset away. Row by row, w = r + γ v (the backed-up
/// value of entering a cell; r is the step reward except at a few special cells) goes into a
/// ring of three rows, then the stencil runs over the row between its terminal cells. Only the
/// values and the new values stream through memory (both fit in L2 up to ~350×350), and the
/// loops are plain array code that the compiler vectorises (AVX-512 and AVX2 clones, chosen at
/// load time by the processor; no FMA contraction, so every clone gives the same bits).
/// Returns the largest change.
CORAL_SWEEP_CLONES double padded_sync_sweep(const Stencil& g, double step_reward,
                                            std::ptrdiff_t stride, const SparseCells& cells,
                                            const double* __restrict v, double* __restrict ring,
                                            double* __restrict out) {
  const double gamma = g.gamma, pa = g.p_intended, ps = g.p_side;
  const int rows = g.rows, cols = g.cols;
  std::ptrdiff_t next_special = 0, next_terminal = 0;
  auto entering_row = [&](int p) {  // w for padded row p into its ring slot
    double* w = ring + (p % 3) * stride;
    const double* vp = v + p * stride;
    for (std::ptrdiff_t j = 0; j < stride; ++j) w[j] = step_reward + gamma * vp[j];
    const std::ptrdiff_t end = (p + 1) * stride;
    for (; next_special < cells.specials && cells.special[next_special] < end; ++next_special) {
      const std::ptrdiff_t k = cells.special[next_special];
      w[k - p * stride] = cells.special_reward[next_special] + gamma * v[k];
    }
  };
  entering_row(0);
  entering_row(1);
  double delta = 0.0;
  for (int p = 1; p <= rows; ++p) {
    entering_row(p + 1);
    const double* __restrict wu = ring + ((p - 1) % 3) * stride;  // −i
    const double* __restrict wc = ring + (p % 3) * stride;
    const double* __restrict wd = ring + ((p + 1) % 3) * stride;  // +i
    const std::ptrdiff_t base = p * stride;
    std::ptrdiff_t j = 1;
    for (;;) {
      // Up to the next terminal cell of this row (or the row's end).
      std::ptrdiff_t stop = cols + 1;
      if (next_terminal < cells.terminals && cells.terminal[next_terminal] < base + stride) {
        stop = cells.terminal[next_terminal] - base;
      }
      for (std::ptrdiff_t c = j; c < stop; ++c) {
        const double value = combine(pa, ps, wd[c], wc[c + 1], wu[c], wc[c - 1]);
        out[base + c] = value;
        const double change = std::abs(value - v[base + c]);
        delta = delta < change ? change : delta;
      }
      if (stop > cols) break;
      out[base + stop] = 0.0;  // terminal: its value stays 0
      ++next_terminal;
      j = stop + 1;
    }
  }
  return delta;
}

/// The synchronous sweep for small grids (whose padded values fit in L1/L2): one flat loop for
/// w = r + γ v over the whole padded grid, scaled into p_a w and p_s w, then one flat stencil
/// loop over rows 1..R including the border columns (their results are overwritten when the
/// border is refreshed), with `keep` (1 for updated cells, 0 for terminal and border cells)
/// masking the largest change; terminal cells are reset to 0 afterwards. No per-row loop
/// overhead, which dominates on a 30×30 grid. Same arithmetic as `combine`.
CORAL_SWEEP_CLONES double flat_sync_sweep(const Stencil& g, std::ptrdiff_t stride,
                                          std::ptrdiff_t size, const SparseCells& cells,
                                          const double* __restrict keep, const double* __restrict v,
                                          double* __restrict scaled_a, double* __restrict scaled_s,
                                          double* __restrict out) {
  const double gamma = g.gamma, pa = g.p_intended, ps = g.p_side, step = g.step_reward;
  for (std::ptrdiff_t k = 0; k < size; ++k) {
    const double w = step + gamma * v[k];
    scaled_a[k] = pa * w;
    scaled_s[k] = ps * w;
  }
  for (std::ptrdiff_t n = 0; n < cells.specials; ++n) {
    const std::ptrdiff_t k = cells.special[n];
    const double w = cells.special_reward[n] + gamma * v[k];
    scaled_a[k] = pa * w;
    scaled_s[k] = ps * w;
  }
  double delta = 0.0;
  const std::ptrdiff_t begin = stride, end = size - stride;
  const double* __restrict A = scaled_a;
  const double* __restrict S = scaled_s;
  for (std::ptrdiff_t k = begin; k < end; ++k) {
    const double value = combine_scaled(A[k + stride], A[k + 1], A[k - stride], A[k - 1],
                                        S[k + stride], S[k + 1], S[k - stride], S[k - 1]);
    out[k] = value;
    const double change = std::abs(value - v[k]) * keep[k];
    delta = delta < change ? change : delta;
  }
  for (std::ptrdiff_t n = 0; n < cells.terminals; ++n) out[cells.terminal[n]] = 0.0;
  return delta;
}

/// A grid's values in the padded layout of `padded_sync_sweep`.
struct PaddedGrid {
  int rows, cols;
  std::ptrdiff_t stride;
  double step_reward;
  std::vector<double> values, scratch, ring;
  std::vector<std::ptrdiff_t> special, terminal;
  std::vector<double> special_reward;
  std::vector<std::uint8_t> is_terminal;
  bool flat;                               ///< small grid: use `flat_sync_sweep`
  std::vector<double> keep;                ///< flat only: 1 updated, 0 terminal or border
  std::vector<double> scaled_a, scaled_s;  ///< flat only: p_a w and p_s w for the padded grid

  PaddedGrid(const Stencil& g, const std::vector<double>& initial)
      : rows(g.rows), cols(g.cols), stride(g.cols + 2), step_reward(g.step_reward) {
    const std::size_t n = static_cast<std::size_t>(rows + 2) * stride;
    std::vector<double> reward(n, 0.0);
    values.assign(n, 0.0);
    is_terminal.assign(n, 0);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        const int s = i * cols + j;
        reward[at(i, j)] = g.reward[s];
        values[at(i, j)] = initial[s];
        is_terminal[at(i, j)] = g.terminal[s];
      }
    }
    refresh_border(reward);
    refresh_border(values);
    for (std::size_t k = 0; k < n; ++k) {
      const bool border = k < static_cast<std::size_t>(stride) || k >= n - stride ||
                          k % stride == 0 || k % stride == static_cast<std::size_t>(stride - 1);
      const bool corner_unused =
          border && (k < static_cast<std::size_t>(stride) || k >= n - stride) &&
          (k % stride == 0 || k % stride == static_cast<std::size_t>(stride - 1));
      if (!corner_unused && reward[k] != step_reward) {
        special.push_back(static_cast<std::ptrdiff_t>(k));
        special_reward.push_back(reward[k]);
      }
      if (is_terminal[k]) terminal.push_back(static_cast<std::ptrdiff_t>(k));
    }
    scratch = values;
    ring.assign(3 * static_cast<std::size_t>(stride), 0.0);
    flat = n <= 16384;
    if (flat) {
      keep.assign(n, 0.0);
      for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < cols; ++j) keep[at(i, j)] = is_terminal[at(i, j)] ? 0.0 : 1.0;
      }
      scaled_a.assign(n, 0.0);
      scaled_s.assign(n, 0.0);
    }
  }
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(i + 1) * stride + (j + 1); }
  /// Border cells copy their neighbouring edge cell.
  void refresh_border(std::vector<double>& a) const {
    for (int j = 0; j < cols; ++j) {
      a[at(-1, j)] = a[at(0, j)];
      a[at(rows, j)] = a[at(rows - 1, j)];
    }
    for (int i = 0; i < rows; ++i) {
      a[at(i, -1)] = a[at(i, 0)];
      a[at(i, cols)] = a[at(i, cols - 1)];
    }
  }
  double sweep(const Stencil& g) {
    const SparseCells cells{special.data(), special_reward.data(),
                            static_cast<std::ptrdiff_t>(special.size()), terminal.data(),
                            static_cast<std::ptrdiff_t>(terminal.size())};
    const double delta =
        flat ? flat_sync_sweep(g, stride, static_cast<std::ptrdiff_t>(values.size()), cells,
                               keep.data(), values.data(), scaled_a.data(), scaled_s.data(),
                               scratch.data())
             : padded_sync_sweep(g, step_reward, stride, cells, values.data(), ring.data(),
                                 scratch.data());
    values.swap(scratch);
    refresh_border(values);
    return delta;
  }
  void copy_out(std::vector<double>& out) const {
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        out[static_cast<std::size_t>(i) * cols + j] = values[at(i, j)];
      }
    }
  }
};

/// One in-place sweep (Gauss–Seidel): each new value is used at once, rows in order, j inner.
double in_place_sweep(const Stencil& g, double* values) {
  double delta = 0.0;
  const int R = g.rows, C = g.cols;
  for (int i = 0; i < R; ++i) {
    const int down_row = (i + 1 < R ? i + 1 : i) * C;  // +i
    const int up_row = (i > 0 ? i - 1 : i) * C;        // −i
    const int row = i * C;
    const double* vd = values + down_row;
    const double* vu = values + up_row;
    const double* vc = values + row;
    const double* rd = g.reward + down_row;
    const double* ru = g.reward + up_row;
    const double* rc = g.reward + row;
    const std::uint8_t* term = g.terminal + row;
    {
      double* out = values + row;
      for (int j = 0; j < C; ++j) {
        if (term[j]) continue;
        const int east = j + 1 < C ? j + 1 : j, west = j > 0 ? j - 1 : j;
        const double v =
            backup(g, rd[j], vd[j], rc[east], vc[east], ru[j], vu[j], rc[west], vc[west]);
        delta = std::max(delta, std::abs(v - out[j]));
        out[j] = v;
      }
    }
  }
  return delta;
}

struct GridData {
  std::vector<double> reward;
  std::vector<std::uint8_t> terminal;
};

GridData grid_data(const envs::GridWorld& world) {
  GridData d;
  const int n = world.num_states();
  d.reward.resize(n);
  d.terminal.resize(n);
  for (int s = 0; s < n; ++s) {
    d.reward[s] = world.reward_on_entering(s);
    d.terminal[s] = world.is_terminal(s);
  }
  return d;
}

Stencil make_stencil(const envs::GridWorld& world, const ValueIterationConfig& config,
                     const GridData& data) {
  if (!(config.gamma >= 0.0 && config.gamma <= 1.0))
    throw core::Error("DP: gamma must lie in [0, 1]");
  if (!(config.theta > 0.0)) throw core::Error("DP: theta must be positive");
  return {world.rows(),
          world.cols(),
          config.gamma,
          world.direction_probability(0),
          world.direction_probability(1),
          world.config().step_reward,
          data.reward.data(),
          data.terminal.data()};
}

double run_sweeps(const Stencil& g, const ValueIterationConfig& config, std::vector<double>& values,
                  int max_sweeps, bool stop_on_theta, int& done) {
  double delta = 0.0;
  done = 0;
  if (config.sweep == Sweep::kInPlace) {
    while (done < max_sweeps) {
      ++done;
      delta = in_place_sweep(g, values.data());
      if (stop_on_theta && delta < config.theta) break;
    }
    return delta;
  }
  PaddedGrid padded(g, values);
  while (done < max_sweeps) {
    ++done;
    delta = padded.sweep(g);
    if (stop_on_theta && delta < config.theta) break;
  }
  padded.copy_out(values);
  return delta;
}

}  // namespace

DpResult grid_value_iteration(const envs::GridWorld& world, const ValueIterationConfig& config) {
  const GridData data = grid_data(world);
  const Stencil g = make_stencil(world, config, data);
  DpResult result;
  result.values.assign(world.num_states(), 0.0);
  const double delta = run_sweeps(g, config, result.values, config.max_sweeps, true, result.sweeps);
  result.converged = delta < config.theta;
  const envs::GridWorldModel model(world);
  result.greedy_actions = greedy_actions(model, result.values, config.gamma);
  result.policy.num_actions = envs::kNumActions;
  result.policy.probabilities.assign(result.values.size() * envs::kNumActions, 0.0);
  for (std::size_t s = 0; s < result.values.size(); ++s) {
    if (result.greedy_actions[s] >= 0) {
      result.policy.probabilities[s * envs::kNumActions + result.greedy_actions[s]] = 1.0;
    }
  }
  return result;
}

double grid_value_sweeps(const envs::GridWorld& world, const ValueIterationConfig& config,
                         std::vector<double>& values, int sweeps) {
  const GridData data = grid_data(world);
  const Stencil g = make_stencil(world, config, data);
  values.resize(world.num_states(), 0.0);
  int done = 0;
  return run_sweeps(g, config, values, sweeps, false, done);
}

}  // namespace coral::algos::dp
