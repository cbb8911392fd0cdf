#pragma once
/// \file
/// The fleet's goal-assigned shared policy on the platform (issue 16): a "shared-actor" policy
/// file trained on the fleet arena's assigned task (`coral arena train --task assigned`, envs
/// "fleet_arena") and the observation it was trained on, built here from what a robot agent
/// has — its camera fix, the goal the broker gave it, the other robots' fixes — so that the
/// platform never includes the learning side (DESIGN.md).
///
/// The observation (envs/fleet/fleet.h states it; equality with the environment's is tested in
/// algos/marl/fleet_ppo_test.cc): [x, y] / side; the goal relative to the robot, (gx − x,
/// gy − y) / side, then with goal_scale > 0 the same ÷ goal_scale clipped to [−1, 1]; then the
/// k nearest other robots, nearest first (ties by index), each (dx, dy, 1) with (dx, dy) ÷
/// neighbour_scale clipped to [−1, 1] (÷ side, unclipped, when neighbour_scale = 0), and
/// (0, 0, 0) where there are fewer than k others.
///
/// Actions are the arena's (thesis §5.1): 0–3 a move of `move` units along +x, +y, −x, −y
/// (sim::heading_for_action), 4 stay. The shield of the environment (Alshiekh et al. 2018) is
/// `shield_allows`: a move is made only if it ends at least `clearance` from every other robot.

#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "policy/policy_file.h"
#include "policy/shared_actor_file.h"
#include "policy/team_features.h"

namespace coral::policy {

/// The env name of the fleet arena's policy files.
inline constexpr const char* kFleetArenaEnv = "fleet_arena";

/// What the observation and the actions need of the environment's config (a policy file's
/// "env" config, envs/fleet FleetConfig::to_json).
struct FleetObservationSpec {
  int side = 400;
  int move = 4;
  int neighbours = 4;
  double neighbour_scale = 40;
  double goal_scale = 0;
  double success_distance = 5;
  double collision_distance = 10;
  bool shield = false;  ///< trained with the shield: the platform should keep it too

  static constexpr int kActions = 5;
  static constexpr int kStay = 4;
  int observation_size() const { return 2 + 2 + (goal_scale > 0 ? 2 : 0) + 3 * neighbours; }
  /// Reads the fields above from an env config; throws core::Error naming `source` and the
  /// field, or saying the task is not "assigned" (the only task a robot told its goal runs).
  static FleetObservationSpec from_env_config(const core::Json& config, const std::string& source);
};

/// Writes robot `self`'s observation into `out` (spec.observation_size() floats). `others` are
/// the other robots' positions (the robot itself left out); `scratch` is reused between calls.
void fleet_observation(const FleetObservationSpec& spec, XY self, XY goal,
                       std::span<const XY> others, std::span<float> out, std::vector<int>& scratch);

/// The end of `action` (0–4) from `at`: `move` units along the action's axis (4: no move).
XY fleet_move(const FleetObservationSpec& spec, XY at, int action);

/// True if moving from `self` by `action` ends at least `clearance` from every one of `others`
/// (staying is always allowed).
bool shield_allows(const FleetObservationSpec& spec, XY self, int action,
                   std::span<const XY> others, double clearance);

/// A detour for a robot that stands: breadth-first over the lattice of moves within `radius`
/// moves of `self`, through points inside the arena [0, side]² and at least `clearance` from
/// every one of `others`, to the reachable point nearest `goal` (ties: fewest moves, then the
/// order +x, +y, −x, −y). Returns its actions, or none when no reachable point is nearer the
/// goal than `self` by at least one move.
std::vector<int> fleet_detour(const FleetObservationSpec& spec, XY self, XY goal,
                              std::span<const XY> others, double clearance, int radius);

/// The recovery of a robot that has stood too long (the fleet robot agent's, and `coral arena
/// eval --escape-after`): a detour planned around `others` (fleet_detour), or, when none gets
/// nearer the goal, `escape_moves` moves in the first direction that `allowed` lets it take,
/// trying +x, +y, −x, −y round from a random one (one draw of `rng`). Empty when neither helps.
template <class Allowed>
std::vector<int> plan_escape(const FleetObservationSpec& spec, XY self, XY goal,
                             std::span<const XY> others, double clearance, int radius,
                             int escape_moves, core::Rng& rng, const Allowed& allowed) {
  std::vector<int> plan = fleet_detour(spec, self, goal, others, clearance, radius);
  if (plan.empty()) {
    const int first = static_cast<int>(rng.below(4));
    for (int d = 0; d < 4 && plan.empty(); ++d)
      if (allowed((first + d) % 4))
        plan.assign(static_cast<std::size_t>(escape_moves), (first + d) % 4);
  }
  return plan;
}

/// The plan's next move, taken off it, if `allowed` lets it be made now; −1 (the plan kept as
/// it is) otherwise, or when the plan is empty.
template <class Allowed>
int next_planned_move(std::vector<int>& plan, const Allowed& allowed) {
  if (plan.empty() || !allowed(plan.front())) return -1;
  const int action = plan.front();
  plan.erase(plan.begin());
  return action;
}

/// A fleet policy file: the shared actor and its observation.
class FleetPolicy {
 public:
  FleetPolicy(SharedActorPolicy actor, FleetObservationSpec spec);
  const FleetObservationSpec& spec() const { return spec_; }
  const SharedActorPolicy& actor() const { return actor_; }

  /// The action (0–4) of the robot at `self` going to `goal` among `others`, by the file's
  /// action rule (`rng` is drawn from only by "sample"). Allocates nothing once warm.
  int act(XY self, XY goal, std::span<const XY> others, core::Rng& rng);

 private:
  SharedActorPolicy actor_;
  FleetObservationSpec spec_;
  std::vector<float> observation_;
  std::vector<int> scratch_;
};

/// Reads a fleet policy file (kind "shared-actor", env "fleet_arena", task "assigned"); throws
/// core::Error naming the file and what is wrong.
FleetPolicy read_fleet_policy(const PolicyDocument& document);

}  // namespace coral::policy
