#include "robots/agents/goal_driver.h"

#include <cmath>

#include "core/error.h"

namespace coral::robots::agents {

GoalDriver::GoalDriver(policy::FleetPolicy policy, ShieldSettings settings)
    : policy_(std::move(policy)), settings_(settings) {
  if (!(settings_.margin >= 0))
    throw core::Error("robot agent: the shield's margin must be ≥ 0, not " +
                      std::to_string(settings_.margin));
}

void GoalDriver::reset() {
  detour_.clear();
  standing_ = 0;
}

GoalMove GoalDriver::decide(policy::XY self, policy::XY goal, const std::vector<policy::XY>& others,
                            core::Rng& rng) {
  GoalMove move;
  move.action = policy_.act(self, goal, others, rng);
  if (!settings_.enabled) return move;
  const auto& spec = policy_.spec();
  // The margin is kept from the robots that moved since our last look; a robot standing still
  // (holding its goal, waiting for one) is kept the simulated step's clearance.
  moving_.clear();
  still_.clear();
  for (std::size_t q = 0; q < others.size(); ++q) {
    const bool moved = q >= previous_.size() ||
                       std::hypot(others[q].x - previous_[q].x, others[q].y - previous_[q].y) > 0.5;
    (moved ? moving_ : still_).push_back(others[q]);
  }
  previous_ = others;
  const double clearance = spec.collision_distance + spec.move;
  auto allowed = [&](int a) {
    return policy::shield_allows(spec, self, a, still_, clearance) &&
           policy::shield_allows(spec, self, a, moving_, clearance + settings_.margin);
  };
  if (!allowed(move.action)) {
    move.action = policy::FleetObservationSpec::kStay;
    move.shielded = true;
  }
  // Stuck (the policy's move barred, or it stays, look after look): a detour planned around the
  // robots as they stand now, followed while the shield allows it, then the policy again; with
  // no detour nearer the goal, a few moves in a random allowed direction.
  if (const int planned = policy::next_planned_move(detour_, allowed); planned >= 0) {
    move.action = planned;
  } else {
    detour_.clear();
  }
  standing_ = move.action == policy::FleetObservationSpec::kStay ? standing_ + 1 : 0;
  if (settings_.escape_after > 0 && standing_ >= settings_.escape_after) {
    standing_ = 0;
    detour_ = policy::plan_escape(spec, self, goal, others, clearance, settings_.detour_radius,
                                  settings_.escape_moves, rng, allowed);
    if (const int planned = policy::next_planned_move(detour_, allowed); planned >= 0) {
      move.action = planned;
      move.escaped = true;
    }
  }
  return move;
}

}  // namespace coral::robots::agents
