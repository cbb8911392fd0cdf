#pragma once
/// \file
/// The batched multi-agent interface every learner is written against: E environments of N
/// agents stepped together (the field's vectorized environments: VMAS, JaxMARL; PettingZoo's
/// parallel API, batched).
///
/// - Agents come in groups that share spaces (AgentGroup: a team — predators, prey, speakers —
///   or every agent): one policy per group is what a learner with teams trains.
/// - Buffers are the caller's (BatchStep, sized by BatchSpec; BatchBuffers owns a set): a step
///   writes observations [env][the agents' observations one after another] float32 (agent i's
///   at spec().observation_offset[i]), rewards [env][agent] float64, terminations and
///   truncations [env][agent] bytes (0/1; truncation at the step cap is not termination), and
///   allocates nothing.
/// - Auto-reset in the same step: where environment e's episode ended, its rewards and flags
///   are the final step's, its final observation goes to `final_observations` and its final
///   global state to `final_states` (each when given), and `observations` holds the first
///   observation of its next episode.
/// - A global state per environment for centralized critics (state_size numbers; MPE's is every
///   agent's observation, MAPPO's "share_obs"; the arena's is pooled, the same size for any N).
/// - Action masks where an environment has them (spec().masks): 1 where a discrete action is
///   allowed, [env][agent][the largest group's action count].
/// - Reproducible: a batch is built from a seed, and the same seed gives the same numbers
///   whatever its thread count (rl/batch_conformance.h checks it for every implementation).
///
/// Implementations: envs/mpe/batch.h (every MPE2 scenario), envs/fleet/fleet_agents.h (the arena
/// at fleet scale), envs/coverage/coverage_batch.h (the thesis' coverage world).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace coral::rl {

/// Agents that share an observation size and an action space.
struct AgentGroup {
  std::string name;         ///< the agents' role: "agent", "adversary", "speaker", "robot"
  std::vector<int> agents;  ///< ascending
  int observation_size = 0;
  int actions = 0;       ///< discrete choices
  int action_width = 0;  ///< continuous numbers of one action (0: discrete only)
  /// Every continuous number's bounds (MPE2's Box(0, 1)); a step clips to them.
  float action_low = 0.0f, action_high = 1.0f;
  /// The side the group plays for: groups of one team pursue one purpose (a team reward is
  /// theirs); in MPE's mixed and competitive scenarios the adversaries are team 1, the others 0.
  int team = 0;
};

struct BatchSpec {
  int envs = 0;
  int agents = 0;
  std::vector<AgentGroup> groups;  ///< every agent in exactly one, groups in agent order
  /// Agent i's observation starts at observation_offset[i] within its environment's; the last
  /// entry (agents + 1 in all) is one environment's observation numbers.
  std::vector<int> observation_offset;
  int state_size = 0;       ///< global state numbers per environment
  int max_steps = 0;        ///< the step cap of an episode
  bool continuous = false;  ///< steps take continuous actions (step_continuous) instead
  bool masks = false;       ///< action_masks() can forbid actions
  int observation_total() const { return observation_offset.back(); }
  /// Continuous numbers of one environment's joint action (Σ over agents of action_width).
  int action_total() const {
    int total = 0;
    for (const auto& g : groups) total += g.action_width * static_cast<int>(g.agents.size());
    return total;
  }
  /// The largest group's discrete action count (the masks' stride).
  int max_actions() const {
    int most = 0;
    for (const auto& g : groups) most = g.actions > most ? g.actions : most;
    return most;
  }
  /// Each team's agents (ascending), teams in the order of their numbers, none empty.
  std::vector<std::vector<int>> teams() const {
    std::vector<std::vector<int>> out;
    for (int i = 0; i < agents; ++i) {
      const auto t = static_cast<std::size_t>(group_of(i).team);
      if (out.size() <= t) out.resize(t + 1);
      out[t].push_back(i);
    }
    std::erase_if(out, [](const std::vector<int>& team) { return team.empty(); });
    return out;
  }
  /// The group agent i is in.
  const AgentGroup& group_of(int agent) const {
    for (const auto& g : groups)
      for (const int a : g.agents)
        if (a == agent) return g;
    return groups.front();
  }
};

/// Where a step writes (sizes as BatchSpec says; final_observations and final_states, [env]
/// [state_size], may be empty: not written).
struct BatchStep {
  std::span<float> observations;
  std::span<double> rewards;
  std::span<std::uint8_t> terminations;
  std::span<std::uint8_t> truncations;
  std::span<float> final_observations = {};
  std::span<float> final_states = {};
};

class MultiAgentBatch {
 public:
  virtual ~MultiAgentBatch() = default;
  virtual const BatchSpec& spec() const = 0;
  /// A new episode in every environment; writes the first observations.
  virtual void reset(std::span<float> observations) = 0;
  /// One step of every environment with discrete actions [env][agent]; throws core::Error naming
  /// the environment, agent and value of an action out of range, before anything moves.
  virtual void step(std::span<const int> actions, const BatchStep& out) = 0;
  /// One step with continuous actions [env][action_total()]; for spec().continuous batches.
  virtual void step_continuous(std::span<const float> actions, const BatchStep& out) = 0;
  /// Every environment's global state now ([env][state_size]): after a step, the state the
  /// observations describe (the next episode's first where one ended).
  virtual void state(std::span<float> out) const = 0;
  /// [env][agent][spec().max_actions()]: 1 where the action is allowed now, 0 beyond the
  /// agent's group's actions. Without masks (the default) every action of the agent's own.
  virtual void action_masks(std::span<std::uint8_t> out) const {
    const BatchSpec& s = spec();
    const auto stride = static_cast<std::size_t>(s.max_actions());
    std::size_t k = 0;
    for (int e = 0; e < s.envs; ++e)
      for (const auto& g : s.groups)
        for (std::size_t i = 0; i < g.agents.size(); ++i, k += stride)
          for (std::size_t a = 0; a < stride && k + a < out.size(); ++a)
            out[k + a] = a < static_cast<std::size_t>(g.actions) ? 1 : 0;
  }
};

/// Buffers sized for a batch's outputs, and the BatchStep over them (final observations and
/// states only when asked for).
struct BatchBuffers {
  explicit BatchBuffers(const BatchSpec& spec, bool final_observations = true)
      : observations(static_cast<std::size_t>(spec.envs) *
                     static_cast<std::size_t>(spec.observation_total())),
        final_observations(final_observations ? observations.size() : 0),
        rewards(static_cast<std::size_t>(spec.envs) * static_cast<std::size_t>(spec.agents)),
        terminations(rewards.size()),
        truncations(rewards.size()),
        final_states(final_observations ? static_cast<std::size_t>(spec.envs) *
                                              static_cast<std::size_t>(spec.state_size)
                                        : 0) {}
  std::vector<float> observations, final_observations;
  std::vector<double> rewards;
  std::vector<std::uint8_t> terminations, truncations;
  std::vector<float> final_states;
  BatchStep output() {
    return {observations, rewards, terminations, truncations, final_observations, final_states};
  }
};

}  // namespace coral::rl
