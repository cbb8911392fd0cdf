#pragma once
/// \file
/// MPE.md's (data/mpe/MPE.md) hand-written centralized baseline for simple_spread, the reference
/// the targets are measured against: at the episode's reset the agents are assigned to
/// landmarks by the Hungarian method on agent–landmark distances (core/assignment.h, global state);
/// then, at every step, each agent takes the discrete action whose 3-step lookahead ends closest to
/// its landmark. The lookahead takes the action now and then coasts (no force) for the other two
/// steps, integrating as the world does (world.h: p += v·dt, v ·= 1 − damping, then the
/// action's v += (u·accel/m)·dt), without contact forces: where the agent would be 3 steps on
/// if this were its last push.
/// Ties go to the lower action index (no-op first). MPE.md (data/mpe) does not say what the
/// lookahead does after the first step; coasting is the reading whose scores match its figures
/// (bench/RESULTS.md: holding the action for 3 steps scores 0.3–0.9 worse, beyond the sampling
/// error). It reads the true state, not observations:
/// a baseline, not a decentralized policy. It matches envs::mpe::DiscretePolicy (play.h).

#include <span>
#include <vector>

#include "core/assignment.h"
#include "envs/mpe/env.h"

namespace coral::envs::mpe {

class AssignmentBaseline {
 public:
  /// Every agent's action for the state `env` is in; the assignment is made on a reset state
  /// (env.steps() == 0) and kept for the episode.
  void operator()(const Env& env, std::span<int> actions);

  /// The landmark (0 … N − 1) agent i was assigned at the last reset; throws core::Error before
  /// the first call or for an agent it has not assigned. One baseline plays one Env at a time:
  /// its assignment is redone at each reset (or when the team's size changes), not per Env.
  int landmark_of(int agent) const;

  static constexpr int kLookahead = 3;

 private:
  core::AssignmentSolver solver_;
  std::vector<double> costs_;
  std::vector<int> landmark_of_;
};

}  // namespace coral::envs::mpe
