#pragma once
/// \file
/// The policy file of the cooperative-navigation tasks (kind "team-linear"): one linear
/// action-block weight vector per agent over `TeamFeatures` (or one over joint actions, for
/// centralized Q), the rule that turns them into actions, and the critic when there is one:
///
///     {"algo": "maac", "features": {"set": "bearings", "goals": [[x,y],...],
///      "max_distance": d, "neighbour_range": R}, "layout": "bias+action-blocks",
///      "action_rule": "softmax" | "epsilon-greedy", "epsilon": 0.1, "joint_actions": false,
///      "num_actions": 4, "agents": [{"weights": [...]}, ...], "critic": {"weights": [...]}}
///
/// Both learning (algos/marl) and the robot agents use it: this is where they meet.

#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "policy/linear.h"
#include "policy/team_features.h"

namespace coral::policy {

inline constexpr const char* kTeamLinearKind = "team-linear";

enum class ActionRule { kSoftmax, kEpsilonGreedy };

class TeamPolicy {
 public:
  /// Per-agent weights (`joint_actions` false: one vector of 4 actions per agent) or one vector
  /// of 4^N joint actions; weights start at 0.
  TeamPolicy(std::string algo, TeamFeatures features, ActionRule rule, bool joint_actions);

  const std::string& algo() const { return algo_; }
  const TeamFeatures& features() const { return features_; }
  ActionRule rule() const { return rule_; }
  bool joint_actions() const { return joint_; }
  int num_agents() const { return features_.num_agents(); }
  double epsilon() const { return epsilon_; }
  void set_epsilon(double epsilon) { epsilon_ = epsilon; }

  /// The weight vectors: one per agent, or one (joint).
  std::vector<SoftmaxLinearPolicy>& weights() { return weights_; }
  const std::vector<SoftmaxLinearPolicy>& weights() const { return weights_; }
  std::vector<double>& critic() { return critic_; }
  const std::vector<double>& critic() const { return critic_; }

  /// Chooses every agent's action (0..3 each) from the positions: sampling the softmax or
  /// ε-greedy by the rule, or the most preferred / greedy action when `greedy`. Allocates
  /// nothing. Not thread-safe (uses scratch); give each thread its own copy.
  void act(std::span<const XY> agents, core::Rng& rng, bool greedy, std::span<int> actions) const;

  core::Json to_json() const;
  /// Reads a "team-linear" body; `source` names the file in errors (sizes, counts, numbers).
  static TeamPolicy from_json(const core::Json& body, const std::string& source);

 private:
  std::string algo_;
  TeamFeatures features_;
  ActionRule rule_;
  bool joint_;
  double epsilon_ = 0.0;
  std::vector<SoftmaxLinearPolicy> weights_;
  std::vector<double> critic_;
  mutable std::vector<double> phi_;
  mutable std::vector<double> scratch_;
};

}  // namespace coral::policy
