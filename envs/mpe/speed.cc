#include "envs/mpe/speed.h"

#include <chrono>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "envs/mpe/batch.h"

namespace coral::envs::mpe {

SpeedResult measure_speed(std::shared_ptr<const Scenario> scenario, int envs, int threads,
                          long long steps, std::uint64_t seed) {
  core::require(steps >= 1, "mpe bench: steps must be at least 1");
  const bool continuous = scenario->continuous_actions();
  const int warm = scenario->max_cycles();
  Batch batch(std::move(scenario), envs, seed, threads);
  const auto flags =
      static_cast<std::size_t>(batch.envs()) * static_cast<std::size_t>(batch.agents());
  BatchBuffers buffers(batch, false);
  const BatchOutput out = buffers.output();
  constexpr std::size_t kTable = 64;
  core::Rng rng = core::Rng::stream(seed, "mpe.bench.actions");
  const auto width =
      static_cast<std::size_t>(batch.envs()) * static_cast<std::size_t>(batch.action_width());
  std::vector<int> discrete(continuous ? 0 : kTable * flags);
  std::vector<float> values(continuous ? kTable * width : 0);
  const Worlds& worlds = batch.worlds();
  for (std::size_t k = 0; k < discrete.size(); ++k)
    discrete[k] = rng.uniform_int(
        0, worlds.discrete_actions(static_cast<int>(k % static_cast<std::size_t>(batch.agents()))) -
               1);
  for (float& v : values) v = static_cast<float>(rng.uniform());
  auto step = [&](long long t) {
    const auto row = static_cast<std::size_t>(t) % kTable;
    if (continuous) {
      batch.step_continuous(std::span<const float>(values).subspan(width * row, width), out);
    } else {
      batch.step(std::span<const int>(discrete).subspan(flags * row, flags), out);
    }
  };
  batch.reset(buffers.observations);
  for (int t = 0; t < warm; ++t) step(t);
  const auto start = std::chrono::steady_clock::now();
  for (long long t = 0; t < steps; ++t) step(t);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  SpeedResult result;
  result.agents = batch.agents();
  result.envs = batch.envs();
  result.threads = batch.threads();
  result.steps = steps;
  result.seconds = elapsed.count();
  result.env_steps_per_s = static_cast<double>(steps) * batch.envs() / result.seconds;
  result.agent_steps_per_s = result.env_steps_per_s * batch.agents();
  return result;
}

}  // namespace coral::envs::mpe
