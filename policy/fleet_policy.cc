#include "policy/fleet_policy.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::policy {

FleetObservationSpec FleetObservationSpec::from_env_config(const core::Json& config,
                                                           const std::string& source) {
  const std::string context = source + ": env.config";
  if (!config.is_object())
    throw core::Error(context + " is not an object", "a fleet policy comes from coral arena train");
  const auto task = core::get_field<std::string>(config, "task", context);
  if (task != "assigned")
    throw core::Error(context + ".task is \"" + task + "\", expected \"assigned\"",
                      "robots told their goal run a policy trained with --task assigned");
  FleetObservationSpec s;
  s.side = core::get_field<int>(config, "side", context);
  s.move = core::get_field<int>(config, "move", context);
  s.neighbours = core::get_field<int>(config, "neighbours", context);
  s.neighbour_scale = core::get_field<double>(config, "neighbour_scale", context);
  s.goal_scale = core::get_field_or<double>(config, "goal_scale", context, 0.0);
  s.success_distance = core::get_field<double>(config, "success_distance", context);
  s.collision_distance = core::get_field<double>(config, "collision_distance", context);
  s.shield = core::get_field_or<bool>(config, "shield", context, false);
  auto positive = [&](bool ok, const std::string& field) {
    if (!ok) throw core::Error(context + "." + field + " is out of range", "must be positive");
  };
  positive(s.side > 0, "side");
  positive(s.move > 0, "move");
  positive(s.neighbours >= 0 && s.neighbours <= 64, "neighbours");
  positive(s.neighbour_scale >= 0 && std::isfinite(s.neighbour_scale), "neighbour_scale");
  positive(s.goal_scale >= 0 && std::isfinite(s.goal_scale), "goal_scale");
  positive(s.success_distance > 0, "success_distance");
  positive(s.collision_distance > 0, "collision_distance");
  return s;
}

void fleet_observation(const FleetObservationSpec& spec, XY self, XY goal,
                       std::span<const XY> others, std::span<float> out,
                       std::vector<int>& scratch) {
  core::require(out.size() == static_cast<std::size_t>(spec.observation_size()),
                "fleet observation: the buffer must hold observation_size() floats");
  const float inv = 1.0f / static_cast<float>(spec.side);
  auto clip = [](float v) { return std::clamp(v, -1.0f, 1.0f); };
  float* o = out.data();
  *o++ = static_cast<float>(self.x) * inv;
  *o++ = static_cast<float>(self.y) * inv;
  const auto gdx = static_cast<float>(goal.x - self.x), gdy = static_cast<float>(goal.y - self.y);
  *o++ = gdx * inv;
  *o++ = gdy * inv;
  if (spec.goal_scale > 0) {
    const auto g = static_cast<float>(1.0 / spec.goal_scale);
    *o++ = clip(gdx * g);
    *o++ = clip(gdy * g);
  }
  // The k nearest others, nearest first, ties by index.
  scratch.resize(others.size());
  for (std::size_t q = 0; q < others.size(); ++q) scratch[q] = static_cast<int>(q);
  auto distance = [&](int q) {
    const double dx = self.x - others[static_cast<std::size_t>(q)].x;
    const double dy = self.y - others[static_cast<std::size_t>(q)].y;
    return std::sqrt(dx * dx + dy * dy);
  };
  const auto take = std::min<std::size_t>(static_cast<std::size_t>(spec.neighbours), others.size());
  std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(take),
                    scratch.end(), [&](int a, int b) {
                      const double da = distance(a), db = distance(b);
                      return da < db || (da == db && a < b);
                    });
  const bool local = spec.neighbour_scale > 0;
  const float scale = local ? static_cast<float>(1.0 / spec.neighbour_scale) : inv;
  for (std::size_t r = 0; r < static_cast<std::size_t>(spec.neighbours); ++r) {
    if (r < take) {
      const XY p = others[static_cast<std::size_t>(scratch[r])];
      const float dx = static_cast<float>(p.x - self.x) * scale;
      const float dy = static_cast<float>(p.y - self.y) * scale;
      *o++ = local ? clip(dx) : dx;
      *o++ = local ? clip(dy) : dy;
      *o++ = 1.0f;
    } else {
      *o++ = 0.0f;
      *o++ = 0.0f;
      *o++ = 0.0f;
    }
  }
}

XY fleet_move(const FleetObservationSpec& spec, XY at, int action) {
  switch (action) {
    case 0:
      return {at.x + spec.move, at.y};
    case 1:
      return {at.x, at.y + spec.move};
    case 2:
      return {at.x - spec.move, at.y};
    case 3:
      return {at.x, at.y - spec.move};
    default:
      return at;
  }
}

