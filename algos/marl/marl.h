#pragma once
/// \file
/// Multi-agent learning with linear function approximation on the cooperative-navigation tasks
/// (thesis §3.3 and §5.1; SPEC §3–§4):
///  - centralized Q-learning over joint actions (thesis eq. 3.9; Sutton & Barto §10.1 semi-
///    gradient Q-learning, extended to joint actions),
///  - hysteretic Q-learning, decentralized (thesis eq. 3.10–3.11; Matignon et al. 2007),
///  - multi-agent actor–critic, a centralized critic with decentralized softmax actors (thesis
///    eq. 3.12–3.16; Sutton & Barto §13.5 one-step actor–critic).
/// A terminal step uses δ = r − Q(s, a) (or r − v(s)); a step cut by the cap gets an ordinary
/// update. Defaults are the thesis' values.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "envs/coverage/coverage_world.h"
#include "policy/team_policy.h"

namespace coral::algos::marl {

enum class MarlMethod { kCentralizedQ, kHystereticQ, kActorCritic };

/// "cq", "hq" or "maac"; throws `core::Error` naming the alternatives.
MarlMethod marl_method_from_name(const std::string& name);
std::string marl_method_name(MarlMethod method);

struct MarlConfig {
  MarlMethod method = MarlMethod::kActorCritic;
  int episodes = 5000;
  double gamma = 0.99;
  double alpha = 0.05;         ///< Q methods (hysteretic: the increase rate)
  double beta = 0.005;         ///< hysteretic: the decrease rate (δ < 0)
  double actor_lr = 0.0025;    ///< MAAC
  double critic_lr = 0.05;     ///< MAAC
  double epsilon_start = 0.8;  ///< Q methods: ε falls linearly over the episodes
  double epsilon_end = 0.1;
  /// "bearings" (the thesis'), "distances" (Table 3.2) or "local" (N agents).
  policy::TeamFeatureSet features = policy::TeamFeatureSet::kBearings;
  /// R of the local features' proximity, in position units (default: collision distance + 3 moves).
  double neighbour_range = 0.0;
  std::uint64_t seed = 0;
  core::Json to_json() const;
};

/// One episode's outcome.
struct MarlEpisode {
  int episode = 0;  ///< 1-based
  int steps = 0;
  double ret = 0.0;  ///< sum of the team rewards
  int outcome = 0;   ///< 1 success, −1 collision, 0 cut by the cap
};

struct MarlResult {
  policy::TeamPolicy policy;
  std::vector<MarlEpisode> episodes;
  std::uint64_t total_steps = 0;
};

/// The team features for `world` and `config` (goals, d_max and R from the world).
policy::TeamFeatures make_team_features(const envs::CoverageWorld& world, const MarlConfig& config);

/// Trains on `world` (its start rule is the world's). `on_episode` (optional) sees each episode.
MarlResult train_marl(envs::CoverageWorld& world, const MarlConfig& config,
                      const std::function<void(const MarlEpisode&)>& on_episode = {});

/// Statistics of one block of episodes (Fig 3.2).
struct BlockStats {
  int block = 0;  ///< 1-based
  double mean = 0.0, std = 0.0, success_rate = 0.0;
};

/// Mean ± standard deviation (population) of the return and the success rate over each block of
/// `block_size` episodes, pooling the runs (seeds) given.
std::vector<BlockStats> block_statistics(const std::vector<std::vector<MarlEpisode>>& runs,
                                         int block_size);

/// Evaluation of a team policy from the world's starts.
struct TeamEvaluation {
  int episodes = 0;
  double success_rate = 0.0, collision_rate = 0.0, timeout_rate = 0.0, mean_steps = 0.0;
  double mean_return = 0.0;
};
TeamEvaluation evaluate_team(envs::CoverageWorld& world, const policy::TeamPolicy& policy,
                             int episodes, std::uint64_t seed, bool greedy);

}  // namespace coral::algos::marl
