#include "policy/policy_file.h"

#include <cmath>

namespace coral::policy {

core::Json to_json(const PolicyDocument& d) {
  return {{"format", kPolicyFormat},
          {"version", kPolicyVersion},
          {"kind", d.kind},
          {"env", {{"name", d.env_name}, {"config", d.env_config}}},
          {"config", d.learner_config},
          {"policy", d.body}};
}

PolicyDocument policy_from_json(const core::Json& json, const std::string& source) {
  if (!json.is_object()) throw core::Error(source + ": a policy file must be a JSON object");
  const auto format = core::get_field_or<std::string>(json, "format", source, "");
  if (format != kPolicyFormat) {
    throw core::Error(source + ": not a coral policy file (field \"format\" is \"" + format +
                      "\", expected \"" + kPolicyFormat + "\")");
  }
  const int version = core::get_field<int>(json, "version", source);
  if (version != kPolicyVersion) {
    throw core::Error(
        source + ": policy file version " + std::to_string(version) + " is not supported",
        "this coral reads version " + std::to_string(kPolicyVersion));
  }
  PolicyDocument d;
  d.source = source;
  d.kind = core::get_field<std::string>(json, "kind", source);
  const auto env = core::get_field<core::Json>(json, "env", source);
  d.env_name = core::get_field<std::string>(env, "name", source + ".env");
  d.env_config =
      core::get_field_or<core::Json>(env, "config", source + ".env", core::Json::object());
  d.learner_config = core::get_field_or<core::Json>(json, "config", source, core::Json::object());
  d.body = core::get_field<core::Json>(json, "policy", source);
  return d;
}

PolicyDocument read_policy_file(const std::filesystem::path& path) {
  return policy_from_json(core::read_json_file(path), path.string());
}

void write_policy_file(const std::filesystem::path& path, const PolicyDocument& document) {
  core::write_json_file(path, to_json(document));
}

core::Json TabularPolicy::to_json() const {
  return {{"num_states", num_states},
          {"num_actions", num_actions},
          {"actions", actions},
          {"action_values", action_values}};
}

TabularPolicy TabularPolicy::from_json(const core::Json& body, const std::string& source) {
  const std::string ctx = source + ".policy";
  TabularPolicy p;
  p.num_states = core::get_field<int>(body, "num_states", ctx);
  p.num_actions = core::get_field<int>(body, "num_actions", ctx);
  if (p.num_states < 1 || p.num_actions < 1) {
    throw core::Error(ctx + ": num_states and num_actions must be positive");
  }
  p.actions = core::get_field<std::vector<int>>(body, "actions", ctx);
  p.action_values = core::get_field<std::vector<double>>(body, "action_values", ctx);
  if (p.actions.size() != static_cast<std::size_t>(p.num_states)) {
    throw core::Error(ctx + ".actions has " + std::to_string(p.actions.size()) +
                      " entries, expected num_states = " + std::to_string(p.num_states));
  }
  if (p.action_values.size() != static_cast<std::size_t>(p.num_states) * p.num_actions) {
    throw core::Error(ctx + ".action_values has " + std::to_string(p.action_values.size()) +
                      " entries, expected num_states × num_actions = " +
                      std::to_string(p.num_states * p.num_actions));
  }
  for (std::size_t s = 0; s < p.actions.size(); ++s) {
    if (p.actions[s] < -1 || p.actions[s] >= p.num_actions) {
      throw core::Error(ctx + ".actions[" + std::to_string(s) +
                        "] = " + std::to_string(p.actions[s]) + " is not an action");
    }
  }
  for (std::size_t k = 0; k < p.action_values.size(); ++k) {
    if (!std::isfinite(p.action_values[k])) {
      throw core::Error(ctx + ".action_values[" + std::to_string(k) + "] is not a finite number");
    }
  }
  return p;
}

}  // namespace coral::policy
