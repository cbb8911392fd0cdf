#include "envs/fleet/fleet.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"

namespace coral::envs::fleet {

Task task_from_name(const std::string& name) {
  if (name == "any") return Task::kAny;
  if (name == "assigned") return Task::kAssigned;
  throw core::Error("unknown fleet task \"" + name + "\"", "use any or assigned");
}

std::string task_name(Task task) { return task == Task::kAny ? "any" : "assigned"; }

void FleetConfig::validate() const {
  auto check = [](bool ok, const std::string& what, const std::string& hint) {
    if (!ok) throw core::Error("fleet arena: " + what, hint);
  };
  check(robots >= 1, "robots = " + std::to_string(robots), "at least one robot");
  check(side >= 10 && move >= 1 && move < side,
        "side " + std::to_string(side) + ", move " + std::to_string(move),
        "a side of at least 10 and a move shorter than it");
  check(neighbours >= 1, "neighbours = " + std::to_string(neighbours), "k ≥ 1");
  check(goal_scale >= 0, "goal_scale = " + std::to_string(goal_scale),
        "a positive length, or 0 for none");
  check(neighbour_scale >= 0, "neighbour_scale = " + std::to_string(neighbour_scale),
        "a positive length, or 0 for the side");
  check(margin >= 1 && 2 * margin < side, "margin " + std::to_string(margin),
        "at least 1 and less than half the side");
  check(success_distance > 0 && collision_distance > 0, "distances must be positive",
        "set success_distance and collision_distance above 0");
  check(goal_spacing >= 2 * success_distance,
        "goal_spacing " + std::to_string(goal_spacing) + " < 2 × success_distance",
        "goals closer than that could share one robot");
  check(!shield || goal_spacing >= 2 * success_distance + collision_distance + move,
        "goal_spacing " + std::to_string(goal_spacing) +
            " < 2 × success_distance + collision_distance + move, with the shield",
        "a robot holding its goal could bar the last move onto a neighbouring goal");
  check(start_spacing >= collision_distance,
        "start_spacing " + std::to_string(start_spacing) + " < collision_distance",
        "robots would start in a collision");
  check(shaping_scale > 0, "shaping_scale = " + std::to_string(shaping_scale), "positive");
  check(max_steps >= 1, "max_steps = " + std::to_string(max_steps), "at least 1");
  // Rejection sampling needs room: the spacing disks of every goal (and every start) must fill
  // well under the free square (a loose packing bound, π/4·spacing² per point).
  const double free = (side - 2 * margin) * (side - 2 * margin);
  const double need = robots * 0.785 * std::max(goal_spacing, start_spacing) *
                      std::max(goal_spacing, start_spacing);
  check(need <= 0.35 * free,
        std::to_string(robots) + " robots do not fit a " + std::to_string(side) +
            "-unit arena at spacing " + std::to_string(std::max(goal_spacing, start_spacing)),
        "lower the spacing or enlarge the side");
}

core::Json FleetConfig::to_json() const {
  return {{"task", task_name(task)},
          {"robots", robots},
          {"side", side},
          {"move", move},
          {"neighbours", neighbours},
          {"neighbour_scale", neighbour_scale},
          {"goal_scale", goal_scale},
          {"goal_spacing", goal_spacing},
          {"start_spacing", start_spacing},
          {"margin", margin},
          {"step_reward", step_reward},
          {"success_reward", success_reward},
          {"collision_reward", collision_reward},
          {"success_distance", success_distance},
          {"collision_distance", collision_distance},
          {"max_steps", max_steps},
          {"shield", shield},
          {"free_goals", free_goals},
          {"shaping", shaping},
          {"shaping_gamma", shaping_gamma},
          {"shaping_scale", shaping_scale},
          {"actions", kActions}};
}

FleetConfig FleetConfig::from_json(const core::Json& json, const std::string& source) {
  const std::string context = source + ": the fleet arena's config";
  FleetConfig c;
  c.task = task_from_name(core::get_field<std::string>(json, "task", context));
  c.robots = core::get_field<int>(json, "robots", context);
  c.side = core::get_field<int>(json, "side", context);
  c.move = core::get_field<int>(json, "move", context);
  c.neighbours = core::get_field<int>(json, "neighbours", context);
  c.neighbour_scale = core::get_field<double>(json, "neighbour_scale", context);
  c.goal_scale = core::get_field_or<double>(json, "goal_scale", context, 0.0);
  c.goal_spacing = core::get_field<double>(json, "goal_spacing", context);
  c.start_spacing = core::get_field<double>(json, "start_spacing", context);
  c.margin = core::get_field<double>(json, "margin", context);
  c.step_reward = core::get_field<double>(json, "step_reward", context);
  c.success_reward = core::get_field<double>(json, "success_reward", context);
  c.collision_reward = core::get_field<double>(json, "collision_reward", context);
  c.success_distance = core::get_field<double>(json, "success_distance", context);
  c.collision_distance = core::get_field<double>(json, "collision_distance", context);
  c.max_steps = core::get_field<int>(json, "max_steps", context);
  c.shield = core::get_field_or<bool>(json, "shield", context, false);
  c.free_goals = core::get_field_or<bool>(json, "free_goals", context, false);
  c.shaping = core::get_field<bool>(json, "shaping", context);
  c.shaping_gamma = core::get_field<double>(json, "shaping_gamma", context);
  c.shaping_scale = core::get_field_or<double>(json, "shaping_scale", context, 1.0);
  try {
    c.validate();
  } catch (const core::Error& error) {
    throw core::Error(source + ": " + error.what());
  }
  return c;
}

namespace {

double dist(int ax, int ay, int bx, int by) {
  const double dx = ax - bx, dy = ay - by;
  return std::sqrt(dx * dx + dy * dy);
}

constexpr int kDx[FleetConfig::kActions] = {1, 0, -1, 0, 0};
constexpr int kDy[FleetConfig::kActions] = {0, 1, 0, -1, 0};

}  // namespace

FleetBatch::FleetBatch(FleetConfig config, int envs, std::uint64_t seed)
    : config_(config), envs_(envs) {
  config_.validate();
  core::require(envs >= 1, "fleet arena: at least one environment");
  const auto cells = static_cast<std::size_t>(envs) * static_cast<std::size_t>(config_.robots);
  for (auto* v : {&rx_, &ry_, &gx_, &gy_, &goal_of_}) v->assign(cells, 0);
  steps_.assign(static_cast<std::size_t>(envs), 0);
  potential_.assign(static_cast<std::size_t>(envs), 0.0);
  for (int e = 0; e < envs; ++e)
    rngs_.push_back(core::Rng::stream(seed, "fleet", static_cast<std::uint64_t>(e)));
  const auto n = static_cast<std::size_t>(config_.robots);
  costs_.resize(n * n);
  order_.resize(n);
  claimant_.resize(n);
  nx_.resize(n);
  ny_.resize(n);
  dist_.resize(n);
  hit_.resize(n);
}

void FleetBatch::new_episode(int e) {
  const int n = config_.robots;
  core::Rng& rng = rngs_[static_cast<std::size_t>(e)];
  const int lo = static_cast<int>(std::ceil(config_.margin));
  const int hi = config_.side - lo;
  int* gx = gx_.data() + static_cast<std::ptrdiff_t>(e) * n;
  int* gy = gy_.data() + static_cast<std::ptrdiff_t>(e) * n;
  int* x = rx_.data() + static_cast<std::ptrdiff_t>(e) * n;
  int* y = ry_.data() + static_cast<std::ptrdiff_t>(e) * n;
  // Rejection sampling; validate() keeps the arena roomy enough that it ends quickly.
  for (int j = 0; j < n; ++j) {
    for (;;) {
      gx[j] = rng.uniform_int(lo, hi);
      gy[j] = rng.uniform_int(lo, hi);
      bool ok = true;
      for (int q = 0; q < j && ok; ++q)
        ok = dist(gx[j], gy[j], gx[q], gy[q]) >= config_.goal_spacing;
      if (ok) break;
    }
  }
  for (int i = 0; i < n; ++i) {
    for (;;) {
      x[i] = rng.uniform_int(lo, hi);
      y[i] = rng.uniform_int(lo, hi);
      bool ok = true;
      for (int q = 0; q < i && ok; ++q) ok = dist(x[i], y[i], x[q], y[q]) >= config_.start_spacing;
      for (int j = 0; j < n && ok; ++j)
        ok = dist(x[i], y[i], gx[j], gy[j]) >= config_.success_distance;
      if (ok) break;
    }
  }
  steps_[static_cast<std::size_t>(e)] = 0;
  assign(e);
}

void FleetBatch::assign(int e) {
  const int n = config_.robots;
  const auto [x, y, gx, gy, old_goals] = layout(e);
  int* goal_of = goal_of_.data() + static_cast<std::ptrdiff_t>(e) * n;  // written here
  if (config_.task == Task::kAssigned) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        costs_[static_cast<std::size_t>(i * n + j)] = dist(x[i], y[i], gx[j], gy[j]);
    const auto& a = solver_.solve(costs_, n, n);
    std::copy(a.column_of_row.begin(), a.column_of_row.end(), goal_of);
  } else {
    std::fill_n(goal_of, n, -1);
  }
  potential_[static_cast<std::size_t>(e)] = potential(e);
}

