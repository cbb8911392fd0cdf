#pragma once
/// \file
/// A small multilayer perceptron on Eigen for single-sample and small-batch deep RL (thesis
/// §2.3.5): fully connected layers, sigmoid / tanh / ReLU hidden units, SGD and Adam. Every
/// buffer is sized at construction; forward, backward and the optimiser steps allocate nothing.
///
/// Besides the dense input path there is a sparse one for binary inputs (one-hot planes):
/// `forward_sparse` takes the indices of the inputs that are 1, so the first layer's forward is
/// a sum of a few weight columns and its gradient touches only those columns. It computes the
/// same function and the same gradients as the dense path (tested against it).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rng.h"

namespace coral::policy {

/// A unit's activation function.
enum class Activation { kIdentity, kSigmoid, kTanh, kRelu };

/// "identity", "sigmoid", "tanh", "relu".
std::string activation_name(Activation activation);
/// The inverse of `activation_name`; throws `core::Error` naming `context` for another name.
Activation activation_from_name(const std::string& name, const std::string& context);

/// Adam's constants (Kingma & Ba 2015).
struct AdamConfig {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

class Mlp {
 public:
  /// Layer sizes {inputs, hidden..., outputs} (at least two); `hidden` for every hidden layer,
  /// `output` for the last. Weights start at zero: call `initialize`.
  /// `max_active_inputs` bounds the indices `forward_sparse` accepts.
  Mlp(std::vector<int> sizes, Activation hidden, Activation output = Activation::kIdentity,
      int max_active_inputs = 8);

  /// Weights N(0, 1)/√fan_in, biases 0 (the thesis' initialisation, SPEC §2.3).
  void initialize(core::Rng& rng);

  const std::vector<int>& sizes() const { return sizes_; }
  int num_layers() const { return static_cast<int>(layers_.size()); }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  Activation hidden_activation() const { return hidden_; }
  Activation output_activation() const { return output_; }
  /// Layer l's weights (outputs × inputs) and biases.
  Eigen::MatrixXd& weight(int l) { return layers_[l].w; }
  const Eigen::MatrixXd& weight(int l) const { return layers_[l].w; }
  Eigen::VectorXd& bias(int l) { return layers_[l].b; }
  const Eigen::VectorXd& bias(int l) const { return layers_[l].b; }
  /// The gradients accumulated by `backward` since the last step or `zero_gradients`.
  const Eigen::MatrixXd& weight_gradient(int l) const { return layers_[l].gw; }
  const Eigen::VectorXd& bias_gradient(int l) const { return layers_[l].gb; }

  /// The outputs for a dense input (input_size() numbers).
  const Eigen::VectorXd& forward(const Eigen::Ref<const Eigen::VectorXd>& input);
  /// The outputs for the binary input whose 1s are at `active` (distinct, increasing indices).
  const Eigen::VectorXd& forward_sparse(std::span<const int> active);
  /// The outputs of the last forward pass.
  const Eigen::VectorXd& output() const { return layers_.back().a; }

  /// Backpropagates dL/d(output) through the last forward pass and adds the parameter gradients
  /// to the gradient buffers.
  void backward(const Eigen::Ref<const Eigen::VectorXd>& output_gradient);
  /// Plain gradient descent: θ −= rate · g, then clears the gradients.
  void sgd_step(double learning_rate);
  /// One Adam step with the accumulated gradients, then clears them. With `lazy_first_layer`
  /// the first layer's weights (an embedding of the sparse input) are stepped, and their moments
  /// decayed, only in the columns whose gradient was touched since the last step (the
  /// semantics of PyTorch's SparseAdam); every other parameter gets the dense Adam step.
  void adam_step(double learning_rate, const AdamConfig& adam = {}, bool lazy_first_layer = false);
  void zero_gradients();
  /// Copies the weights and biases of `other` (same sizes), e.g. into a target network.
  void copy_parameters_from(const Mlp& other);
  /// Number of weights and biases.
  std::size_t parameter_count() const;

 private:
  struct Layer {
    Eigen::MatrixXd w, gw, mw, vw;  // weights, gradient, Adam moments
    Eigen::VectorXd b, gb, mb, vb;
    Eigen::VectorXd z, a, delta;  // pre-activation, activation, dL/dz
    Activation activation = Activation::kIdentity;
  };
  void finish_forward();
  void clear_first_layer_gradient();

  std::vector<int> sizes_;
  Activation hidden_, output_;
  std::vector<Layer> layers_;
  Eigen::VectorXd input_;    // the last dense input
  std::vector<int> active_;  // the last sparse input (capacity fixed)
  int num_active_ = 0;
  bool last_input_sparse_ = false;
  // Columns of the first layer's gradient that may be non-zero.
  std::vector<int> touched_columns_;
  std::vector<std::uint8_t> column_touched_;
  bool all_columns_touched_ = false;
  std::int64_t adam_steps_ = 0;
  bool adam_ready_ = false;
};

}  // namespace coral::policy
