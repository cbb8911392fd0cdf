#include "envs/coverage/coverage_world.h"

#include <cmath>

namespace coral::envs {

namespace {
core::Json points_json(const std::vector<Point>& points) {
  core::Json out = core::Json::array();
  for (const auto& p : points) out.push_back({p.x, p.y});
  return out;
}

std::vector<Point> points_from(const core::Json& json, const std::string& field) {
  if (!json.is_array())
    throw core::Error("coverage config field \"" + field + "\" must be a list of [x, y]");
  std::vector<Point> out;
  for (const auto& p : json) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer()) {
      throw core::Error("coverage config field \"" + field +
                        "\" must be a list of [x, y] integers");
    }
    out.push_back({p[0].get<int>(), p[1].get<int>()});
  }
  return out;
}

constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
}  // namespace

void CoverageConfig::validate() const {
  const std::string ctx = name + " config";
  if (width < 1 || height < 1) throw core::Error(ctx + ": width and height must be positive");
  if (num_agents < 1 || num_agents > 64) throw core::Error(ctx + ": num_agents must be 1..64");
  if (static_cast<int>(goals.size()) != num_agents) {
    throw core::Error(ctx + ": " + std::to_string(goals.size()) + " goals for " +
                      std::to_string(num_agents) + " agents (need one goal per agent)");
  }
  auto inside = [&](const Point& p) {
    return p.x >= 1 && p.x <= width && p.y >= 1 && p.y <= height;
  };
  for (const auto& g : goals) {
    if (!inside(g))
      throw core::Error(ctx + ": goal (" + std::to_string(g.x) + "," + std::to_string(g.y) +
                        ") lies outside the area");
  }
  if (!random_start && static_cast<int>(starts.size()) != num_agents) {
    throw core::Error(ctx + ": fixed starts need one start per agent");
  }
  if (!starts.empty() && static_cast<int>(starts.size()) != num_agents) {
    throw core::Error(ctx + ": " + std::to_string(starts.size()) + " starts for " +
                      std::to_string(num_agents) + " agents");
  }
  for (const auto& s : starts) {
    if (!inside(s))
      throw core::Error(ctx + ": start (" + std::to_string(s.x) + "," + std::to_string(s.y) +
                        ") lies outside the area");
  }
  if (random_start && starts.empty() &&
      static_cast<long long>(width) * height < 2LL * num_agents + 1) {
    throw core::Error(ctx + ": the area is too small for random starts");
  }
  if (move < 1) throw core::Error(ctx + ": move must be at least 1");
  if (!(success_distance > 0) || !(collision_distance >= 0))
    throw core::Error(ctx + ": distances must be positive");
  if (max_steps < 1) throw core::Error(ctx + ": max_steps must be at least 1");
}

double CoverageConfig::max_distance() const { return std::hypot(width - 1, height - 1); }

core::Json CoverageConfig::to_json() const {
  return {{"name", name},
          {"width", width},
          {"height", height},
          {"move", move},
          {"goals", points_json(goals)},
          {"starts", points_json(starts)},
          {"random_start", random_start},
          {"num_agents", num_agents},
          {"step_reward", step_reward},
          {"success_reward", success_reward},
          {"collision_reward", collision_reward},
          {"success_distance", success_distance},
          {"collision_distance", collision_distance},
          {"max_steps", max_steps}};
}

CoverageConfig CoverageConfig::from_json(const core::Json& json) {
  const std::string ctx = "coverage config";
  CoverageConfig c;
  c.name = core::get_field_or<std::string>(json, "name", ctx, c.name);
  c.width = core::get_field<int>(json, "width", ctx);
  c.height = core::get_field<int>(json, "height", ctx);
  c.move = core::get_field_or<int>(json, "move", ctx, c.move);
  c.goals = points_from(core::get_field<core::Json>(json, "goals", ctx), "goals");
  c.starts = points_from(core::get_field_or<core::Json>(json, "starts", ctx, core::Json::array()),
                         "starts");
  c.random_start = core::get_field_or<bool>(json, "random_start", ctx, c.random_start);
  c.num_agents = core::get_field_or<int>(json, "num_agents", ctx, static_cast<int>(c.goals.size()));
  c.step_reward = core::get_field_or<double>(json, "step_reward", ctx, c.step_reward);
  c.success_reward = core::get_field_or<double>(json, "success_reward", ctx, c.success_reward);
  c.collision_reward =
      core::get_field_or<double>(json, "collision_reward", ctx, c.collision_reward);
  c.success_distance =
      core::get_field_or<double>(json, "success_distance", ctx, c.success_distance);
  c.collision_distance =
      core::get_field_or<double>(json, "collision_distance", ctx, c.collision_distance);
  c.max_steps = core::get_field_or<int>(json, "max_steps", ctx, c.max_steps);
  c.validate();
  return c;
}

