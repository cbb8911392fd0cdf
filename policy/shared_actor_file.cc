#include "policy/shared_actor_file.h"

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

int SharedActorPolicy::act(std::span<const float> observation, core::Rng& rng) {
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
  const Eigen::VectorXd& logits = network_.forward(input_);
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
  body["action_rule"] = rule_ == Rule::kGreedy ? "greedy" : "sample";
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
  if (rule != "greedy" && rule != "sample")
    throw core::Error(ctx + ".action_rule is \"" + rule + "\"", "use \"greedy\" or \"sample\"");
  try {  // the constructor checks what the input kind needs of the sizes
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
