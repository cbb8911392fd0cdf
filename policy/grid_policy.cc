#include "policy/grid_policy.h"

#include <cstdio>

#include "policy/function_policy_file.h"

namespace coral::policy {

namespace {

struct LinearQRule final : GridPolicy::Rule {
  LinearQRule(LinearQPolicy p, const GridGeometry& grid, double epsilon)
      : policy(std::move(p)), features(grid), threshold(epsilon_threshold(epsilon)) {}
  int choose(int state, core::Rng& rng) const override {
    return policy.values.epsilon_greedy(features.of(state), threshold, rng);
  }
  LinearQPolicy policy;
  BearingFeatures features;
  std::uint64_t threshold;
};

struct SoftmaxRule final : GridPolicy::Rule {
  SoftmaxRule(SoftmaxLinearPolicyBody p, const GridGeometry& grid)
      : policy(std::move(p)), features(grid) {}
  int choose(int state, core::Rng& rng) const override {
    double probabilities[SoftmaxLinearPolicy::kMaxActions];
    policy.actor.probabilities(features.of(state), probabilities);
    return policy.actor.sample(probabilities, rng);
  }
  SoftmaxLinearPolicyBody policy;
  BearingFeatures features;
};

struct MlpQRule final : GridPolicy::Rule {
  MlpQRule(MlpQPolicy p, double epsilon)
      : policy(std::move(p)), planes(policy.grid), threshold(epsilon_threshold(epsilon)) {}
  int choose(int state, core::Rng& rng) const override {
    const std::uint64_t u = rng.next();
    const int actions = policy.network.output_size();
    if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % actions);
    const auto active = planes.active(state);
    const Eigen::VectorXd& q = network.forward_sparse(active);
    int best = 0;
    for (int a = 1; a < actions; ++a) {
      if (q[a] > q[best]) best = a;
    }
    return best;
  }
  MlpQPolicy policy;
  OneHotPlanes planes;
  std::uint64_t threshold;
  mutable Mlp network = policy.network;  // the forward pass's buffers
};

struct TabularRule final : GridPolicy::Rule {
  TabularRule(TabularPolicy p, double epsilon)
      : policy(std::move(p)), threshold(epsilon_threshold(epsilon)) {}
  int choose(int state, core::Rng& rng) const override {
    if (threshold > 0) {
      const std::uint64_t u = rng.next();
      if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % policy.num_actions);
    }
    const int a = policy.actions[state];
    return a < 0 ? 0 : a;
  }
  TabularPolicy policy;
  std::uint64_t threshold;
};

std::string size_text(int rows, int cols) {
  return std::to_string(rows) + " × " + std::to_string(cols);
}

std::string epsilon_text(double epsilon) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "epsilon-greedy with epsilon %g", epsilon);
  return buf;
}

}  // namespace

GridPolicy GridPolicy::load(const PolicyDocument& d, const GridGeometry& grid,
                            std::optional<double> epsilon) {
  grid.validate();
  if (epsilon && !(*epsilon >= 0.0 && *epsilon <= 1.0)) {
    throw core::Error("epsilon must lie in [0, 1] (got " + std::to_string(*epsilon) + ")");
  }
  GridPolicy result;
  if (d.kind == kLinearQKind) {
    auto p = LinearQPolicy::from_json(d.body, d.source);
    const double e = epsilon.value_or(p.epsilon);
    result.rule_ = std::make_shared<LinearQRule>(std::move(p), grid, e);
    result.description_ = std::string(kLinearQKind) + ", " + epsilon_text(e);
  } else if (d.kind == kSoftmaxLinearKind) {
    if (epsilon)
      throw core::Error(d.source +
                        ": a softmax-linear policy samples its softmax; it takes no epsilon");
    result.rule_ =
        std::make_shared<SoftmaxRule>(SoftmaxLinearPolicyBody::from_json(d.body, d.source), grid);
    result.description_ = std::string(kSoftmaxLinearKind) + ", sampling its softmax";
  } else if (d.kind == kMlpQKind) {
    auto p = MlpQPolicy::from_json(d.body, d.source);
    if (p.grid.rows != grid.rows || p.grid.cols != grid.cols) {
      throw core::Error(
          d.source + ": this mlp-q policy was learned on a " + size_text(p.grid.rows, p.grid.cols) +
              " grid and its input layer is one-hot planes of that grid; it cannot run on a " +
              size_text(grid.rows, grid.cols) + " grid",
          "only the linear kinds transfer to another grid size");
    }
    p.grid = grid;  // goal and obstacle planes of the grid it runs on
    const double e = epsilon.value_or(p.epsilon);
    result.rule_ = std::make_shared<MlpQRule>(std::move(p), e);
    result.description_ = std::string(kMlpQKind) + ", " + epsilon_text(e);
  } else if (d.kind == "tabular") {
    auto p = TabularPolicy::from_json(d.body, d.source);
    if (p.num_states != grid.num_states()) {
      throw core::Error(d.source + ": the tabular policy has " + std::to_string(p.num_states) +
                            " states; a " + size_text(grid.rows, grid.cols) + " grid has " +
                            std::to_string(grid.num_states()),
                        "a tabular policy runs only on the grid it was learned on");
    }
    const double e = epsilon.value_or(0.0);
    result.rule_ = std::make_shared<TabularRule>(std::move(p), e);
    result.description_ = e > 0 ? "tabular, " + epsilon_text(e) : "tabular, greedy";
  } else {
    throw core::Error(d.source + ": unknown policy kind \"" + d.kind + "\"",
                      "known kinds: tabular, linear-q, softmax-linear, mlp-q");
  }
  return result;
}

}  // namespace coral::policy
