#pragma once
/// \file
/// Reference episodes of MPE2's simple_spread_v3 (the format of data/mpe/*.json): `params` {N,
/// local_ratio, max_cycles, continuous_actions}, `initial_state` {agent_pos, agent_vel,
/// landmark_pos} and `steps[].actions` are what a replay reads. The replay writes the same
/// structure with coral's numbers: `reset_obs` and, per step, `t`, `actions`, `u`, `obs`,
/// `rewards`, `collisions`, `terminations`, `truncations`, `state_after` {agent_pos, agent_vel}.

#include <string>

#include "core/json.h"

namespace coral::envs::mpe {

/// Plays the reference's actions from its initial state; throws core::Error naming `context`
/// (e.g. the file) and the field that is missing or wrong.
core::Json replay_reference(const core::Json& reference, const std::string& context);

}  // namespace coral::envs::mpe
