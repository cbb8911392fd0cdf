#pragma once
/// \file
/// The fleet's task for `coral demo --task any` (issue 16): the goal-assigned policy (a file, or
/// the one built into the binary, data/policies/fleet_assigned.json), the goals and starts drawn
/// from the seed, and `--kill ROBOT@SECONDS`.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "policy/fleet_policy.h"
#include "robots/agents/mission.h"

namespace coral::apps {

/// The built-in policy's bytes (generated from data/policies/fleet_assigned.json at build time).
std::string_view embedded_fleet_policy();

/// The fleet policy of `path`, or the built-in one when `path` is empty; throws core::Error
/// naming the file and field.
std::shared_ptr<const policy::FleetPolicy> load_fleet_policy(const std::string& path);

/// The thesis' mission with the shared goal-assigned policy (`coral demo --policy shared`, `coral
/// robot --policy-shared`; issue 34): the landmarks and stations of the arena for `robots`
/// robots (envs::arena_for), the policy of `path` (empty: the built-in one) and the platform's
/// shield. Throws core::Error naming the file and field.
robots::agents::SharedTasks thesis_shared_tasks(const std::string& path, int robots);

/// "robot3@5.5" or "3@5.5": robot 3 killed 5.5 simulated seconds in. Throws CLI::ValidationError
/// (exit status 2) naming the option and what is wrong (no '@', a robot outside 0 … robots − 1,
/// a time that is not a number ≥ 0).
robots::agents::FleetTask::Kill parse_kill(const std::string& text, int robots);

/// `config.fleet` and `config.starts` for `robots` robots and `goals` goals drawn from `seed`.
void set_fleet_task(robots::agents::MissionConfig& config,
                    std::shared_ptr<const policy::FleetPolicy> policy, int goals,
                    const std::vector<std::string>& kills);

}  // namespace coral::apps
