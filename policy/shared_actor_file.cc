#include "policy/shared_actor_file.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "policy/function_policy_file.h"

namespace coral::policy {

SharedActorPolicy::SharedActorPolicy(Mlp network, Rule rule, Input input)
    : network_(std::move(network)),
      rule_(rule),
      input_kind_(input),
      input_(Eigen::VectorXd::Zero(network_.input_size())) {
  if (input == Input::kAssignedLandmark && (observation_size() < 6 || observation_size() % 6))
    throw core::Error(
        "shared actor: the assigned-landmark input needs a simple_spread "
        "observation (6N numbers), the network reads " +
        std::to_string(observation_size()) + " beside the landmark");
}

SharedActorPolicy SharedActorPolicy::continuous(Mlp network, float low, float high) {
  if (!(low < high))
    throw core::Error("shared actor: action_low " + std::to_string(low) +
                      " is not below action_high " + std::to_string(high));
  SharedActorPolicy actor(std::move(network), Rule::kDeterministic);
  actor.low_ = low;
  actor.high_ = high;
  return actor;
}

void SharedActorPolicy::act_continuous(std::span<const float> observation,
                                       std::span<float> action) {
  if (rule_ != Rule::kDeterministic)
    throw core::Error("shared actor: a discrete policy (action_rule " +
                      std::string(rule_ == Rule::kGreedy ? "greedy" : "sample") +
                      ") chooses an action index, not continuous numbers");
  if (action.size() != static_cast<std::size_t>(num_actions()))
    throw core::Error("shared actor: " + std::to_string(action.size()) +
                      " action numbers asked of a policy that gives " +
                      std::to_string(num_actions()));
  const Eigen::VectorXd& y = outputs(observation);
  const double half = 0.5 * (static_cast<double>(high_) - static_cast<double>(low_));
  for (std::size_t k = 0; k < action.size(); ++k) {
    const double a = static_cast<double>(low_) + half * (y[static_cast<Eigen::Index>(k)] + 1.0);
    action[k] =
        static_cast<float>(std::clamp(a, static_cast<double>(low_), static_cast<double>(high_)));
  }
}

const Eigen::VectorXd& SharedActorPolicy::outputs(std::span<const float> observation) {
  if (observation.size() != static_cast<std::size_t>(observation_size()))
    throw core::Error("shared actor: an observation of " + std::to_string(observation.size()) +
                      " numbers, the policy takes " + std::to_string(observation_size()));
  const int extra = extra_inputs(input_kind_);
  if (input_kind_ == Input::kAssignedLandmark) {
    float landmark[2];
    assignment_.assigned_input(observation, landmark);
    input_[0] = static_cast<double>(landmark[0]);
    input_[1] = static_cast<double>(landmark[1]);
  }
  for (Eigen::Index k = extra; k < input_.size(); ++k)
    input_[k] = static_cast<double>(observation[static_cast<std::size_t>(k - extra)]);
  return network_.forward(input_);
}

int SharedActorPolicy::act(std::span<const float> observation, core::Rng& rng) {
  if (rule_ == Rule::kDeterministic)
    throw core::Error("shared actor: a continuous policy (action_rule deterministic) gives " +
                          std::to_string(num_actions()) + " numbers, not an action index",
                      "play it on the scenario with continuous_actions=true");
  const Eigen::VectorXd& logits = outputs(observation);
  Eigen::Index best = 0;
  for (Eigen::Index a = 1; a < logits.size(); ++a)
    if (logits[a] > logits[best]) best = a;
  if (rule_ == Rule::kGreedy) return static_cast<int>(best);
  // softmax(logits), drawn by inversion; shifted by the largest logit for range.
  double total = 0.0;
  for (Eigen::Index a = 0; a < logits.size(); ++a) total += std::exp(logits[a] - logits[best]);
  double u = rng.uniform() * total;
  for (Eigen::Index a = 0; a < logits.size(); ++a) {
    u -= std::exp(logits[a] - logits[best]);
    if (u < 0) return static_cast<int>(a);
  }
  return static_cast<int>(best);
}

core::Json SharedActorPolicy::to_json() const {
  core::Json body = mlp_to_json(network_);
  body["observation_size"] = observation_size();
  body["num_actions"] = num_actions();
  body["action_rule"] = rule_ == Rule::kGreedy   ? "greedy"
                        : rule_ == Rule::kSample ? "sample"
                                                 : "deterministic";
  if (rule_ == Rule::kDeterministic) {
    body["action_low"] = low_;
    body["action_high"] = high_;
  }
  if (input_kind_ == Input::kAssignedLandmark) body["input"] = "assigned-landmark";
  return body;
}

SharedActorPolicy SharedActorPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  Mlp network = mlp_from_json(body, ctx);
  const int observation_size = core::get_field<int>(body, "observation_size", ctx);
  const int num_actions = core::get_field<int>(body, "num_actions", ctx);
  const auto input_name = core::get_field_or<std::string>(body, "input", ctx, "observation");
  if (input_name != "observation" && input_name != "assigned-landmark")
    throw core::Error(ctx + ".input is \"" + input_name + "\"",
                      "use \"observation\" or \"assigned-landmark\"");
  const Input input = input_name == "observation" ? Input::kObservation : Input::kAssignedLandmark;
  if (observation_size + extra_inputs(input) != network.input_size())
    throw core::Error(ctx + ".observation_size is " + std::to_string(observation_size) +
                      " but layout.sizes[0] is " + std::to_string(network.input_size()) +
                      (input == Input::kAssignedLandmark
                           ? " (the assigned-landmark input puts 2 numbers before it)"
                           : ""));
  if (num_actions != network.output_size())
    throw core::Error(ctx + ".num_actions is " + std::to_string(num_actions) +
                      " but the last of layout.sizes is " + std::to_string(network.output_size()));
  const auto rule = core::get_field_or<std::string>(body, "action_rule", ctx, "greedy");
  if (rule != "greedy" && rule != "sample" && rule != "deterministic")
    throw core::Error(ctx + ".action_rule is \"" + rule + "\"",
                      "use \"greedy\" or \"sample\" (discrete) or \"deterministic\" (continuous)");
  try {  // the constructor checks what the input kind needs of the sizes
    if (rule == "deterministic") {
      if (input != Input::kObservation)
        throw core::Error("a deterministic actor reads the observation only (input)");
      return continuous(std::move(network), core::get_field<float>(body, "action_low", ctx),
                        core::get_field<float>(body, "action_high", ctx));
    }
    return SharedActorPolicy(std::move(network), rule == "greedy" ? Rule::kGreedy : Rule::kSample,
                             input);
  } catch (const core::Error& error) {
    throw core::Error(ctx + ": " + error.what());
  }
}

SharedActorPolicy read_shared_actor(const PolicyDocument& document) {
  if (document.kind != kSharedActorKind)
    throw core::Error(document.source + ": kind is \"" + document.kind + "\", expected \"" +
                          kSharedActorKind + "\"",
                      "a shared actor comes from `coral mpe train`");
  return SharedActorPolicy::from_json(document.body, document.source);
}

}  // namespace coral::policy
