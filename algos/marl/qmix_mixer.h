#pragma once
/// \file
/// QMIX's mixing network (Rashid et al. 2018, "QMIX: Monotonic Value Function Factorisation for
/// Deep Multi-Agent Reinforcement Learning", §4.2 and Fig. 2), for a batch of B columns:
///
///     h   = ELU(Σ_i q_i·|W1(s)|_{i,·} + b1(s))        (embed numbers)
///     Q_tot = Σ_k h_k·|w2(s)|_k + V(s)
///
/// W1 (n × embed) and w2 (embed) come from hypernetworks on the global state s with one hidden
/// ReLU layer of `hyper_embed` units (PyMARL's hypernet_layers = 2), b1 from a linear layer, V
/// from one hidden ReLU layer of `embed` units. The absolute values make ∂Q_tot/∂q_i ≥ 0 (the
/// derivative of |x| at 0 taken as 0). Gradients are summed over the batch, as DenseNet's.

#include <vector>

#include <Eigen/Core>

#include "algos/marl/dense_net.h"
#include "core/rng.h"

namespace coral::algos::marl {

class QmixMixer {
 public:
  QmixMixer(int agents, int state_size, int embed, int hyper_embed);

  /// Orthogonal weights, gain 1 in the hidden layers and kOutputGain in the output layers,
  /// biases 0. The small output gain keeps the mixer's initial ∂Q_tot/∂q_i near 1 rather than
  /// hundreds (|W1|·|w2| summed over the embedding, from hypernetworks of ~8-unit-norm hidden
  /// activations): with gain 1 the mixer amplified the agents' max-over-actions bias until
  /// Q_tot diverged on simple_spread (measured: loss 391 → 1 930 over 100 000 steps, return
  /// −71 against random's −26).
  void initialize(core::Rng& rng);
  static constexpr float kOutputGain = 0.1f;
  int agents() const { return agents_; }

  /// Q_tot (B) for the agents' Q values (agents × B) and the states (state_size × B); kept for
  /// backward.
  const Eigen::RowVectorXf& forward(const Eigen::Ref<const Eigen::MatrixXf>& qs,
                                    const Eigen::Ref<const Eigen::MatrixXf>& states);
  /// Adds the parameters' gradients of Σ_b L for ∂L/∂Q_tot (B) of the last forward, and writes
  /// ∂L/∂q (agents × B) into q_gradient().
  void backward(const Eigen::Ref<const Eigen::RowVectorXf>& total_gradient);
  const Eigen::MatrixXf& q_gradient() const { return dq_; }

  /// The four hypernetworks (W1, b1, w2, V), for clipping and Adam steps.
  std::vector<DenseNet*> networks() { return {&w1_, &b1_, &w2_, &v_}; }
  void copy_parameters_from(const QmixMixer& other);

 private:
  int agents_, embed_;
  DenseNet w1_, b1_, w2_, v_;
  Eigen::MatrixXf qs_, a_, c_, pre_, h_, dq_, dc_, dpre_, da_;
  Eigen::RowVectorXf total_;
};

}  // namespace coral::algos::marl