bool shield_allows(const FleetObservationSpec& spec, XY self, int action,
                   std::span<const XY> others, double clearance) {
  if (action == FleetObservationSpec::kStay) return true;
  const XY end = fleet_move(spec, self, action);
  return std::none_of(others.begin(), others.end(), [&](const XY& p) {
    return std::hypot(end.x - p.x, end.y - p.y) < clearance;
  });
}

std::vector<int> fleet_detour(const FleetObservationSpec& spec, XY self, XY goal,
                              std::span<const XY> others, double clearance, int radius) {
  const int width = 2 * radius + 1;
  auto at = [&](int i, int j) { return XY{self.x + i * spec.move, self.y + j * spec.move}; };
  auto free = [&](const XY& p) {
    if (p.x < 0 || p.y < 0 || p.x > spec.side || p.y > spec.side) return false;
    return std::none_of(others.begin(), others.end(),
                        [&](const XY& q) { return std::hypot(p.x - q.x, p.y - q.y) < clearance; });
  };
  auto distance = [&](const XY& p) { return std::hypot(p.x - goal.x, p.y - goal.y); };
  // Breadth-first from the centre; `from` holds each reached cell's action into it.
  std::vector<int> from(static_cast<std::size_t>(width * width), -1), queue;
  const int centre = radius * width + radius;
  from[static_cast<std::size_t>(centre)] = FleetObservationSpec::kStay;
  queue.push_back(centre);
  int best = centre;
  double best_distance = distance(self) - spec.move;  // a detour must gain at least a move
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head], i = cell % width - radius, j = cell / width - radius;
    if (cell != centre && distance(at(i, j)) < best_distance - 1e-9) {
      best = cell;
      best_distance = distance(at(i, j));
    }
    for (int a = 0; a < 4; ++a) {
      const int ni = i + (a == 0) - (a == 2), nj = j + (a == 1) - (a == 3);
      if (ni < -radius || ni > radius || nj < -radius || nj > radius) continue;
      const int next = (nj + radius) * width + (ni + radius);
      if (from[static_cast<std::size_t>(next)] >= 0 || !free(at(ni, nj))) continue;
      from[static_cast<std::size_t>(next)] = a;
      queue.push_back(next);
    }
  }
  std::vector<int> actions;
  for (int cell = best; cell != centre;) {
    const int a = from[static_cast<std::size_t>(cell)];
    actions.push_back(a);
    const int i = cell % width - radius - (a == 0) + (a == 2);
    const int j = cell / width - radius - (a == 1) + (a == 3);
    cell = (j + radius) * width + (i + radius);
  }
  std::reverse(actions.begin(), actions.end());
  return actions;
}

FleetPolicy::FleetPolicy(SharedActorPolicy actor, FleetObservationSpec spec)
    : actor_(std::move(actor)),
      spec_(spec),
      observation_(static_cast<std::size_t>(spec.observation_size())) {
  if (actor_.is_continuous())
    throw core::Error(
        "fleet policy: a continuous actor (action_rule deterministic)",
        "a robot takes one of the fleet arena's 5 moves: train with coral arena train");
  if (actor_.observation_size() != spec_.observation_size())
    throw core::Error(
        "fleet policy: the network reads " + std::to_string(actor_.observation_size()) +
            " numbers, the fleet observation has " + std::to_string(spec_.observation_size()),
        "the policy file's env config and network disagree");
  if (actor_.num_actions() != FleetObservationSpec::kActions)
    throw core::Error("fleet policy: the network has " + std::to_string(actor_.num_actions()) +
                      " actions, the fleet arena 5");
}

int FleetPolicy::act(XY self, XY goal, std::span<const XY> others, core::Rng& rng) {
  fleet_observation(spec_, self, goal, others, observation_, scratch_);
  return actor_.act(observation_, rng);
}

FleetPolicy read_fleet_policy(const PolicyDocument& document) {
  if (document.env_name != kFleetArenaEnv)
    throw core::Error(document.source + ": env is \"" + document.env_name + "\", expected \"" +
                          kFleetArenaEnv + "\"",
                      "a fleet policy comes from coral arena train --task assigned");
  auto spec = FleetObservationSpec::from_env_config(document.env_config, document.source);
  auto actor = read_shared_actor(document);
  try {
    return FleetPolicy(std::move(actor), spec);
  } catch (const core::Error& e) {
    throw core::Error(document.source + ": " + e.what());
  }
}

}  // namespace coral::policy
