#pragma once
/// \file
/// Linear function approximation over state–action features built from state features φ(s)
/// (thesis eq. 2.30–2.31, SPEC §2.3): x(s, a) = [1, block_0, …, block_{A−1}], one shared bias and
/// a block of |φ| per action that is zero except in block a, which holds φ(s). The weights have
/// the same layout (1 + A·|φ| numbers).
///
/// `LinearActionValues` is q(s, a) = wᵀx(s, a) (linear Sarsa); `SoftmaxLinearPolicy` is
/// π(a | s) ∝ exp(θᵀx(s, a)) (the actor of actor–critic, thesis eq. 2.34–2.35, 2.39).
/// Nothing here allocates after construction.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace coral::policy {

/// The layout name written to policy files.
inline constexpr const char* kActionBlockLayout = "bias+action-blocks";

/// Weights laid out as [bias, block_0, …, block_{A−1}], each block |φ| long.
class ActionBlockWeights {
 public:
  ActionBlockWeights() = default;
  ActionBlockWeights(int feature_size, int num_actions)
      : feature_size_(feature_size),
        num_actions_(num_actions),
        weights_(1 + static_cast<std::size_t>(feature_size) * num_actions, 0.0) {
    core::require(feature_size > 0 && num_actions > 0,
                  "linear weights: the feature size and the number of actions must be positive");
  }
  int feature_size() const { return feature_size_; }
  int num_actions() const { return num_actions_; }
  /// 1 + num_actions · feature_size.
  int size() const { return static_cast<int>(weights_.size()); }
  std::vector<double>& weights() { return weights_; }
  const std::vector<double>& weights() const { return weights_; }
  /// Replaces the weights; throws `core::Error` if the count is not size().
  void set_weights(const std::vector<double>& w) {
    core::require(w.size() == weights_.size(), "linear weights: got " + std::to_string(w.size()) +
                                                   " numbers, expected " + std::to_string(size()));
    weights_ = w;
  }
  /// wᵀx(s, a) for the state features `phi`.
  double dot(const double* phi, int action) const {
    const double* block = weights_.data() + 1 + static_cast<std::size_t>(action) * feature_size_;
    double sum = weights_[0];
    for (int k = 0; k < feature_size_; ++k) sum += block[k] * phi[k];
    return sum;
  }
  /// The action with the largest wᵀx(s, a); ties go to the first action (SPEC §1).
  int best_action(const double* phi) const {
    int best = 0;
    double best_value = dot(phi, 0);
    for (int a = 1; a < num_actions_; ++a) {
      const double v = dot(phi, a);
      if (v > best_value) {
        best = a;
        best_value = v;
      }
    }
    return best;
  }
  /// w += scale · x(s, a).
  void add_scaled_features(const double* phi, int action, double scale) {
    weights_[0] += scale;
    double* block = weights_.data() + 1 + static_cast<std::size_t>(action) * feature_size_;
    for (int k = 0; k < feature_size_; ++k) block[k] += scale * phi[k];
  }

 protected:
  int feature_size_ = 0;
  int num_actions_ = 0;
  std::vector<double> weights_;
};

/// q(s, a) = wᵀx(s, a), with ε-greedy action choice (thesis §2.3.4).
class LinearActionValues : public ActionBlockWeights {
 public:
  using ActionBlockWeights::ActionBlockWeights;
  double value(const double* phi, int action) const { return dot(phi, action); }
  /// The greedy action; ties go to the first action (SPEC §1).
  int greedy(const double* phi) const { return best_action(phi); }
  /// ε-greedy from one random draw: the high 32 bits decide exploration, the low bits pick the
  /// random action (as the tabular learners' `EpsilonGreedy`). `threshold` is ε·2³².
  int epsilon_greedy(const double* phi, std::uint64_t threshold, core::Rng& rng) const {
    const std::uint64_t u = rng.next();
    if ((u >> 32) < threshold) return static_cast<int>((u & 0xFFFFFFFFu) % num_actions_);
    return greedy(phi);
  }
};

/// ε as the 32-bit threshold `epsilon_greedy` compares against.
inline std::uint64_t epsilon_threshold(double epsilon) {
  return static_cast<std::uint64_t>(epsilon * 4294967296.0);
}

/// π(a | s) = softmax_a θᵀx(s, a) (thesis §2.3.6). At most `kMaxActions` actions.
class SoftmaxLinearPolicy : public ActionBlockWeights {
 public:
  static constexpr int kMaxActions = 16;
  SoftmaxLinearPolicy() = default;
  SoftmaxLinearPolicy(int feature_size, int num_actions)
      : ActionBlockWeights(feature_size, num_actions) {
    core::require(num_actions <= kMaxActions, "softmax policy: at most 16 actions");
  }
  /// Writes π(· | s) to `out` (num_actions numbers); stable for large preferences.
  void probabilities(const double* phi, double* out) const {
    double largest = -INFINITY;
    for (int a = 0; a < num_actions_; ++a) {
      out[a] = dot(phi, a);
      largest = std::max(largest, out[a]);
    }
    double total = 0.0;
    for (int a = 0; a < num_actions_; ++a) total += (out[a] = std::exp(out[a] - largest));
    for (int a = 0; a < num_actions_; ++a) out[a] /= total;
  }
  /// Samples an action from `probabilities` (one uniform draw, inverse CDF in action order).
  int sample(const double* probabilities, core::Rng& rng) const {
    const double u = rng.uniform();
    double cumulative = 0.0;
    for (int a = 0; a < num_actions_ - 1; ++a) {
      cumulative += probabilities[a];
      if (u < cumulative) return a;
    }
    return num_actions_ - 1;
  }
  /// The most probable action (ties to the first).
  int most_probable(const double* phi) const { return best_action(phi); }
  /// θ += scale · ∇ln π(a | s) = scale · (x(s, a) − Σ_b π(b | s) x(s, b))  (thesis eq. 2.39);
  /// `probabilities` is π(· | s) before the update.
  void add_scaled_log_gradient(const double* phi, int action, const double* probabilities,
                               double scale) {
    // The bias's gradient is 1 − Σ_b π(b|s) = 0 up to rounding; computed as written.
    double total = 0.0;
    for (int b = 0; b < num_actions_; ++b) total += probabilities[b];
    weights_[0] += scale * (1.0 - total);
    for (int b = 0; b < num_actions_; ++b) {
      const double coefficient = (b == action ? 1.0 : 0.0) - probabilities[b];
      double* block = weights_.data() + 1 + static_cast<std::size_t>(b) * feature_size_;
      for (int k = 0; k < feature_size_; ++k) block[k] += scale * coefficient * phi[k];
    }
  }
};

}  // namespace coral::policy
