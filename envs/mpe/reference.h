#pragma once
/// \file
/// Reference episodes of MPE2 (data/mpe/*.json; the format is tools/mpe2_episodes.py's,
/// "mpe2-reference/2", and the older simple_spread files' without its format field): `env` (MPE2's
/// name, simple_spread_v3 if absent), `params` (MPE2's constructor options), `curriculum_stage`
/// (if any), `initial_state` {agent_pos, agent_vel, agent_c (optional), landmark_pos, memory (the
/// scenario's, by name: Scenario::memory)} and per step `actions` (an integer or the continuous
/// numbers per agent) and `draws` (the numbers MPE2's scenario drew in the step, where it draws)
/// are what a replay reads. The replay writes the same structure with coral's numbers:
/// `reset_obs` and, per step, `t`, `actions`, `u`, `obs`, `rewards`, `collisions`,
/// `terminations`, `truncations`, `state_after` {agent_pos, agent_vel, agent_c, landmark_pos,
/// memory}.

#include <string>

#include "core/json.h"

namespace coral::envs::mpe {

/// Plays the reference's actions from its initial state; throws core::Error naming `context`
/// (e.g. the file) and the field that is missing or wrong.
core::Json replay_reference(const core::Json& reference, const std::string& context);

}  // namespace coral::envs::mpe
