#pragma once
/// \file
/// A fully connected network in float32 for PPO's minibatches: inputs are columns of a matrix
/// (features × batch), so every layer is one matrix product (OpenBLAS's sgemm, one thread per
/// call; the rest in Eigen). Hidden units ReLU or tanh,
/// a linear output; orthogonal initialization with a gain per layer (Saxe et al. 2014, as MAPPO
/// initializes: √2 hidden, 0.01 for the actor's logits, 1 for the critic's value); gradients
/// summed over the batch; gradient-norm clipping; Adam (Kingma & Ba 2015). Buffers are sized for
/// the largest batch seen, so a training loop with fixed batch sizes allocates nothing after its
/// first update. The trained network is written as a policy::Mlp (policy file) for execution.

#include <vector>

#include <Eigen/Core>

#include "core/rng.h"
#include "policy/mlp.h"

namespace coral::algos::marl {

/// The factor that brings a gradient of norm `norm` down to `max_norm` (1 when it is already
/// within, or when max_norm ≤ 0: no clipping).
inline float clip_scale(float norm, float max_norm) {
  return max_norm > 0 && norm > max_norm ? max_norm / (norm + 1e-6f) : 1.0f;
}

/// The sizes {inputs, hidden × layers, outputs} of a network with `layers` equal hidden layers.
std::vector<int> hidden_layer_sizes(int inputs, int hidden, int layers, int outputs);

class DenseNet {
 public:
  /// sizes {inputs, hidden…, outputs}; `hidden` is kRelu or kTanh.
  DenseNet(std::vector<int> sizes, policy::Activation hidden);

  /// Orthogonal weights with gain `hidden_gain` in the hidden layers and `output_gain` in the
  /// last, biases 0.
  void initialize(core::Rng& rng, float hidden_gain, float output_gain);

  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  const std::vector<int>& sizes() const { return sizes_; }

  /// Outputs (outputs × batch) for inputs (inputs × batch); kept for `backward`.
  const Eigen::MatrixXf& forward(const Eigen::Ref<const Eigen::MatrixXf>& inputs);
  /// Adds the gradients of Σ_batch L for ∂L/∂outputs (outputs × batch) of the last forward;
  /// without `parameter_gradients` only the input gradient is computed (a net that is not being
  /// trained, through which another's gradient passes), the parameters' left as they are.
  void backward(const Eigen::Ref<const Eigen::MatrixXf>& output_gradient,
                bool parameter_gradients = true);
  /// ∂L/∂inputs (inputs × batch) of the last `backward`, computed there when `want` (for a net
  /// that feeds on another's outputs).
  void want_input_gradient(bool want) { want_input_gradient_ = want; }
  const Eigen::MatrixXf& input_gradient() const { return input_gradient_; }
  /// √(Σ g²) over every parameter's gradient.
  float gradient_norm() const;
  /// One Adam step with the gradients scaled so that their norm is at most `max_norm` (≤ 0: no
  /// clipping), then clears them.
  void adam_step(float learning_rate, float max_norm, float epsilon = 1e-5f);
  /// One Adam step on the gradients times `scale` (clipping decided by the caller, for networks
  /// clipped together), then clears them.
  void scaled_adam_step(float learning_rate, float scale, float epsilon = 1e-5f);
  void zero_gradients();
  /// Copies the weights and biases of `other` (same sizes): a replica for a shard of a batch.
  void copy_parameters_from(const DenseNet& other);
  /// θ ← τ·θ_other + (1 − τ)·θ for every weight and bias (Polyak averaging of a target network,
  /// Lillicrap et al. 2016, §3).
  void soft_update_from(const DenseNet& other, float tau);
  /// Adds `other`'s gradients (same sizes) to this network's.
  void add_gradients_from(const DenseNet& other);

  /// The network as a policy::Mlp (doubles), for the policy file.
  policy::Mlp to_mlp() const;
  /// Weights and biases, for tests.
  Eigen::MatrixXf& weight(int l) { return layers_[static_cast<std::size_t>(l)].w; }
  Eigen::VectorXf& bias(int l) { return layers_[static_cast<std::size_t>(l)].b; }
  const Eigen::MatrixXf& weight_gradient(int l) const {
    return layers_[static_cast<std::size_t>(l)].gw;
  }
  const Eigen::VectorXf& bias_gradient(int l) const {
    return layers_[static_cast<std::size_t>(l)].gb;
  }

 private:
  struct Layer {
    Eigen::MatrixXf w, gw, mw, vw;
    Eigen::VectorXf b, gb, mb, vb;
    Eigen::MatrixXf z, a, delta;  // per batch column
  };
  std::vector<int> sizes_;
  policy::Activation hidden_;
  std::vector<Layer> layers_;
  Eigen::MatrixXf input_, input_gradient_;
  bool want_input_gradient_ = false;
  long long adam_steps_ = 0;
};

}  // namespace coral::algos::marl