double FleetBatch::potential(int e) const {
  if (!config_.shaping) return 0;
  const int n = config_.robots;
  const auto [x, y, gx, gy, goal_of] = layout(e);
  if (config_.task == Task::kAssigned) return 0;  // per robot: computed in step()
  const double scale = -config_.shaping_scale * std::abs(config_.step_reward) / config_.move;
  // The team's: the mean over goals of the nearest robot's distance.
  double total = 0;
  for (int j = 0; j < n; ++j) {
    double nearest = 1e300;
    for (int i = 0; i < n; ++i) nearest = std::min(nearest, dist(x[i], y[i], gx[j], gy[j]));
    total += nearest;
  }
  return scale * total / n;
}

FleetBatch::Layout FleetBatch::layout(int e) const {
  const auto at = static_cast<std::ptrdiff_t>(e) * config_.robots;
  return {rx_.data() + at, ry_.data() + at, gx_.data() + at, gy_.data() + at, goal_of_.data() + at};
}

bool FleetBatch::done(int e) const {
  const int n = config_.robots;
  const auto [x, y, gx, gy, goal_of] = layout(e);
  if (config_.task == Task::kAssigned) {
    for (int i = 0; i < n; ++i)
      if (dist(x[i], y[i], gx[goal_of[i]], gy[goal_of[i]]) >= config_.success_distance)
        return false;
    return true;
  }
  // Goals are ≥ 2 × success_distance apart, so a robot near one goal is near no other, and
  // "every goal has a robot near it" is a cover by distinct robots.
  for (int j = 0; j < n; ++j) {
    bool covered = false;
    for (int i = 0; i < n && !covered; ++i)
      covered = dist(x[i], y[i], gx[j], gy[j]) < config_.success_distance;
    if (!covered) return false;
  }
  return true;
}

