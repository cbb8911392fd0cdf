// Benchmark of the gridworld's hot paths, printed as JSON for bench/grid_vs_numpy.py:
// value-iteration sweeps/s (in-place and synchronous, 30×30 and 300×300) and tabular
// Q-learning environment steps/s on one core.

#include <chrono>
#include <cstdio>
#include <string>

#include "algos/dp/grid_value_iteration.h"
#include "algos/td/td.h"
#include "core/json.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace coral;

/// Sweeps per second: repeats blocks of sweeps for at least `min_seconds`; best of `repeats`.
double sweeps_per_second(int size, algos::dp::Sweep sweep, double min_seconds, int repeats) {
  envs::GridWorldConfig c = envs::GridWorldConfig{}.scaled(size / 30);
  envs::GridWorld world(c);
  algos::dp::ValueIterationConfig config;
  config.sweep = sweep;
  double best = 0;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> values;
    long sweeps = 0;
    const auto start = Clock::now();
    double elapsed = 0;
    const int block = size >= 300 ? 100 : 1000;
    double sink = 0;
    while (elapsed < min_seconds) {
      sink += algos::dp::grid_value_sweeps(world, config, values, block);
      sweeps += block;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    if (sink < 0) std::printf("impossible\n");
    best = std::max(best, sweeps / elapsed);
  }
  return best;
}

double q_learning_steps_per_second(int repeats) {
  double best = 0;
  for (int r = 0; r < repeats; ++r) {
    envs::GridWorldConfig c;
    c.random_start = true;
    envs::GridWorld world(c);
    algos::td::TdConfig config;
    config.episodes = 100000;
    config.seed = r;
    const auto start = Clock::now();
    const auto result = algos::td::train_td(world, algos::td::TdMethod::kQLearning, config);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    best = std::max(best, result.total_steps / elapsed);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const double min_seconds = argc > 1 ? std::stod(argv[1]) : 0.5;
  core::Json out;
  for (int size : {30, 300}) {
    for (auto [sweep, name] : {std::pair{algos::dp::Sweep::kSynchronous, "synchronous"},
                               std::pair{algos::dp::Sweep::kInPlace, "in-place"}}) {
      out["value_iteration"].push_back(
          {{"size", size},
           {"sweep", name},
           {"sweeps_per_second", sweeps_per_second(size, sweep, min_seconds, 3)}});
    }
  }
  out["q_learning_steps_per_second"] = q_learning_steps_per_second(3);
  std::printf("%s\n", out.dump().c_str());
}
