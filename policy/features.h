#pragma once
/// \file
/// State features of the single-agent gridworld (thesis §2.3.4–2.3.6, SPEC §2.3), computed from
/// the grid's geometry alone so that a policy learned on one grid size applies to another:
/// bearing pairs to the goal and the obstacle, normalised distances, and one-hot planes.
///
/// States are numbered as in the gridworld (SPEC §1): cell (i, j), 1-based, is state
/// (i − 1)·cols + (j − 1). `policy/` may use only `core/`, so the geometry is a plain struct here.

#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"

namespace coral::policy {

/// What the features of a grid need: its size and the cells of the goal and the obstacle.
struct GridGeometry {
  int rows = 30;
  int cols = 30;
  int goal_i = 25, goal_j = 25;
  int obstacle_i = 15, obstacle_j = 15;

  int num_states() const { return rows * cols; }
  int state_of(int i, int j) const { return (i - 1) * cols + (j - 1); }
  int row_of(int state) const { return state / cols + 1; }
  int col_of(int state) const { return state % cols + 1; }
  /// Throws `core::Error` naming the field that is out of range.
  void validate() const;
  core::Json to_json() const;
  /// Reads {"rows","cols","goal":[i,j],"obstacle":[i,j]} (a gridworld config has these fields).
  static GridGeometry from_json(const core::Json& json, const std::string& context);
  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

/// The bearing pair of the vector (dx, dy), dx along the first coordinate (SPEC §1):
/// sin(θ)/π, cos(θ)/π with θ = atan2(dy, dx); the zero vector has θ = 0.
inline std::array<double, 2> bearing_pair(double dx, double dy) {
  const double theta = (dx == 0.0 && dy == 0.0) ? 0.0 : std::atan2(dy, dx);
  return {std::sin(theta) / std::numbers::pi, std::cos(theta) / std::numbers::pi};
}

/// φ(s) = [sin, cos](goal − s), [sin, cos](obstacle − s): 4 numbers (SPEC §2.3, linear Sarsa).
/// The table of every state's features is computed once at construction.
class BearingFeatures {
 public:
  static constexpr int kSize = 4;
  static constexpr const char* kName = "bearing-pairs";
  explicit BearingFeatures(const GridGeometry& geometry);
  /// The 4 features of `state` (a pointer into the precomputed table).
  const double* of(int state) const {
    return table_.data() + static_cast<std::size_t>(state) * kSize;
  }
  /// The features of cell (i, j), computed directly.
  static std::array<double, kSize> compute(const GridGeometry& geometry, int i, int j);
  const GridGeometry& geometry() const { return geometry_; }

 private:
  GridGeometry geometry_;
  std::vector<double> table_;
};

/// The critic's features (SPEC §2.3, actor–critic): [1, d(s, goal), d(s, obstacle)] / d_max,
/// Euclidean distances in cells, d_max the distance between opposite corners (29√2 on 30 × 30).
class DistanceFeatures {
 public:
  static constexpr int kSize = 3;
  static constexpr const char* kName = "distances";
  explicit DistanceFeatures(const GridGeometry& geometry);
  const double* of(int state) const {
    return table_.data() + static_cast<std::size_t>(state) * kSize;
  }
  double max_distance() const { return max_distance_; }

 private:
  GridGeometry geometry_;
  double max_distance_ = 1.0;
  std::vector<double> table_;
};

/// Three one-hot planes of rows × cols (agent, goal, obstacle) = 3·rows·cols inputs, of which
/// exactly three are 1 (SPEC §2.3, DQN). `active` gives their indices in increasing order.
class OneHotPlanes {
 public:
  static constexpr int kActive = 3;
  static constexpr const char* kName = "one-hot-planes";
  explicit OneHotPlanes(const GridGeometry& geometry);
  int size() const { return 3 * plane_; }
  std::array<int, kActive> active(int state) const {
    return {state, plane_ + goal_, 2 * plane_ + obstacle_};
  }
  /// Writes the dense input of `state` to `out` (size() numbers).
  void dense(int state, std::span<double> out) const;
  const GridGeometry& geometry() const { return geometry_; }

 private:
  GridGeometry geometry_;
  int plane_ = 0;
  int goal_ = 0;
  int obstacle_ = 0;
};

}  // namespace coral::policy