void FleetBatch::team_features(int e, std::span<float> out) const {
  core::require(out.size() >= static_cast<std::size_t>(kTeamFeatures),
                "fleet arena: team_features needs kTeamFeatures numbers");
  const int n = config_.robots;
  const auto [x, y, gx, gy, goal_of] = layout(e);
  int on_goal = 0;
  double distance = 0;
  for (int j = 0; j < n; ++j) {
    double d = 0;
    if (config_.task == Task::kAssigned) {
      d = dist(x[j], y[j], gx[goal_of[j]], gy[goal_of[j]]);
    } else {
      d = 1e300;
      for (int i = 0; i < n; ++i) d = std::min(d, dist(x[i], y[i], gx[j], gy[j]));
    }
    on_goal += d < config_.success_distance;
    distance += d;
  }
  double closest = config_.side;
  int crowded = 0;
  for (int i = 0; i < n; ++i) {
    bool near = false;
    for (int q = 0; q < n; ++q) {
      if (q == i) continue;
      const double d = dist(x[i], y[i], x[q], y[q]);
      closest = std::min(closest, d);
      near = near || d < 2 * config_.collision_distance;
    }
    crowded += near;
  }
  const double side = config_.side;
  out[0] = static_cast<float>(steps_[static_cast<std::size_t>(e)]) /
           static_cast<float>(config_.max_steps);
  out[1] = static_cast<float>(on_goal) / static_cast<float>(n);
  out[2] = static_cast<float>(std::min(1.0, distance / n / side));
  out[3] = static_cast<float>(std::min(1.0, closest / side));
  out[4] = static_cast<float>(crowded) / static_cast<float>(n);
}

