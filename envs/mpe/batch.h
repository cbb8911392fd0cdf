#pragma once
/// \file
/// E environments of one MPE scenario stepped together: the vectorized environment that learners
/// consume (the field's VMAS/JaxMARL role, here on CPU threads).
///
/// - Storage is the world's structure of arrays (world.h); `step` writes observations, rewards
///   and flags into caller-owned buffers and allocates nothing.
/// - Layout: observations [env][the agents' observations one after another] float32 (each env
///   observation_total() numbers, agent i's at the scenario's observation_offset(i); with agents
///   of one size that is [env][agent][observation_size()]), rewards [env][agent] float64 (MPE2's
///   numbers), terminations and truncations [env][agent] bytes (0/1; a numpy bool view).
///   Discrete actions [env][agent] int, continuous [env][the world's action_width()] float32.
/// - Auto-reset, in the same step: when environment e's episode ends (max_cycles, or the
///   scenario's terminal()), its rewards and flags are the final step's, its final observation
///   goes to `final_observations` (when given) and `observations` holds the first observation of
///   its next episode.
/// - The scenario's draws during an episode (collect_treasure's respawns) continue the stream
///   its reset drew from.
/// - Seeds: environment e draws its episodes' seeds from its own stream,
///   core::Rng::stream(seed, "mpe.batch", e) — episode k is reset from the k-th number of it —
///   so its episodes are the same whatever E's cut into threads and equal those of an Env reset
///   with the same numbers (episode_seeds).
/// - Threads: the environments are stepped in chunks handed out to the threads of a
///   core::WorkerPool as they come free; environments are independent (and own their cache
///   lines, world.h), so the numbers do not depend on the count.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/worker_pool.h"
#include "envs/mpe/scenario.h"
#include "rl/multi_agent_batch.h"

namespace coral::envs::mpe {

/// Where `Batch::step` writes (sizes as the layout above; final_observations may be empty).
using BatchOutput = rl::BatchStep;

class Batch;

/// Buffers sized for a batch's outputs, and the BatchOutput over them. Without
/// `final_observations` the batch writes no final observation at an episode's end.
struct BatchBuffers : rl::BatchBuffers {
  explicit BatchBuffers(const Batch& batch, bool final_observations = true);
};

/// The interface's description of E environments of a scenario: one group per role (agent name
/// without its index: "adversary", "agent"), the global state every agent's observation.
rl::BatchSpec batch_spec(const Scenario& scenario, int envs);

class Batch final : public rl::MultiAgentBatch {
 public:
  /// Throws core::Error for envs < 1 or threads outside 1..1024.
  Batch(std::shared_ptr<const Scenario> scenario, int envs, std::uint64_t seed, int threads = 1);

  const rl::BatchSpec& spec() const override { return spec_; }
  const Scenario& scenario() const { return *scenario_; }
  int envs() const { return worlds_.count(); }
  int agents() const { return scenario_->agents(); }
  int observation_size() const { return scenario_->observation_size(); }
  /// Numbers of one environment's observations (all its agents').
  int observation_total() const { return per_env_; }
  /// Continuous action numbers of one environment.
  int action_width() const { return worlds_.action_width(); }
  /// The curriculum stage of every environment (clamped to the scenario's stages); MPE2 reads it
  /// at the next reset (simple_tag) or step (simple_spread).
  void set_curriculum_stage(int stage);
  int threads() const { return pool_.threads(); }
  /// Numbers in the observation buffer (envs × observation_total()).
  std::size_t observation_count() const;

  /// A new episode in every environment (its next seed); writes the first observations.
  void reset(std::span<float> observations) override;
  /// One step of every environment with discrete actions (envs × agents); throws core::Error
  /// naming the environment and agent for an action outside its choices, before anything moves.
  void step(std::span<const int> actions, const BatchOutput& out) override;
  /// One step with continuous actions (envs × action_width()).
  void step_continuous(std::span<const float> actions, const BatchOutput& out) override;
  /// Every agent's observation of the present state, concatenated (MAPPO's share_obs for MPE).
  void state(std::span<float> out) const override;

  /// Steps of environment e's current episode.
  int steps(int e) const { return steps_[static_cast<std::size_t>(e)]; }
  /// Episodes environment e has started.
  std::uint64_t episodes(int e) const { return episodes_[static_cast<std::size_t>(e)]; }
  const Worlds& worlds() const { return worlds_; }

  /// The first `count` episode seeds of environment e of a batch seeded with `seed`.
  static std::vector<std::uint64_t> episode_seeds(std::uint64_t seed, int e, int count);

 private:
  void check_output(const BatchOutput& out) const;
  template <class F>
  void for_each_chunk(F&& fn);
  void begin_episode(int e);
  void step_range(int begin, int end, const int* discrete, const float* continuous,
                  const BatchOutput& out);

  std::shared_ptr<const Scenario> scenario_;
  rl::BatchSpec spec_;
  Worlds worlds_;
  std::vector<core::Rng> seeds_, draws_;  // per env: episode seeds, the episode's own stream
  std::vector<int> steps_;
  std::vector<std::uint64_t> episodes_;
  int per_env_ = 0;
  core::WorkerPool pool_;
};

}  // namespace coral::envs::mpe
