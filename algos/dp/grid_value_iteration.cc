#include "algos/dp/grid_value_iteration.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::algos::dp {

namespace {

/// The per-grid constants of a sweep.
struct Stencil {
  int rows, cols;
  double gamma, p_intended, p_side_left, p_side_right;  // p(a), p((a+1)&3), p((a+3)&3)
  const double* reward;         // reward on entering, per state
  const std::uint8_t* terminal; // per state
};

/// The backed-up value of a cell from its four neighbours' values (v*) and entering rewards
/// (r*), directions in the thesis' order: 0 = +i (next row), 1 = +j, 2 = −i, 3 = −j. The
/// arithmetic mirrors `action_value`: Σ_k p_k (r_k + γ v_k) over k = a, a+1, a+3.
inline double backup(const Stencil& g, double r0, double v0, double r1, double v1, double r2,
                     double v2, double r3, double v3) {
  const double u0 = r0 + g.gamma * v0, u1 = r1 + g.gamma * v1;
  const double u2 = r2 + g.gamma * v2, u3 = r3 + g.gamma * v3;
  const double pa = g.p_intended, pl = g.p_side_left, pr = g.p_side_right;
  const double q0 = pa * u0 + pl * u1 + pr * u3;
  const double q1 = pa * u1 + pl * u2 + pr * u0;
  const double q2 = pa * u2 + pl * u3 + pr * u1;
  const double q3 = pa * u3 + pl * u0 + pr * u2;
  return std::max(std::max(std::max(q0, q1), q2), q3);
}

/// One sweep; `in_place` reads from and writes to `dst` (= src), row by row, j inner.
template <bool kInPlace>
double sweep(const Stencil& g, const double* src, double* __restrict dst_restrict, double* dst) {
  double delta = 0.0;
  const int R = g.rows, C = g.cols;
  for (int i = 0; i < R; ++i) {
    const int down_row = (i + 1 < R ? i + 1 : i) * C;  // +i
    const int up_row = (i > 0 ? i - 1 : i) * C;        // −i
    const int row = i * C;
    const double* vd = src + down_row;
    const double* vu = src + up_row;
    const double* vc = src + row;
    const double* rd = g.reward + down_row;
    const double* ru = g.reward + up_row;
    const double* rc = g.reward + row;
    const std::uint8_t* term = g.terminal + row;
    auto cell = [&](int j, int east, int west) {
      return backup(g, rd[j], vd[j], rc[east], vc[east], ru[j], vu[j], rc[west], vc[west]);
    };
    if constexpr (kInPlace) {
      double* out = dst + row;
      for (int j = 0; j < C; ++j) {
        if (term[j]) continue;
        const double v = cell(j, j + 1 < C ? j + 1 : j, j > 0 ? j - 1 : j);
        delta = std::max(delta, std::abs(v - out[j]));
        out[j] = v;
      }
    } else {
      double* __restrict out = dst_restrict + row;
      auto finish = [&](int j, double v) {
        v = term[j] ? 0.0 : v;
        const double change = std::abs(v - vc[j]);
        delta = change > delta ? change : delta;
        out[j] = v;
      };
      finish(0, cell(0, C > 1 ? 1 : 0, 0));
      for (int j = 1; j < C - 1; ++j) finish(j, cell(j, j + 1, j - 1));
      if (C > 1) finish(C - 1, cell(C - 1, C - 1, C - 2));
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
  if (!(config.gamma >= 0.0 && config.gamma <= 1.0)) throw core::Error("DP: gamma must lie in [0, 1]");
  if (!(config.theta > 0.0)) throw core::Error("DP: theta must be positive");
  return {world.rows(),
          world.cols(),
          config.gamma,
          world.direction_probability(0),
          world.direction_probability(1),
          world.direction_probability(3),
          data.reward.data(),
          data.terminal.data()};
}

double run_sweeps(const Stencil& g, const ValueIterationConfig& config, std::vector<double>& values,
                  std::vector<double>& scratch, int max_sweeps, bool stop_on_theta, int& done) {
  double delta = 0.0;
  done = 0;
  while (done < max_sweeps) {
    ++done;
    if (config.sweep == Sweep::kInPlace) {
      delta = sweep<true>(g, values.data(), nullptr, values.data());
    } else {
      delta = sweep<false>(g, values.data(), scratch.data(), scratch.data());
      values.swap(scratch);
    }
    if (stop_on_theta && delta < config.theta) break;
  }
  return delta;
}

}  // namespace

DpResult grid_value_iteration(const envs::GridWorld& world, const ValueIterationConfig& config) {
  const GridData data = grid_data(world);
  const Stencil g = make_stencil(world, config, data);
  DpResult result;
  result.values.assign(world.num_states(), 0.0);
  std::vector<double> scratch(config.sweep == Sweep::kSynchronous ? world.num_states() : 0);
  const double delta =
      run_sweeps(g, config, result.values, scratch, config.max_sweeps, true, result.sweeps);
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
  std::vector<double> scratch(config.sweep == Sweep::kSynchronous ? values.size() : 0);
  int done = 0;
  return run_sweeps(g, config, values, scratch, sweeps, false, done);
}

}  // namespace coral::algos::dp
