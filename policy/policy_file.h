#pragma once
/// \file
/// The policy file: what learning produces and the platform consumes (DESIGN.md). A JSON object
///
///     {"format": "coral-policy", "version": 1, "kind": "<kind>",
///      "env": {"name": "...", "config": {...}},   // the environment it was learned on
///      "config": {...},                            // the learner's configuration
///      "policy": {...}}                            // the kind's own body
///
/// Kinds: "tabular" (this file's `TabularPolicy`); later kinds add their own bodies. Reading
/// checks the envelope and names the field that is wrong.

#include <filesystem>
#include <string>
#include <vector>

#include "core/json.h"

namespace coral::policy {

inline constexpr const char* kPolicyFormat = "coral-policy";
inline constexpr int kPolicyVersion = 1;

/// A parsed policy file.
struct PolicyDocument {
  std::string kind;
  std::string env_name;
  core::Json env_config;
  core::Json learner_config;
  core::Json body;
  std::string source = "policy";  ///< the file name, for error messages
};

/// Builds the JSON of a policy document.
core::Json to_json(const PolicyDocument& document);

/// Checks the envelope of `json` and returns the document; `source` names it in errors.
PolicyDocument policy_from_json(const core::Json& json, const std::string& source);

/// Reads and checks a policy file.
PolicyDocument read_policy_file(const std::filesystem::path& path);

/// Writes a policy file.
void write_policy_file(const std::filesystem::path& path, const PolicyDocument& document);

/// A greedy tabular policy with its action values.
struct TabularPolicy {
  int num_states = 0;
  int num_actions = 0;
  std::vector<double> action_values;  ///< row per state
  std::vector<int> actions;           ///< greedy action per state (−1 where terminal)

  core::Json to_json() const;
  /// Throws `core::Error` naming `source` and the field when sizes or values are wrong.
  static TabularPolicy from_json(const core::Json& body, const std::string& source);
};

}  // namespace coral::policy