void FleetBatch::observe(int e, float* out) {
  const int n = config_.robots, k = config_.neighbours;
  const auto [x, y, gx, gy, goal_of] = layout(e);
  const float inv = 1.0f / static_cast<float>(config_.side);
  // The k nearest of `count` points (excluding `skip`), nearest first, ties by index.
  const bool local = config_.neighbour_scale > 0;
  const float robot_inv = local ? static_cast<float>(1.0 / config_.neighbour_scale) : inv;
  const bool goal_local = config_.goal_scale > 0;
  const float goal_inv = goal_local ? static_cast<float>(1.0 / config_.goal_scale) : 0.0f;
  auto local_pair = [](float*& o, float dx, float dy) {
    *o++ = std::clamp(dx, -1.0f, 1.0f);
    *o++ = std::clamp(dy, -1.0f, 1.0f);
  };
  // free_goals: a robot claims its nearest goal if that is within 2 × collision_distance (one
  // goal at most), and a goal claimed by several goes to the nearest (ties by index); the goal
  // is left out for every robot but its claimant.
  const bool free_only = config_.free_goals && config_.task == Task::kAny;
  if (free_only) {
    const double reach = 2 * config_.collision_distance;
    std::fill(claimant_.begin(), claimant_.end(), -1);
    for (int r = 0; r < n; ++r) {
      int nearest_goal = -1;
      double best = reach;
      for (int g = 0; g < n; ++g) {
        const double d = dist(x[r], y[r], gx[g], gy[g]);
        if (d < best) {
          best = d;
          nearest_goal = g;
        }
      }
      if (nearest_goal < 0) continue;
      dist_[static_cast<std::size_t>(r)] = best;
      int& c = claimant_[static_cast<std::size_t>(nearest_goal)];
      if (c < 0 || best < dist_[static_cast<std::size_t>(c)]) c = r;
    }
  }
  auto held_by_other = [&](int g, int i) {
    const int c = claimant_[static_cast<std::size_t>(g)];
    return c >= 0 && c != i;
  };
  auto nearest = [&](const int* px, const int* py, int count, int skip, int i, float*& o,
                     float scale, bool clip, bool with_local, bool free) {
    int m = 0;
    for (int q = 0; q < count; ++q) {
      if (q == skip || (free && held_by_other(q, i))) continue;
      order_[static_cast<std::size_t>(m)] = q;
      dist_[static_cast<std::size_t>(q)] = dist(x[i], y[i], px[q], py[q]);
      ++m;
    }
    const int take = std::min(k, m);
    std::partial_sort(order_.begin(), order_.begin() + take, order_.begin() + m, [&](int a, int b) {
      const double da = dist_[static_cast<std::size_t>(a)], db = dist_[static_cast<std::size_t>(b)];
      return da < db || (da == db && a < b);
    });
    for (int r = 0; r < k; ++r) {
      if (r < take) {
        const int q = order_[static_cast<std::size_t>(r)];
        const float dx = static_cast<float>(px[q] - x[i]) * scale;
        const float dy = static_cast<float>(py[q] - y[i]) * scale;
        *o++ = clip ? std::clamp(dx, -1.0f, 1.0f) : dx;
        *o++ = clip ? std::clamp(dy, -1.0f, 1.0f) : dy;
        *o++ = 1.0f;
        if (with_local)
          local_pair(o, static_cast<float>(px[q] - x[i]) * goal_inv,
                     static_cast<float>(py[q] - y[i]) * goal_inv);
      } else {
        for (int z = 0; z < (with_local ? 5 : 3); ++z) *o++ = 0.0f;
      }
    }
  };
  for (int i = 0; i < n; ++i) {
    float* o = out + static_cast<std::ptrdiff_t>(i) * config_.observation_size();
    *o++ = static_cast<float>(x[i]) * inv;
    *o++ = static_cast<float>(y[i]) * inv;
    if (config_.task == Task::kAssigned) {
      const auto dx = static_cast<float>(gx[goal_of[i]] - x[i]);
      const auto dy = static_cast<float>(gy[goal_of[i]] - y[i]);
      *o++ = dx * inv;
      *o++ = dy * inv;
      if (goal_local) local_pair(o, dx * goal_inv, dy * goal_inv);
    } else {
      nearest(gx, gy, n, -1, i, o, inv, false, goal_local, free_only);
    }
    nearest(x, y, n, i, i, o, robot_inv, local, false, false);
  }
}

