#include "policy/team_policy.h"

#include <cmath>

namespace coral::policy {

namespace {
int joint_action_count(int agents) {
  int count = 1;
  for (int i = 0; i < agents; ++i) count *= 4;
  return count;
}
}  // namespace

TeamPolicy::TeamPolicy(std::string algo, TeamFeatures features, ActionRule rule, bool joint_actions)
    : algo_(std::move(algo)), features_(std::move(features)), rule_(rule), joint_(joint_actions) {
  const int n = features_.num_agents();
  if (joint_) {
    if (n > 2)
      throw core::Error("joint actions are supported for at most 2 agents (16 joint actions)");
    weights_.emplace_back(features_.size(), joint_action_count(n));
  } else {
    for (int i = 0; i < n; ++i) weights_.emplace_back(features_.size(), 4);
  }
  critic_.assign(TeamFeatures::kCriticSize, 0.0);
  phi_.resize(static_cast<std::size_t>(n) * features_.size());
  scratch_.resize(SoftmaxLinearPolicy::kMaxActions);
}

void TeamPolicy::act(std::span<const XY> agents, core::Rng& rng, bool greedy,
                     std::span<int> actions) const {
  features_.compute(agents, phi_.data());
  const int n = num_agents();
  const std::uint64_t threshold = epsilon_threshold(epsilon_);
  if (joint_) {
    const auto& w = weights_[0];
    int joint;
    const std::uint64_t u = rng.next();
    if (!greedy && rule_ == ActionRule::kEpsilonGreedy && (u >> 32) < threshold) {
      joint = static_cast<int>((u & 0xFFFFFFFFu) % static_cast<unsigned>(w.num_actions()));
    } else if (!greedy && rule_ == ActionRule::kSoftmax) {
      w.probabilities(phi_.data(), scratch_.data());
      joint = w.sample(scratch_.data(), rng);
    } else {
      joint = w.most_probable(phi_.data());
    }
    for (int i = n - 1; i >= 0; --i) {  // agent 1 is the most significant digit
      actions[i] = joint % 4;
      joint /= 4;
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    const auto& w = weights_[i];
    const double* phi = phi_.data() + static_cast<std::size_t>(i) * features_.size();
    if (greedy) {
      actions[i] = w.most_probable(phi);
    } else if (rule_ == ActionRule::kSoftmax) {
      w.probabilities(phi, scratch_.data());
      actions[i] = w.sample(scratch_.data(), rng);
    } else {
      const std::uint64_t u = rng.next();
      actions[i] =
          (u >> 32) < threshold ? static_cast<int>((u & 0xFFFFFFFFu) % 4u) : w.most_probable(phi);
    }
  }
}

core::Json TeamPolicy::to_json() const {
  core::Json agents = core::Json::array();
  for (const auto& w : weights_) agents.push_back({{"weights", w.weights()}});
  core::Json body = {{"algo", algo_},
                     {"features", features_.to_json()},
                     {"layout", kActionBlockLayout},
                     {"action_rule", rule_ == ActionRule::kSoftmax ? "softmax" : "epsilon-greedy"},
                     {"epsilon", epsilon_},
                     {"joint_actions", joint_},
                     {"num_actions", weights_[0].num_actions()},
                     {"agents", agents}};
  body["critic"] = {{"weights", critic_}};
  return body;
}

TeamPolicy TeamPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  const auto algo = core::get_field<std::string>(body, "algo", ctx);
  auto features = TeamFeatures::from_json(core::get_field<core::Json>(body, "features", ctx),
                                          ctx + ".features");
  const auto layout = core::get_field<std::string>(body, "layout", ctx);
  if (layout != kActionBlockLayout) {
    throw core::Error(ctx + ".layout is \"" + layout + "\", expected \"" + kActionBlockLayout +
                      "\"");
  }
  const auto rule_name = core::get_field<std::string>(body, "action_rule", ctx);
  if (rule_name != "softmax" && rule_name != "epsilon-greedy") {
    throw core::Error(ctx + ".action_rule is \"" + rule_name + "\"",
                      "use softmax or epsilon-greedy");
  }
  const bool joint = core::get_field_or<bool>(body, "joint_actions", ctx, false);
  TeamPolicy policy(algo, std::move(features),
                    rule_name == "softmax" ? ActionRule::kSoftmax : ActionRule::kEpsilonGreedy,
                    joint);
  policy.epsilon_ = core::get_field_or<double>(body, "epsilon", ctx, 0.0);
  const auto agents = core::get_field<core::Json>(body, "agents", ctx);
  if (!agents.is_array() || agents.size() != policy.weights_.size()) {
    throw core::Error(ctx + ".agents must list " + std::to_string(policy.weights_.size()) +
                      " weight vectors (one per agent" + std::string(joint ? ", joint" : "") + ")");
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::string where = ctx + ".agents[" + std::to_string(i) + "].weights";
    const auto w = core::get_field<std::vector<double>>(agents[i], "weights",
                                                        ctx + ".agents[" + std::to_string(i) + "]");
    if (static_cast<int>(w.size()) != policy.weights_[i].size()) {
      throw core::Error(where + " has " + std::to_string(w.size()) + " numbers, expected " +
                        std::to_string(policy.weights_[i].size()) + " (1 + " +
                        std::to_string(policy.weights_[i].num_actions()) + " actions × " +
                        std::to_string(policy.features_.size()) + " features)");
    }
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (!std::isfinite(w[k]))
        throw core::Error(where + "[" + std::to_string(k) + "] is not a finite number");
    }
    policy.weights_[i].set_weights(w);
  }
  if (body.contains("critic")) {
    const auto critic =
        core::get_field<std::vector<double>>(body["critic"], "weights", ctx + ".critic");
    if (critic.size() != static_cast<std::size_t>(TeamFeatures::kCriticSize)) {
      throw core::Error(ctx + ".critic.weights has " + std::to_string(critic.size()) +
                        " numbers, expected " + std::to_string(TeamFeatures::kCriticSize));
    }
    policy.critic_ = critic;
  }
  return policy;
}

}  // namespace coral::policy