CoverageWorld::CoverageWorld(CoverageConfig config) : config_(std::move(config)) {
  config_.validate();
  const int n = config_.num_agents;
  step_.observation.resize(n);
  step_.rewards.assign(n, 0.0);
  step_.terminated.assign(n, 0);
  step_.truncated.assign(n, 0);
  match_of_goal_.resize(n);
  visited_.resize(n);
  if (!config_.starts.empty()) step_.observation = config_.starts;
}

bool CoverageWorld::valid_start(const Positions& p) const {
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const auto& g : config_.goals) {
      if (p[i] == g) return false;
    }
    for (std::size_t k = i + 1; k < p.size(); ++k) {
      if (p[i] == p[k]) return false;
    }
  }
  return true;
}

const Positions& CoverageWorld::reset() {
  steps_ = 0;
  outcome_ = 0;
  Positions& p = step_.observation;
  if (!config_.random_start) {
    p = config_.starts;
  } else {
    for (;;) {
      // ceil(W·U) per coordinate (SPEC §4): uniform on 1..W.
      for (auto& point : p) {
        point.x = config_.width > 1 ? 1 + static_cast<int>(rng_.below(config_.width)) : 1;
        point.y = config_.height > 1 ? 1 + static_cast<int>(rng_.below(config_.height)) : 1;
      }
      if (valid_start(p)) break;
      if (!config_.starts.empty()) {
        p = config_.starts;  // the thesis' fallback: the fixed starts
        break;
      }
    }
  }
  std::fill(step_.rewards.begin(), step_.rewards.end(), 0.0);
  std::fill(step_.terminated.begin(), step_.terminated.end(), 0);
  std::fill(step_.truncated.begin(), step_.truncated.end(), 0);
  return p;
}

const Positions& CoverageWorld::reset_to(const Positions& positions) {
  if (!contains(positions))
    throw core::Error(config_.name + ": reset_to got positions outside the area");
  reset();
  step_.observation = positions;
  return step_.observation;
}

bool CoverageWorld::contains(const Positions& p) const {
  if (static_cast<int>(p.size()) != config_.num_agents) return false;
  for (const auto& q : p) {
    if (q.x < 1 || q.x > config_.width || q.y < 1 || q.y > config_.height) return false;
  }
  return true;
}

bool CoverageWorld::collided(const Positions& p) const {
  const double limit = config_.collision_distance * config_.collision_distance;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t k = i + 1; k < p.size(); ++k) {
      const double dx = p[i].x - p[k].x, dy = p[i].y - p[k].y;
      if (dx * dx + dy * dy < limit) return true;
    }
  }
  return false;
}

bool CoverageWorld::covered(const Positions& p) const {
  // A perfect matching of agents to goals over the pairs closer than the success distance
  // (Kuhn's augmenting paths; N is small).
  const int n = config_.num_agents;
  const double limit = config_.success_distance * config_.success_distance;
  auto near = [&](int agent, int goal) {
    const double dx = p[agent].x - config_.goals[goal].x, dy = p[agent].y - config_.goals[goal].y;
    return dx * dx + dy * dy < limit;
  };
  std::fill(match_of_goal_.begin(), match_of_goal_.end(), -1);
  for (int agent = 0; agent < n; ++agent) {
    std::fill(visited_.begin(), visited_.end(), 0);
    // Iterative DFS would be overkill for N ≤ 64; recursion depth is at most N.
    auto augment = [&](auto&& self, int a) -> bool {
      for (int g = 0; g < n; ++g) {
        if (!near(a, g) || visited_[g]) continue;
        visited_[g] = 1;
        if (match_of_goal_[g] < 0 || self(self, match_of_goal_[g])) {
          match_of_goal_[g] = a;
          return true;
        }
      }
      return false;
    };
    if (!augment(augment, agent)) return false;
  }
  return true;
}

const rl::ParallelStep<Positions>& CoverageWorld::step(std::span<const int> actions) {
  if (static_cast<int>(actions.size()) != config_.num_agents) {
    throw core::Error(config_.name + ": step got " + std::to_string(actions.size()) +
                      " actions for " + std::to_string(config_.num_agents) + " agents");
  }
  Positions& p = step_.observation;
  for (int i = 0; i < config_.num_agents; ++i) {
    const int a = actions[i] & 3;
    const int x = p[i].x + config_.move * kDx[a], y = p[i].y + config_.move * kDy[a];
    if (x >= 1 && x <= config_.width && y >= 1 && y <= config_.height) p[i] = {x, y};
  }
  ++steps_;
  double reward = config_.step_reward;
  outcome_ = 0;
  if (covered(p)) {
    reward = config_.success_reward;
    outcome_ = 1;
  }
  if (collided(p)) {  // last, and overriding success
    reward = config_.collision_reward;
    outcome_ = -1;
  }
  const bool terminated = outcome_ != 0;
  const bool truncated = !terminated && steps_ >= config_.max_steps;
  std::fill(step_.rewards.begin(), step_.rewards.end(), reward);
  std::fill(step_.terminated.begin(), step_.terminated.end(), terminated);
  std::fill(step_.truncated.begin(), step_.truncated.end(), truncated);
  return step_;
}

}  // namespace coral::envs
