#pragma once
/// \file
/// Reading a team policy file (kind "team-linear", policy/team_policy.h) for a team of a known
/// size: the one check every consumer needs before a policy drives robots or an arena.

#include <filesystem>
#include <optional>

#include "policy/policy_file.h"
#include "policy/team_policy.h"

namespace coral::policy {

/// Throws `core::Error` naming the document's file and its kind unless it is "team-linear".
void require_team_policy(const PolicyDocument& document);

/// The team policy of `document`; with `expected_agents`, throws `core::Error` naming the file,
/// the number of agents the policy drives and the number expected, and the remedy, when they
/// differ. Also throws (naming the file and field) for another kind or a malformed body.
TeamPolicy team_policy_from_document(const PolicyDocument& document,
                                     std::optional<int> expected_agents);

/// Reads the team policy file `path` (see `team_policy_from_document`; `std::nullopt`: a team of
/// any size). Throws `core::Error` naming the file when it cannot be read or parsed.
TeamPolicy read_team_policy_file(const std::filesystem::path& path,
                                 std::optional<int> expected_agents);

}  // namespace coral::policy
