#pragma once
/// \file
/// The settings the training commands start from, by name (issue 26): the command's bare form
/// runs the recipe that learns, a paper's or the thesis' settings are a named preset, and every
/// option given on the command line overrides its preset's value.
///
/// `coral mpe train` (MappoConfig):
///  - "coral", the default: the MAPPO paper's settings with the critic's time feature, the
///    actor's assigned landmark, 32 rollout environments, 5 epochs and 3 M environment steps.
///    It reaches the assignment baseline (−7.8 / −11.2 at N = 3 / 5, MPE.md): bench/RESULTS.md,
///    "Defaults that learn".
///  - "paper": MappoConfig's own defaults, the MAPPO paper's MPE settings (algos/marl/mappo.h):
///    128 environments, 10 epochs, 2 M steps, neither feature.
///
/// `coral arena train --task any|assigned` (FleetPpoConfig):
///  - "coral", the default: the shaping, the shield, goals seen within 8 units, a 500-step
///    timeout, for `any` the free goals; a curriculum 4, 8, … below N; 1.5 M robot-steps per robot
///    (`assigned`) or 4 M (`any`); 16 robots (`assigned`) or 8 (`any`) unless told. The README's
///    fleet recipes, `any` with twice their steps: at 16 M its transfer to 64 robots depends on
///    the seed (96.0 / 90.3 / 61.3 % for seeds 1 / 2 / 0), at 32 M it does not (bench/RESULTS.md).
///  - "thesis": the thesis' rewards and moves (SPEC §4: no shaping, no shield, 3000-step
///    timeout), FleetPpoConfig's defaults, the thesis' two robots unless told.

#include <string>

#include "algos/marl/fleet_ppo.h"
#include "algos/marl/mappo.h"

namespace coral::algos::marl {

/// "coral" or "paper"; throws core::Error naming the presets.
MappoConfig mappo_preset(const std::string& name);

/// "coral" or "thesis", for `task` and `robots` robots (0: the preset's team); throws
/// core::Error naming the presets.
FleetPpoConfig fleet_ppo_preset(const std::string& name, envs::fleet::Task task, int robots);

}  // namespace coral::algos::marl
