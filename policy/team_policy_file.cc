#include "policy/team_policy_file.h"

#include <string>

#include "core/error.h"

namespace coral::policy {

void require_team_policy(const PolicyDocument& document) {
  if (document.kind != kTeamLinearKind) {
    throw core::Error(document.source + ": a policy of kind \"" + document.kind +
                          "\", not a team policy (kind \"" + kTeamLinearKind + "\")",
                      "use the policy.json of coral arena train or coral marl train, or a table "
                      "from coral arena import-table");
  }
}

TeamPolicy team_policy_from_document(const PolicyDocument& document,
                                     std::optional<int> expected_agents) {
  require_team_policy(document);
  auto team = TeamPolicy::from_json(document.body, document.source);
  if (expected_agents && team.num_agents() != *expected_agents) {
    const std::string found = std::to_string(team.num_agents());
    const std::string expected = std::to_string(*expected_agents);
    throw core::Error(
        document.source + ": the policy drives " + found + " agents, " + expected + " expected",
        "use a policy learned for " + expected + " agents, e.g. by coral arena " +
            "train --robots " + expected + ", or run with " + found + " agents");
  }
  return team;
}

TeamPolicy read_team_policy_file(const std::filesystem::path& path,
                                 std::optional<int> expected_agents) {
  return team_policy_from_document(read_policy_file(path), expected_agents);
}

}  // namespace coral::policy