void FleetBatch::reset(std::span<float> observations) {
  const auto per_env = static_cast<std::size_t>(config_.robots * config_.observation_size());
  core::require(observations.size() == per_env * static_cast<std::size_t>(envs_),
                "fleet arena: the observation buffer must hold envs × robots × observation_size");
  for (int e = 0; e < envs_; ++e) {
    new_episode(e);
    observe(e, observations.data() + static_cast<std::ptrdiff_t>(per_env) * e);
  }
}

void FleetBatch::set_layout(int e, std::span<const int> xs, std::span<const int> ys,
                            std::span<const int> goal_xs, std::span<const int> goal_ys,
                            std::span<float> observations) {
  const auto n = static_cast<std::size_t>(config_.robots);
  core::require(e >= 0 && e < envs_, "fleet arena: no environment " + std::to_string(e));
  core::require(xs.size() == n && ys.size() == n && goal_xs.size() == n && goal_ys.size() == n,
                "fleet arena: a layout has one position and one goal per robot");
  for (std::size_t i = 0; i < n; ++i) {
    rx_[e * n + i] = xs[i];
    ry_[e * n + i] = ys[i];
    gx_[e * n + i] = goal_xs[i];
    gy_[e * n + i] = goal_ys[i];
  }
  steps_[static_cast<std::size_t>(e)] = 0;
  assign(e);
  observe(e, observations.data());
}

