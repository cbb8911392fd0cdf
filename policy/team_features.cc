#include "policy/team_features.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "policy/features.h"

namespace coral::policy {

namespace {
double distance(XY a, XY b) { return std::hypot(a.x - b.x, a.y - b.y); }

void write_bearing(XY from, XY to, double* out) {
  const auto pair = bearing_pair(to.x - from.x, to.y - from.y);
  out[0] = pair[0];
  out[1] = pair[1];
}

/// For two agents: true if (g2, g1) has a strictly smaller distance sum than (g1, g2).
bool swapped_pair(std::span<const XY> a, const std::vector<XY>& g) {
  const double straight = distance(a[0], g[0]) + distance(a[1], g[1]);
  const double crossed = distance(a[0], g[1]) + distance(a[1], g[0]);
  return crossed < straight;
}
}  // namespace

std::string team_feature_set_name(TeamFeatureSet set) {
  switch (set) {
    case TeamFeatureSet::kBearings:
      return "bearings";
    case TeamFeatureSet::kDistances:
      return "distances";
    case TeamFeatureSet::kLocal:
      return "local";
  }
  return "?";
}

TeamFeatureSet team_feature_set_from_name(const std::string& name) {
  if (name == "bearings") return TeamFeatureSet::kBearings;
  if (name == "distances") return TeamFeatureSet::kDistances;
  if (name == "local") return TeamFeatureSet::kLocal;
  throw core::Error("unknown team feature set \"" + name + "\"",
                    "use bearings, distances or local");
}

TeamFeatures::TeamFeatures(TeamFeatureSet set, std::vector<XY> goals, double max_distance,
                           double neighbour_range)
    : set_(set),
      goals_(std::move(goals)),
      max_distance_(max_distance),
      neighbour_range_(neighbour_range) {
  const int n = num_agents();
  if (n < 1) throw core::Error("team features need at least one goal");
  if (set_ != TeamFeatureSet::kLocal && n != 2) {
    throw core::Error("the \"" + team_feature_set_name(set_) +
                          "\" features are defined for two agents, not " + std::to_string(n),
                      "use the \"local\" features for N agents");
  }
  if (!(max_distance_ > 0)) throw core::Error("team features: max_distance must be positive");
  if (!(neighbour_range_ > 0)) throw core::Error("team features: neighbour_range must be positive");
  pairs_.resize(static_cast<std::size_t>(n) * n);
  agent_done_.resize(n);
  goal_done_.resize(n);
  assigned_.resize(n);
}

void TeamFeatures::assign_goals(std::span<const XY> agents, std::span<int> assigned) const {
  const int n = num_agents();
  if (n == 2) {
    const bool swap = swapped_pair(agents, goals_);
    assigned[0] = swap ? 1 : 0;
    assigned[1] = swap ? 0 : 1;
    return;
  }
  // (squared distance, agent·n + goal): sorting the pairs orders by distance, then agent, then
  // goal.
  for (int i = 0; i < n; ++i) {
    for (int g = 0; g < n; ++g) {
      const double dx = agents[i].x - goals_[g].x, dy = agents[i].y - goals_[g].y;
      pairs_[i * n + g] = {dx * dx + dy * dy, i * n + g};
    }
  }
  std::sort(pairs_.begin(), pairs_.end());
  std::fill(agent_done_.begin(), agent_done_.end(), 0);
  std::fill(goal_done_.begin(), goal_done_.end(), 0);
  int left = n;
  for (int k = 0; k < n * n && left > 0; ++k) {
    const int i = pairs_[k].second / n, g = pairs_[k].second % n;
    if (agent_done_[i] || goal_done_[g]) continue;
    agent_done_[i] = goal_done_[g] = 1;
    assigned[i] = g;
    --left;
  }
}

void TeamFeatures::compute(std::span<const XY> agents, double* out) const {
  const int n = num_agents();
  if (set_ == TeamFeatureSet::kLocal) {
    assign_goals(agents, assigned_);
    for (int i = 0; i < n; ++i) {
      double* f = out + static_cast<std::size_t>(i) * 5;
      write_bearing(agents[i], goals_[assigned_[i]], f);
      int nearest = -1;
      double nearest_squared = 0.0;
      for (int k = 0; k < n; ++k) {
        if (k == i) continue;
        const double dx = agents[k].x - agents[i].x, dy = agents[k].y - agents[i].y;
        const double d2 = dx * dx + dy * dy;
        if (nearest < 0 || d2 < nearest_squared) {
          nearest = k;
          nearest_squared = d2;
        }
      }
      const double nearest_distance = std::sqrt(nearest_squared);
      const double p = nearest < 0 ? 0.0 : std::max(0.0, 1.0 - nearest_distance / neighbour_range_);
      if (nearest < 0) {
        f[2] = f[3] = 0.0;
      } else {
        write_bearing(agents[i], agents[nearest], f + 2);
        f[2] *= p;
        f[3] *= p;
      }
      f[4] = p;
    }
    return;
  }
  const XY a1 = agents[0], a2 = agents[1], g1 = goals_[0], g2 = goals_[1];
  const XY from[5] = {a1, a1, a2, a2, a1}, to[5] = {g1, g2, g1, g2, a2};
  for (int k = 0; k < 5; ++k) {
    if (set_ == TeamFeatureSet::kBearings) {
      write_bearing(from[k], to[k], out + 2 * k);
    } else {
      out[2 * k] = to[k].x - from[k].x;
      out[2 * k + 1] = to[k].y - from[k].y;
    }
  }
  std::copy(out, out + 10, out + 10);  // agent 2 sees the same joint state
}

void TeamFeatures::critic(std::span<const XY> agents, double* out) const {
  const int n = num_agents();
  out[0] = 1.0;  // the bias stays 1 (thesis eq. 3.12); the distances are divided by d_max
  if (n == 2) {
    const bool swap = swapped_pair(agents, goals_);
    out[1] = distance(agents[0], goals_[swap ? 1 : 0]) / max_distance_;
    out[2] = distance(agents[1], goals_[swap ? 0 : 1]) / max_distance_;
    out[3] = distance(agents[0], agents[1]) / max_distance_;
    return;
  }
  assign_goals(agents, assigned_);
  double total = 0.0, closest = 0.0;
  bool first = true;
  for (int i = 0; i < n; ++i) {
    total += distance(agents[i], goals_[assigned_[i]]);
    for (int k = i + 1; k < n; ++k) {
      const double d = distance(agents[i], agents[k]);
      if (first || d < closest) closest = d;
      first = false;
    }
  }
  out[1] = total / n / max_distance_;
  out[2] = closest / max_distance_;
  out[3] = 0.0;
}

core::Json TeamFeatures::to_json() const {
  core::Json goals = core::Json::array();
  for (const auto& g : goals_) goals.push_back({g.x, g.y});
  return {{"set", team_feature_set_name(set_)},
          {"goals", goals},
          {"max_distance", max_distance_},
          {"neighbour_range", neighbour_range_}};
}

TeamFeatures TeamFeatures::from_json(const core::Json& json, const std::string& context) {
  const auto set = team_feature_set_from_name(core::get_field<std::string>(json, "set", context));
  const auto goals_json = core::get_field<core::Json>(json, "goals", context);
  if (!goals_json.is_array()) throw core::Error(context + ".goals must be a list of [x, y]");
  std::vector<XY> goals;
  for (const auto& g : goals_json) {
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number()) {
      throw core::Error(context + ".goals must be a list of [x, y] numbers");
    }
    goals.push_back({g[0].get<double>(), g[1].get<double>()});
  }
  return TeamFeatures(set, std::move(goals), core::get_field<double>(json, "max_distance", context),
                      core::get_field_or<double>(json, "neighbour_range", context, 4.0));
}

}  // namespace coral::policy
