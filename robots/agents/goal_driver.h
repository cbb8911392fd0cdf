#pragma once
/// \file
/// A robot driving to one goal with the fleet's shared goal-assigned policy behind the shield
/// (policy/fleet_policy.h; Alshiekh et al. 2018), one decision per look: the policy's action,
/// made a stay when the shield bars it, and the recovery of a robot that has stood too long.
/// Used by the fleet's robot agent (fleet_robot_agent.h) and by the thesis' robot agent when it
/// drives with the shared policy (task_motion.h, issue 34), so both keep robots apart alike.
///
/// The shield: a move is made only if it ends at least collision_distance + move from every
/// other robot's latest fix, and `margin` more from a robot that moved since the last look. The
/// margin covers what the simulated step does not have: robots act one after another, not
/// together, and a moving robot's fix is a camera frame old; 4 units (one move) is the default.
/// A robot standing still keeps only the simulated step's clearance, which the policy was
/// trained with: more would bar moves it learned to make past a robot holding its goal.
///
/// The recovery: after escape_after looks in a row without a move (the policy's move barred, or
/// it stays), a detour planned within detour_radius moves around the robots as they stand
/// (policy::fleet_detour), or with none nearer the goal escape_moves moves in one allowed
/// direction drawn at random; followed while the shield allows. The policy, trained on fleets
/// that all move together, can otherwise wait for ever on a robot that will not move.

#include <vector>

#include "core/rng.h"
#include "policy/fleet_policy.h"

namespace coral::robots::agents {

/// The shield and the recovery of a robot driving with the goal-assigned policy.
struct ShieldSettings {
  bool enabled = true;    ///< keep the shield (off: the policy alone, and no recovery)
  double margin = 4.0;    ///< over collision_distance + move from moving robots (above)
  int escape_after = 10;  ///< looks without a move before a detour (0: never)
  int detour_radius = 15;
  int escape_moves = 5;
};

/// One look's decision.
struct GoalMove {
  int action = policy::FleetObservationSpec::kStay;  ///< 0 … 3 a move, kStay no move
  bool shielded = false;  ///< the shield turned the policy's move into a stay
  bool escaped = false;   ///< a detour or escape started at this look
};

/// The decisions of one robot on its way to a goal; keeps the last look's fixes (who moved) and
/// the detour being followed.
class GoalDriver {
 public:
  /// Throws core::Error when the margin is negative or not a number.
  GoalDriver(policy::FleetPolicy policy, ShieldSettings settings);

  const policy::FleetPolicy& policy() const { return policy_; }
  const ShieldSettings& settings() const { return settings_; }
  /// A new goal: no detour, no standing count (the last look's fixes stay: who moves next).
  void reset();
  /// The move of the robot at `self` towards `goal`, the other robots at `others`.
  GoalMove decide(policy::XY self, policy::XY goal, const std::vector<policy::XY>& others,
                  core::Rng& rng);

 private:
  policy::FleetPolicy policy_;
  ShieldSettings settings_;
  std::vector<policy::XY> previous_, moving_, still_;
  std::vector<int> detour_;  // the actions of a detour being followed
  int standing_ = 0;
};

}  // namespace coral::robots::agents
