#pragma once
/// \file
/// The policy-file body of a shared actor (kind "shared-actor"): one network that every agent of
/// a team runs on its own observation (parameter sharing, as MAPPO/IPPO train it; Yu et al.
/// 2022) — decentralized execution, any number of agents:
///
///     "shared-actor": {"observation_size": 18, "num_actions": 5, "action_rule": "greedy",
///                      "layout": {"sizes": [18, 64, 64, 5], "hidden": "tanh",
///                                 "output": "identity"},
///                      "layers": [{"weights": [row-major], "biases": [...]}, ...]}
///
/// For discrete actions the network's outputs are the logits of a categorical distribution over
/// the actions; "action_rule" is "greedy" (the most probable action, the first on ties) or
/// "sample" (drawn from softmax(logits)). For continuous actions (MADDPG, MATD3, MASAC)
/// "action_rule" is "deterministic": the outputs (tanh, in [−1, 1]) are the action's numbers
/// mapped onto ["action_low", "action_high"] (MPE2's Box(0, 1)), and "num_actions" is how many. The
/// envelope's "env" names what the observation is (e.g.
/// {"name": "simple_spread_v3", "config": {"N": 3, ...}}). Reading names the file and the field.

#include <span>
#include <string>

#include "core/json.h"
#include "core/rng.h"
#include "policy/mlp.h"
#include "policy/policy_file.h"
#include "policy/spread_assignment.h"

namespace coral::policy {

inline constexpr const char* kSharedActorKind = "shared-actor";

class SharedActorPolicy {
 public:
  enum class Rule { kGreedy, kSample, kDeterministic };
  enum class Input { kObservation, kAssignedLandmark };

  SharedActorPolicy() = default;
  /// A network whose input is the observation (or, for kAssignedLandmark, the assigned
  /// landmark's relative position and then the observation) and whose outputs are the logits.
  SharedActorPolicy(Mlp network, Rule rule, Input input = Input::kObservation);
  /// A deterministic continuous actor: the network's outputs in [−1, 1] mapped onto [low, high].
  static SharedActorPolicy continuous(Mlp network, float low, float high);

  /// Numbers of the observation `act` takes.
  int observation_size() const { return network_.input_size() - extra_inputs(input_kind_); }
  Input input() const { return input_kind_; }
  /// How many numbers an input kind puts before the observation (2 for kAssignedLandmark).
  static int extra_inputs(Input input) { return input == Input::kAssignedLandmark ? 2 : 0; }
  /// Discrete choices, or a continuous action's numbers.
  int num_actions() const { return network_.output_size(); }
  Rule rule() const { return rule_; }
  bool is_continuous() const { return rule_ == Rule::kDeterministic; }
  float action_low() const { return low_; }
  float action_high() const { return high_; }
  const Mlp& network() const { return network_; }

  /// The action for one agent's observation (observation_size() numbers); `rng` is drawn from
  /// only by the "sample" rule. Allocates nothing.
  int act(std::span<const float> observation, core::Rng& rng);
  /// A continuous actor's action (num_actions() numbers into `action`). Allocates nothing.
  void act_continuous(std::span<const float> observation, std::span<float> action);
  /// The logits of the last `act`.
  const Eigen::VectorXd& logits() const { return network_.output(); }

  core::Json to_json() const;
  /// Throws core::Error naming `source` and the field when the body is wrong.
  static SharedActorPolicy from_json(const core::Json& body, const std::string& source);

 private:
  Mlp network_{{1, 1}, Activation::kIdentity};
  const Eigen::VectorXd& outputs(std::span<const float> observation);

  Rule rule_ = Rule::kGreedy;
  float low_ = 0.0f, high_ = 1.0f;
  Input input_kind_ = Input::kObservation;
  SpreadAssignment assignment_;
  Eigen::VectorXd input_ = Eigen::VectorXd::Zero(1);
};

/// Reads a policy file of kind "shared-actor" (throws core::Error naming the file for another
/// kind or a bad body).
SharedActorPolicy read_shared_actor(const PolicyDocument& document);

}  // namespace coral::policy
