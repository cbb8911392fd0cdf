#pragma once
/// \file
/// State features of the cooperative-navigation tasks (thesis §3.3, §5.1; SPEC §3–§4): N agents
/// must cover N goals. Positions are (x, y) doubles (the learning model's integers, or a camera's
/// estimates), so the same features serve learning and the robot agents.
///
/// Feature sets:
///  - "bearings" (the thesis', two agents): φ(s) = bearing pairs a1→g1, a1→g2, a2→g1, a2→g2,
///    a1→a2, each sin θ/π, cos θ/π with θ = atan2(dy, dx) (θ = 0 for the zero vector): 10
///    numbers, the same for both agents.
///  - "distances" (Table 3.2 as printed, two agents): the raw differences (dx, dy) of the same
///    five pairs, 10 numbers. SPEC §3: the Q methods do not learn with them; offered for study.
///  - "local" (N agents; coral's generalisation): each agent sees only what concerns it, 5
///    numbers whatever N is: the bearing pair to its assigned goal, the bearing pair to its
///    nearest other agent scaled by the proximity p = max(0, 1 − d/R), and p itself. The goals
///    are assigned to agents greedily by increasing distance (ties by agent, then goal index),
///    which every agent can compute from the shared positions, so execution stays decentralised.
///    For two agents the assignment is the one with the smaller distance sum.
///
/// Critic features (MAAC's centralised critic): for two agents (any set) SPEC §3's
/// [1, d(a1,gA)/d_max, d(a2,gB)/d_max, d(a1,a2)/d_max] with (gA, gB) the assignment with the
/// smaller distance sum (a tie goes to (g1, g2)); the bias stays 1, as in the thesis' eq. 3.12
/// (dividing it too leaves MAAC near −12.4 instead of SPEC's −9.5; with 1 it ends near −10).
/// For "local" with N agents, [1, mean_i d(a_i, g(i)), min_{i<k} d(a_i, a_k), 0] with the
/// distances divided by d_max.

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/json.h"

namespace coral::policy {

/// A position in the plane.
struct XY {
  double x = 0.0;
  double y = 0.0;
};

enum class TeamFeatureSet { kBearings, kDistances, kLocal };

std::string team_feature_set_name(TeamFeatureSet set);
/// "bearings", "distances" or "local"; throws `core::Error` naming the alternatives.
TeamFeatureSet team_feature_set_from_name(const std::string& name);

class TeamFeatures {
 public:
  static constexpr int kCriticSize = 4;

  /// `max_distance` normalises the critic (29√2 on the 30 × 30 grid, 399√2 in the arena);
  /// `neighbour_range` is R of the local set's proximity.
  TeamFeatures(TeamFeatureSet set, std::vector<XY> goals, double max_distance,
               double neighbour_range);

  TeamFeatureSet set() const { return set_; }
  int num_agents() const { return static_cast<int>(goals_.size()); }
  /// Numbers per agent's feature vector φ_i(s).
  int size() const { return set_ == TeamFeatureSet::kLocal ? 5 : 10; }
  /// Whether every agent sees the same φ(s) (the two-agent sets).
  bool shared() const { return set_ != TeamFeatureSet::kLocal; }
  const std::vector<XY>& goals() const { return goals_; }
  double max_distance() const { return max_distance_; }
  double neighbour_range() const { return neighbour_range_; }

  /// Writes φ_i(s) for every agent i to out[i·size() ...] (for shared sets every row is equal).
  /// `agents` holds num_agents() positions. Allocates nothing.
  void compute(std::span<const XY> agents, double* out) const;
  /// Writes the critic features ψ(s) (kCriticSize numbers).
  void critic(std::span<const XY> agents, double* out) const;
  /// The goal assigned to each agent (the local set's rule), written to `assigned`.
  void assign_goals(std::span<const XY> agents, std::span<int> assigned) const;

  core::Json to_json() const;
  /// Reads what `to_json` writes; `context` names the file/field in errors.
  static TeamFeatures from_json(const core::Json& json, const std::string& context);

 private:
  TeamFeatureSet set_;
  std::vector<XY> goals_;
  double max_distance_;
  double neighbour_range_;
  // Scratch for the greedy assignment (mutable: compute() is logically const).
  mutable std::vector<std::pair<double, int>> pairs_;
  mutable std::vector<char> agent_done_, goal_done_;
  mutable std::vector<int> assigned_;
};

}  // namespace coral::policy
