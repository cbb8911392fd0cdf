#include "policy/shared_actor_file.h"

#include <cmath>

#include "core/error.h"
#include "policy/function_policy_file.h"

namespace coral::policy {

SharedActorPolicy::SharedActorPolicy(Mlp network, Rule rule)
    : network_(std::move(network)),
      rule_(rule),
      input_(Eigen::VectorXd::Zero(network_.input_size())) {}

int SharedActorPolicy::act(std::span<const float> observation, core::Rng& rng) {
  if (observation.size() != static_cast<std::size_t>(observation_size()))
    throw core::Error("shared actor: an observation of " + std::to_string(observation.size()) +
                      " numbers, the policy takes " + std::to_string(observation_size()));
  for (Eigen::Index k = 0; k < input_.size(); ++k)
    input_[k] = static_cast<double>(observation[static_cast<std::size_t>(k)]);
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
  return body;
}

SharedActorPolicy SharedActorPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  Mlp network = mlp_from_json(body, ctx);
  const int observation_size = core::get_field<int>(body, "observation_size", ctx);
  const int num_actions = core::get_field<int>(body, "num_actions", ctx);
  if (observation_size != network.input_size())
    throw core::Error(ctx + ".observation_size is " + std::to_string(observation_size) +
                      " but layout.sizes[0] is " + std::to_string(network.input_size()));
  if (num_actions != network.output_size())
    throw core::Error(ctx + ".num_actions is " + std::to_string(num_actions) +
                      " but the last of layout.sizes is " + std::to_string(network.output_size()));
  const auto rule = core::get_field_or<std::string>(body, "action_rule", ctx, "greedy");
  if (rule != "greedy" && rule != "sample")
    throw core::Error(ctx + ".action_rule is \"" + rule + "\"", "use \"greedy\" or \"sample\"");
  return SharedActorPolicy(std::move(network), rule == "greedy" ? Rule::kGreedy : Rule::kSample);
}

SharedActorPolicy read_shared_actor(const PolicyDocument& document) {
  if (document.kind != kSharedActorKind)
    throw core::Error(document.source + ": kind is \"" + document.kind + "\", expected \"" +
                          kSharedActorKind + "\"",
                      "a shared actor comes from `coral mpe train`");
  return SharedActorPolicy::from_json(document.body, document.source);
}

}  // namespace coral::policy
