#pragma once
/// \file
/// The content language of the mission (ontology `coral-arena`, language `fipa-sl`), and the
/// DF conversations the broker and the robot agents hold over ACL.
///
/// The broker's request names the task as a FIPA-SL action, as FIPA-Agent-Management does:
///
///     ((action (agent-identifier :name robot0@coral) (navigate :task landmarks)))
///
/// `:task` is `landmarks` (cover the landmarks, wait, report, then drive back to the stations)
/// or `stations` (be back at the stations). The robot answers `agree` with
/// `((action …) true)`, then `inform` with `((done (action …)))` when its goals are covered, or
/// `failure` with `((action …) (collision "…"))` (or `stale-camera`, `timeout`); a request it
/// cannot take now is refused with `((action …) (busy "…"))`.

#include <optional>
#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/sl_expression.h"
#include "platform/df_directory.h"

namespace coral::robots::agents {

/// The mission's ontology.
inline constexpr const char* kArenaOntology = "coral-arena";
/// DF service type of the broker.
inline constexpr const char* kBrokerService = "broker";
/// DF service type of a robot agent.
inline constexpr const char* kRobotService = "robot";

/// The two tasks of the scenario (SPEC §4).
inline constexpr const char* kLandmarksTask = "landmarks";
inline constexpr const char* kStationsTask = "stations";

/// A navigate request, read back.
struct NavigateAction {
  /// The whole `(action <actor> (navigate :task …))` term (echoed in the answers).
  acl::SlExpression action;
  /// "landmarks" or "stations".
  std::string task;
};

/// The content of a request asking `actor` to carry out `task`.
std::string navigate_content(const acl::AgentId& actor, const std::string& task);
/// Reads a navigate request; throws platform::NotUnderstood naming what is wrong (bad SL, other
/// verb, missing or unknown task).
NavigateAction parse_navigate(const acl::AclMessage& request);

/// The agents named in the DF's answer (platform::df_search_result) sorted by name, or nothing when
/// the answer is unreadable (logged, naming `reader`).
std::optional<std::vector<acl::AgentId>> sorted_search_result(const std::string& reader,
                                                              const acl::AclMessage& inform);

}  // namespace coral::robots::agents
