#include "algos/marl/presets.h"

#include "core/error.h"

namespace coral::algos::marl {

MappoConfig mappo_preset(const std::string& name) {
  MappoConfig config;  // the paper's
  if (name == "paper") return config;
  if (name != "coral")
    throw core::Error("unknown preset \"" + name + "\"",
                      "use coral (the default, the recipe that learns) or paper (the MAPPO "
                      "paper's settings)");
  config.env_steps = 3'000'000;
  config.envs = 32;
  config.epochs = 5;
  config.time_feature = true;
  config.assigned_landmark = true;
  return config;
}

FleetPpoConfig fleet_ppo_preset(const std::string& name, envs::fleet::Task task, int robots) {
  FleetPpoConfig config;  // the thesis' arena
  config.env.task = task;
  const bool any = task == envs::fleet::Task::kAny;
  if (name == "thesis") {
    config.env.robots = robots > 0 ? robots : 2;
    return config;
  }
  if (name != "coral")
    throw core::Error("unknown preset \"" + name + "\"",
                      "use coral (the default, the recipe that learns) or thesis (the thesis' "
                      "rewards and moves)");
  const int n = robots > 0 ? robots : (any ? 8 : 16);
  config.env.robots = n;
  config.env.shaping = true;
  config.env.shield = true;
  config.env.goal_scale = 8;
  config.env.max_steps = 500;
  config.env.free_goals = any;
  for (int stage = 4; stage < n; stage *= 2) config.curriculum.push_back(stage);
  config.robot_steps = static_cast<long long>(n) * (any ? 4'000'000 : 1'500'000);
  return config;
}

}  // namespace coral::algos::marl
