#pragma once
/// \file
/// A centralized critic that depends neither on the order nor on the number of the other
/// entities (issue 15): Deep Sets (Zaheer et al. 2017) over the entities an agent sees, as in
/// permutation-invariant critics (PIC, Liu et al. 2020). Per sample, the evaluated agent's own
/// features `own` (e.g. its velocity and position), a set of landmarks (features per landmark,
/// e.g. the position relative to the agent) and a set of other agents (e.g. relative position and
/// the other agent's velocity, which only the global state has). Each set goes through its own
/// embedding net φ (one ReLU hidden layer, a linear embedding), is mean-pooled, and the head net
/// (two ReLU hidden layers) reads [own, mean φ_landmark, mean φ_agent] to give the value. An empty
/// set pools to zeros, so N = 1 works; weights are shared across entities, so one critic serves any
/// N.
///
/// Batches are column-major as in DenseNet: own (own features × B), landmarks (features × B·L,
/// sample b's landmarks in columns b·L … b·L + L − 1), agents likewise with M per sample.

#include "algos/marl/dense_net.h"

namespace coral::algos::marl {

struct PooledCriticSizes {
  int own = 4;       ///< features of the agent itself
  int landmark = 2;  ///< features per landmark
  int agent = 4;     ///< features per other agent
  int hidden = 64;   ///< units of the embeddings and the head
};

class PooledCritic {
 public:
  explicit PooledCritic(PooledCriticSizes sizes);

  /// Orthogonal initialization (gain √2 in hidden layers, 1 for the value).
  void initialize(core::Rng& rng);

  /// Values (1 × B) of B samples with L landmarks and M other agents each.
  const Eigen::MatrixXf& forward(const Eigen::Ref<const Eigen::MatrixXf>& own,
                                 const Eigen::Ref<const Eigen::MatrixXf>& landmarks, int l,
                                 const Eigen::Ref<const Eigen::MatrixXf>& agents, int m);
  /// Adds the gradients of Σ L for ∂L/∂values (1 × B) of the last forward.
  void backward(const Eigen::Ref<const Eigen::MatrixXf>& value_gradient);

  float gradient_norm() const;
  /// Adam on the three nets with their joint gradient norm clipped to `max_norm`.
  void adam_step(float learning_rate, float max_norm);
  void zero_gradients();
  void copy_parameters_from(const PooledCritic& other);
  void add_gradients_from(const PooledCritic& other);

  const PooledCriticSizes& sizes() const { return sizes_; }
  /// The three nets, for tests.
  DenseNet& landmark_net() { return landmark_net_; }
  DenseNet& agent_net() { return agent_net_; }
  DenseNet& head() { return head_; }

 private:
  PooledCriticSizes sizes_;
  DenseNet landmark_net_, agent_net_, head_;
  Eigen::MatrixXf head_input_, pooled_gradient_;
  int l_ = 0, m_ = 0;
};

}  // namespace coral::algos::marl
