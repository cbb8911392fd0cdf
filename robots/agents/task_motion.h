#pragma once
/// \file
/// How a robot agent of the thesis' mission (robot_agent.h, SPEC §6.1) chooses its moves in a
/// task, one action per look from every robot's camera fix. Two implementations:
/// - TeamMotion, the thesis': the task's learned team policy (MAAC, `coral arena train`); each
///   robot samples its own action from the team's policy over every robot's position. Faithful
///   for two robots; the MAAC policies keep no more than 4 robots apart (issue 34).
/// - SharedMotion (issue 34): the fleet's shared goal-assigned policy behind the shield
///   (goal_driver.h), each robot driving to its own goal of the task (and standing still while
///   within the success distance of it): landmark
///   `thesis_landmark_of(stations, landmarks)[k]` for robot k, which starts at station k, and
///   back to station k. Any team the arena holds (64 robots): the fleet's policy and shield
///   keep them apart.
/// The state machine, the conversation with the broker and the team's coverage rule (each goal
/// within the success distance of a different robot) are the robot agent's, whichever moves.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "policy/fleet_policy.h"
#include "policy/team_policy.h"
#include "robots/agents/goal_driver.h"

namespace coral::robots::agents {

class TaskMotion {
 public:
  virtual ~TaskMotion() = default;
  /// The robots of the team: the positions given to act() hold this many, robot k's at k.
  virtual int robots() const = 0;
  /// The goals of `task` ("landmarks" or "stations").
  virtual const std::vector<policy::XY>& goals(const std::string& task) const = 0;
  /// A new task starts (a detour of the last one is dropped).
  virtual void begin(const std::string& task) = 0;
  /// This robot's action in `task` from every robot's position: 0 … 3 a move
  /// (sim::heading_for_action), policy::FleetObservationSpec::kStay to stand still for a step.
  virtual GoalMove act(const std::string& task, const std::vector<policy::XY>& positions,
                       core::Rng& rng) = 0;
};

/// The thesis' team policies, one per task ("landmarks" and "stations"), for robot `robot` of
/// the team. Throws core::Error when a task has no policy, the two drive different teams or the
/// robot is not one of the team.
std::unique_ptr<TaskMotion> team_motion(std::map<std::string, policy::TeamPolicy> policies,
                                        int robot, bool greedy);

/// The thesis' two tasks driven with the fleet's shared goal-assigned policy.
struct SharedTasks {
  std::shared_ptr<const policy::FleetPolicy> policy;
  std::vector<policy::XY> landmarks, stations;  ///< as many as robots; robot k starts at station k
  ShieldSettings shield;
};

/// Robot k's landmark: the least total distance from the stations to the landmarks (Hungarian,
/// core/assignment.h), the allocation a broker would make for robots waiting at their stations,
/// computed alike by every robot from the layout alone. Throws core::Error when the counts differ.
std::vector<int> thesis_landmark_of(const std::vector<policy::XY>& stations,
                                    const std::vector<policy::XY>& landmarks);

/// Robot `robot` of `tasks`; throws core::Error when there is no policy, the landmarks and
/// stations differ in number, or the robot is not one of them.
std::unique_ptr<TaskMotion> shared_motion(const SharedTasks& tasks, int robot);

}  // namespace coral::robots::agents
