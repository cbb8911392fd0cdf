// libFuzzer target for the policy-file readers (policy/): the JSON text, the envelope
// (policy_file.h) and every kind's body — tabular, linear-q, softmax-linear, mlp-q,
// shared-actor (and the fleet's, policy/fleet_policy.h, when its env is the fleet arena),
// team-linear. What a robot or a grid evaluation loads must be refused with a
// core::Error naming the field (or a JSON parse error), never crash, hang, exhaust memory or
// trip a sanitizer, whatever the sizes and values the file claims.

#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "policy/fleet_policy.h"
#include "policy/function_policy_file.h"
#include "policy/policy_file.h"
#include "policy/shared_actor_file.h"
#include "policy/team_policy_file.h"

namespace policy = coral::policy;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto json = nlohmann::json::parse(text);
    policy::PolicyDocument d = policy::policy_from_json(json, "fuzz.json");
    if (d.kind == "tabular") {
      policy::TabularPolicy::from_json(d.body, d.source);
    } else if (d.kind == policy::kLinearQKind) {
      policy::LinearQPolicy::from_json(d.body, d.source);
    } else if (d.kind == policy::kSoftmaxLinearKind) {
      policy::SoftmaxLinearPolicyBody::from_json(d.body, d.source);
    } else if (d.kind == policy::kMlpQKind) {
      policy::MlpQPolicy::from_json(d.body, d.source);
    } else if (d.kind == policy::kSharedActorKind && d.env_name == policy::kFleetArenaEnv) {
      auto fleet = policy::read_fleet_policy(d);
      coral::core::Rng rng(1);
      const std::vector<policy::XY> others = {{10, 10}, {200, 200}};
      fleet.act({100, 100}, {150, 120}, others, rng);
    } else if (d.kind == policy::kSharedActorKind) {
      policy::read_shared_actor(d);
    } else {
      policy::team_policy_from_document(d, std::nullopt);
    }
  } catch (const coral::core::Error&) {
  } catch (const nlohmann::json::exception&) {
  }
  return 0;
}
