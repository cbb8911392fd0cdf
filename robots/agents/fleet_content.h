#pragma once
/// \file
/// The contents of the fleet's Contract Net (issue 16; protocol fipa-contract-net, SC00029;
/// ontology `coral-arena`, language `fipa-sl`). Goals are points of the arena with an id:
///
///     cfp              ((reach :goals (sequence (goal :id 3 :x 120 :y 40) …)))
///     propose          ((costs (sequence (cost :goal 3 :value 95.2) …)))   one per goal
///     refuse           ((busy "…"))  or  ((no-fix "…"))
///     accept-proposal  ((reach :goal (goal :id 3 :x 120 :y 40)))
///     reject-proposal  ((reach :goals (sequence …)))          (the cfp's, echoed)
///     inform           ((done (reach :goal (goal :id 3 …))))  the robot holds its goal
///     failure          ((reach :goal (goal …)) (collision "…"))   (or stale-camera, timeout)
///
/// A robot's cost of a goal is its travel distance there: the Euclidean distance from its
/// camera fix (the fleet's policy file holds the actor only, no critic to estimate a value).

#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/sl_expression.h"

namespace coral::robots::agents {

/// One goal of a fleet task.
struct FleetGoal {
  int id = 0;
  double x = 0, y = 0;
  bool operator==(const FleetGoal&) const = default;
};

/// A robot's cost of one goal.
struct GoalCost {
  int goal = 0;
  double value = 0;
};

std::string cfp_content(const std::vector<FleetGoal>& goals);
std::string costs_content(const std::vector<GoalCost>& costs);
std::string accept_content(const FleetGoal& goal);
std::string goal_done_content(const FleetGoal& goal);
std::string goal_failure_content(const FleetGoal& goal, const std::string& proposition,
                                 const std::string& detail);
std::string refuse_content(const std::string& proposition, const std::string& detail);

/// Readers; each throws platform::NotUnderstood naming what is wrong (bad SL, another verb, a
/// missing slot, a number that is not finite, a goal id repeated).
std::vector<FleetGoal> parse_cfp(const acl::AclMessage& cfp);
std::vector<GoalCost> parse_costs(const acl::AclMessage& propose);
FleetGoal parse_accept(const acl::AclMessage& accept);
/// The goal an inform or failure is about.
FleetGoal parse_goal_result(const acl::AclMessage& result);

}  // namespace coral::robots::agents