void FleetBatch::step(std::span<const int> actions, const FleetStep& out) {
  const int n = config_.robots;
  const auto per_env = static_cast<std::size_t>(n * config_.observation_size());
  core::require(actions.size() == static_cast<std::size_t>(envs_) * n,
                "fleet arena: one action per robot of every environment");
  for (std::size_t a = 0; a < actions.size(); ++a)
    if (actions[a] < 0 || actions[a] >= FleetConfig::kActions)
      throw core::Error("fleet arena: action " + std::to_string(actions[a]) + " of robot " +
                            std::to_string(a % n) + " in environment " + std::to_string(a / n),
                        "actions are 0…4 (+x, +y, −x, −y, stay)");
  const double scale = -config_.shaping_scale * std::abs(config_.step_reward) / config_.move;
  for (int e = 0; e < envs_; ++e) {
    int* x = rx_.data() + static_cast<std::ptrdiff_t>(e) * n;
    int* y = ry_.data() + static_cast<std::ptrdiff_t>(e) * n;
    const int* act = actions.data() + static_cast<std::ptrdiff_t>(e) * n;
    float* reward = out.rewards.data() + static_cast<std::ptrdiff_t>(e) * n;
    // Per-robot potentials before the move (kAssigned), the team's otherwise.
    const int* gx = gx_.data() + static_cast<std::ptrdiff_t>(e) * n;
    const int* gy = gy_.data() + static_cast<std::ptrdiff_t>(e) * n;
    const int* goal_of = goal_of_.data() + static_cast<std::ptrdiff_t>(e) * n;
    const bool per_robot = config_.shaping && config_.task == Task::kAssigned;
    for (int i = 0; i < n; ++i) {
      if (per_robot)
        dist_[static_cast<std::size_t>(i)] =
            scale * dist(x[i], y[i], gx[goal_of[i]], gy[goal_of[i]]);
      const int a = act[i];
      const int nx = x[i] + config_.move * kDx[a], ny = y[i] + config_.move * kDy[a];
      const bool inside = nx >= 1 && nx <= config_.side && ny >= 1 && ny <= config_.side;
      nx_[static_cast<std::size_t>(i)] = inside ? nx : x[i];
      ny_[static_cast<std::size_t>(i)] = inside ? ny : y[i];
    }
    if (config_.shield) {  // a move ends ≥ c + m from every other robot's place, or is not made
      const double keep = config_.collision_distance + config_.move;
      for (int i = 0; i < n; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        if (nx_[ui] == x[i] && ny_[ui] == y[i]) continue;
        for (int q = 0; q < n; ++q) {
          if (q != i && dist(nx_[ui], ny_[ui], x[q], y[q]) < keep) {
            nx_[ui] = x[i];
            ny_[ui] = y[i];
            break;
          }
        }
      }
    }
    std::copy(nx_.begin(), nx_.end(), x);
    std::copy(ny_.begin(), ny_.end(), y);
    int& steps = steps_[static_cast<std::size_t>(e)];
    ++steps;
    std::fill(hit_.begin(), hit_.end(), 0);
    bool collision = false;
    for (int i = 0; i < n; ++i)
      for (int q = i + 1; q < n; ++q)
        if (dist(x[i], y[i], x[q], y[q]) < config_.collision_distance) {
          hit_[static_cast<std::size_t>(i)] = hit_[static_cast<std::size_t>(q)] = 1;
          collision = true;
        }
    const bool success = !collision && done(e);
    const Outcome outcome = collision                    ? Outcome::kCollision
                            : success                    ? Outcome::kSuccess
                            : steps >= config_.max_steps ? Outcome::kTimeout
                                                         : Outcome::kRunning;
    const bool ended = outcome != Outcome::kRunning;
    // Shaping: γ·Φ(s′) − Φ(s), with Φ(s′) = 0 when the episode ended.
    const double team_before = potential_[static_cast<std::size_t>(e)];
    const double team_after = ended ? 0.0 : potential(e);
    for (int i = 0; i < n; ++i) {
      double r = config_.step_reward;
      if (hit_[static_cast<std::size_t>(i)]) r += config_.collision_reward;
      if (success) r += config_.success_reward;
      if (per_robot) {
        const double after = ended ? 0.0 : scale * dist(x[i], y[i], gx[goal_of[i]], gy[goal_of[i]]);
        r += config_.shaping_gamma * after - dist_[static_cast<std::size_t>(i)];
      } else if (config_.shaping) {
        r += config_.shaping_gamma * team_after - team_before;
      }
      reward[i] = static_cast<float>(r);
    }
    potential_[static_cast<std::size_t>(e)] = team_after;
    out.ends[static_cast<std::size_t>(e)] = ended;
    out.outcomes[static_cast<std::size_t>(e)] = outcome;
    out.lengths[static_cast<std::size_t>(e)] = ended ? steps : 0;
    if (ended && !out.final_observations.empty())
      observe(e, out.final_observations.data() + static_cast<std::ptrdiff_t>(per_env) * e);
    if (ended && !out.final_team_features.empty())
      team_features(e, out.final_team_features.subspan(static_cast<std::size_t>(e) * kTeamFeatures,
                                                       kTeamFeatures));
    if (ended) new_episode(e);
    observe(e, out.observations.data() + static_cast<std::ptrdiff_t>(per_env) * e);
  }
}

}  // namespace coral::envs::fleet
