#pragma once
/// \file
/// The landmark an agent of simple_spread takes under the team's optimal assignment, computed
/// from that agent's own observation alone (decentralized: MPE's simple_spread_v3 observation
/// holds every landmark's and every other agent's position relative to the agent, MPE.md, so
/// each agent can solve the same assignment the assignment baseline solves with global
/// information). Costs are agent–landmark distances; core/assignment.h gives the least total.
/// Every agent's table holds the same distances (up to float rounding), so the agents agree.
///
/// The observation's layout (6N numbers): own velocity (2), own position (2), the N landmarks
/// relative (2N), the N − 1 other agents relative (2(N − 1)), their communication (2(N − 1)).
///
/// Used as the shared actor's "assigned-landmark" input (shared_actor_file.h): the network reads
/// the assigned landmark's relative position (2 numbers) and then the observation.

#include <span>
#include <vector>

#include "core/assignment.h"

namespace coral::policy {

class SpreadAssignment {
 public:
  /// The index (0 … N − 1) of the landmark this agent takes; `observation` has 6N numbers.
  /// Throws core::Error when the size is not a multiple of 6. Allocates nothing once a team of
  /// this size has been solved.
  int landmark(std::span<const float> observation);
  /// Writes the assigned landmark's relative position (2 numbers) to `out`.
  void assigned_input(std::span<const float> observation, float* out);

 private:
  core::AssignmentSolver solver_;
  std::vector<double> costs_;
};

}  // namespace coral::policy
