#include "policy/features.h"

#include <algorithm>

namespace coral::policy {

void GridGeometry::validate() const {
  if (rows < 1 || cols < 1) {
    throw core::Error("grid geometry: rows and cols must be positive (got " + std::to_string(rows) +
                      " × " + std::to_string(cols) + ")");
  }
  auto inside = [&](int i, int j, const char* what) {
    if (i < 1 || i > rows || j < 1 || j > cols) {
      throw core::Error(std::string("grid geometry: the ") + what + " (" + std::to_string(i) + "," +
                        std::to_string(j) + ") lies outside the " + std::to_string(rows) + " × " +
                        std::to_string(cols) + " grid");
    }
  };
  inside(goal_i, goal_j, "goal");
  inside(obstacle_i, obstacle_j, "obstacle");
}

core::Json GridGeometry::to_json() const {
  return {{"rows", rows},
          {"cols", cols},
          {"goal", {goal_i, goal_j}},
          {"obstacle", {obstacle_i, obstacle_j}}};
}

GridGeometry GridGeometry::from_json(const core::Json& json, const std::string& context) {
  GridGeometry g;
  g.rows = core::get_field<int>(json, "rows", context);
  g.cols = core::get_field<int>(json, "cols", context);
  auto cell = [&](const char* key, int& i, int& j) {
    const auto v = core::get_field<std::vector<int>>(json, key, context);
    if (v.size() != 2) throw core::Error(context + "." + key + " must be a pair [i, j]");
    i = v[0];
    j = v[1];
  };
  cell("goal", g.goal_i, g.goal_j);
  cell("obstacle", g.obstacle_i, g.obstacle_j);
  g.validate();
  return g;
}

std::array<double, BearingFeatures::kSize> BearingFeatures::compute(const GridGeometry& g, int i,
                                                                    int j) {
  const auto goal = bearing_pair(g.goal_i - i, g.goal_j - j);
  const auto obstacle = bearing_pair(g.obstacle_i - i, g.obstacle_j - j);
  return {goal[0], goal[1], obstacle[0], obstacle[1]};
}

BearingFeatures::BearingFeatures(const GridGeometry& geometry) : geometry_(geometry) {
  geometry_.validate();
  table_.resize(static_cast<std::size_t>(geometry_.num_states()) * kSize);
  for (int s = 0; s < geometry_.num_states(); ++s) {
    const auto f = compute(geometry_, geometry_.row_of(s), geometry_.col_of(s));
    std::copy(f.begin(), f.end(), table_.begin() + static_cast<std::ptrdiff_t>(s) * kSize);
  }
}

DistanceFeatures::DistanceFeatures(const GridGeometry& geometry) : geometry_(geometry) {
  geometry_.validate();
  max_distance_ = std::hypot(geometry_.rows - 1, geometry_.cols - 1);
  if (max_distance_ == 0.0) max_distance_ = 1.0;  // a 1 × 1 grid
  table_.resize(static_cast<std::size_t>(geometry_.num_states()) * kSize);
  for (int s = 0; s < geometry_.num_states(); ++s) {
    const int i = geometry_.row_of(s), j = geometry_.col_of(s);
    double* f = table_.data() + static_cast<std::size_t>(s) * kSize;
    f[0] = 1.0 / max_distance_;
    f[1] = std::hypot(geometry_.goal_i - i, geometry_.goal_j - j) / max_distance_;
    f[2] = std::hypot(geometry_.obstacle_i - i, geometry_.obstacle_j - j) / max_distance_;
  }
}

OneHotPlanes::OneHotPlanes(const GridGeometry& geometry) : geometry_(geometry) {
  geometry_.validate();
  plane_ = geometry_.num_states();
  goal_ = geometry_.state_of(geometry_.goal_i, geometry_.goal_j);
  obstacle_ = geometry_.state_of(geometry_.obstacle_i, geometry_.obstacle_j);
}

void OneHotPlanes::dense(int state, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(size())) {
    throw core::Error("one-hot planes: the output has " + std::to_string(out.size()) +
                      " numbers, expected " + std::to_string(size()));
  }
  std::fill(out.begin(), out.end(), 0.0);
  for (int k : active(state)) out[static_cast<std::size_t>(k)] = 1.0;
}

}  // namespace coral::policy
