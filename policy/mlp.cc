#include "policy/mlp.h"

#include <cmath>

#include "core/error.h"

namespace coral::policy {

std::string activation_name(Activation activation) {
  switch (activation) {
    case Activation::kIdentity:
      return "identity";
    case Activation::kSigmoid:
      return "sigmoid";
    case Activation::kTanh:
      return "tanh";
    case Activation::kRelu:
      return "relu";
  }
  return "identity";
}

Activation activation_from_name(const std::string& name, const std::string& context) {
  for (auto a :
       {Activation::kIdentity, Activation::kSigmoid, Activation::kTanh, Activation::kRelu}) {
    if (activation_name(a) == name) return a;
  }
  throw core::Error(context + ": unknown activation \"" + name + "\"",
                    "expected identity, sigmoid, tanh or relu");
}

namespace {

void activate(Activation f, const Eigen::VectorXd& z, Eigen::VectorXd& a) {
  switch (f) {
    case Activation::kIdentity:
      a = z;
      break;
    case Activation::kSigmoid:
      for (Eigen::Index k = 0; k < z.size(); ++k) a[k] = 1.0 / (1.0 + std::exp(-z[k]));
      break;
    case Activation::kTanh:
      for (Eigen::Index k = 0; k < z.size(); ++k) a[k] = std::tanh(z[k]);
      break;
    case Activation::kRelu:
      a = z.cwiseMax(0.0);
      break;
  }
}

/// delta ⊙= f'(z), written with the activation a = f(z).
void multiply_by_derivative(Activation f, const Eigen::VectorXd& z, const Eigen::VectorXd& a,
                            Eigen::VectorXd& delta) {
  switch (f) {
    case Activation::kIdentity:
      break;
    case Activation::kSigmoid:
      delta.array() *= a.array() * (1.0 - a.array());
      break;
    case Activation::kTanh:
      delta.array() *= 1.0 - a.array().square();
      break;
    case Activation::kRelu:
      for (Eigen::Index k = 0; k < z.size(); ++k) {
        if (!(z[k] > 0.0)) delta[k] = 0.0;
      }
      break;
  }
}

}  // namespace

Mlp::Mlp(std::vector<int> sizes, Activation hidden, Activation output, int max_active_inputs)
    : sizes_(std::move(sizes)), hidden_(hidden), output_(output) {
  core::require(sizes_.size() >= 2, "mlp: at least an input and an output layer are needed");
  for (int n : sizes_) core::require(n > 0, "mlp: every layer size must be positive");
  core::require(max_active_inputs > 0, "mlp: max_active_inputs must be positive");
  const int count = static_cast<int>(sizes_.size()) - 1;
  layers_.resize(count);
  for (int l = 0; l < count; ++l) {
    Layer& layer = layers_[l];
    const int in = sizes_[l], out = sizes_[l + 1];
    layer.w = Eigen::MatrixXd::Zero(out, in);
    layer.gw = Eigen::MatrixXd::Zero(out, in);
    layer.b = layer.gb = layer.z = layer.a = layer.delta = Eigen::VectorXd::Zero(out);
    layer.activation = l + 1 == count ? output_ : hidden_;
  }
  input_ = Eigen::VectorXd::Zero(sizes_.front());
  active_.assign(static_cast<std::size_t>(max_active_inputs), 0);
  column_touched_.assign(static_cast<std::size_t>(sizes_.front()), 0);
  touched_columns_.reserve(static_cast<std::size_t>(sizes_.front()));
}

void Mlp::initialize(core::Rng& rng) {
  for (Layer& layer : layers_) {
    const double scale = 1.0 / std::sqrt(static_cast<double>(layer.w.cols()));
    // Column-major order: input unit by input unit.
    for (Eigen::Index c = 0; c < layer.w.cols(); ++c) {
      for (Eigen::Index r = 0; r < layer.w.rows(); ++r) layer.w(r, c) = rng.normal() * scale;
    }
    layer.b.setZero();
  }
  zero_gradients();
}

const Eigen::VectorXd& Mlp::forward(const Eigen::Ref<const Eigen::VectorXd>& input) {
  if (input.size() != input_size()) {
    throw core::Error("mlp: the input has " + std::to_string(input.size()) + " numbers, expected " +
                      std::to_string(input_size()));
  }
  input_ = input;
  last_input_sparse_ = false;
  Layer& first = layers_.front();
  first.z.noalias() = first.w * input_;
  first.z += first.b;
  finish_forward();
  return output();
}

const Eigen::VectorXd& Mlp::forward_sparse(std::span<const int> active) {
  if (active.size() > active_.size())
    throw core::Error("mlp: too many active inputs for forward_sparse");
  Layer& first = layers_.front();
  first.z.setZero();
  num_active_ = 0;
  for (int k : active) {
    if (k < 0 || k >= input_size() || (num_active_ > 0 && k <= active_[num_active_ - 1])) {
      throw core::Error(
          "mlp: active inputs must be distinct increasing indices below the input size");
    }
    active_[num_active_++] = k;
    first.z += first.w.col(k);
  }
  first.z += first.b;
  last_input_sparse_ = true;
  finish_forward();
  return output();
}

void Mlp::finish_forward() {
  activate(layers_[0].activation, layers_[0].z, layers_[0].a);
  for (std::size_t l = 1; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    layer.z.noalias() = layer.w * layers_[l - 1].a;
    layer.z += layer.b;
    activate(layer.activation, layer.z, layer.a);
  }
}

void Mlp::backward(const Eigen::Ref<const Eigen::VectorXd>& output_gradient) {
  if (output_gradient.size() != output_size())
    throw core::Error("mlp: the output gradient has the wrong size");
  const int last = num_layers() - 1;
  layers_[last].delta = output_gradient;
  multiply_by_derivative(layers_[last].activation, layers_[last].z, layers_[last].a,
                         layers_[last].delta);
  for (int l = last; l >= 1; --l) {
    Layer& layer = layers_[l];
    Layer& below = layers_[l - 1];
    layer.gw.noalias() += layer.delta * below.a.transpose();
    layer.gb += layer.delta;
    below.delta.noalias() = layer.w.transpose() * layer.delta;
    multiply_by_derivative(below.activation, below.z, below.a, below.delta);
  }
  Layer& first = layers_.front();
  first.gb += first.delta;
  if (last_input_sparse_) {
    for (int n = 0; n < num_active_; ++n) {
      const int k = active_[n];
      first.gw.col(k) += first.delta;
      if (!column_touched_[k]) {
        column_touched_[k] = 1;
        touched_columns_.push_back(k);
      }
    }
  } else {
    first.gw.noalias() += first.delta * input_.transpose();
    all_columns_touched_ = true;
  }
}

void Mlp::clear_first_layer_gradient() {
  Layer& first = layers_.front();
  if (all_columns_touched_) {
    first.gw.setZero();
    std::fill(column_touched_.begin(), column_touched_.end(), 0);
  } else {
    for (int k : touched_columns_) {
      first.gw.col(k).setZero();
      column_touched_[k] = 0;
    }
  }
  touched_columns_.clear();
  all_columns_touched_ = false;
  first.gb.setZero();
}

void Mlp::zero_gradients() {
  for (std::size_t l = 1; l < layers_.size(); ++l) {
    layers_[l].gw.setZero();
    layers_[l].gb.setZero();
  }
  all_columns_touched_ = true;
  clear_first_layer_gradient();
}

void Mlp::sgd_step(double learning_rate) {
  for (std::size_t l = 1; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    layer.w.noalias() -= learning_rate * layer.gw;
    layer.b.noalias() -= learning_rate * layer.gb;
    layer.gw.setZero();
    layer.gb.setZero();
  }
  Layer& first = layers_.front();
  if (all_columns_touched_) {
    first.w.noalias() -= learning_rate * first.gw;
  } else {
    for (int k : touched_columns_) first.w.col(k).noalias() -= learning_rate * first.gw.col(k);
  }
  first.b.noalias() -= learning_rate * first.gb;
  clear_first_layer_gradient();
}

void Mlp::adam_step(double learning_rate, const AdamConfig& adam, bool lazy_first_layer) {
  if (!adam_ready_) {  // the moments are allocated once, on the first Adam step
    for (Layer& layer : layers_) {
      layer.mw = layer.vw = Eigen::MatrixXd::Zero(layer.w.rows(), layer.w.cols());
      layer.mb = layer.vb = Eigen::VectorXd::Zero(layer.b.size());
    }
    adam_ready_ = true;
  }
  ++adam_steps_;
  const double correction1 = 1.0 - std::pow(adam.beta1, static_cast<double>(adam_steps_));
  const double correction2 = 1.0 - std::pow(adam.beta2, static_cast<double>(adam_steps_));
  const double step = learning_rate * std::sqrt(correction2) / correction1;
  auto update = [&](auto& theta, auto& g, auto& m, auto& v) {
    m.array() = adam.beta1 * m.array() + (1.0 - adam.beta1) * g.array();
    v.array() = adam.beta2 * v.array() + (1.0 - adam.beta2) * g.array().square();
    theta.array() -= step * m.array() / (v.array().sqrt() + adam.epsilon * std::sqrt(correction2));
  };
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    if (l == 0 && lazy_first_layer && !all_columns_touched_) {
      for (int k : touched_columns_) {
        auto w = layer.w.col(k), g = layer.gw.col(k), m = layer.mw.col(k), v = layer.vw.col(k);
        update(w, g, m, v);
      }
    } else {
      update(layer.w, layer.gw, layer.mw, layer.vw);
    }
    update(layer.b, layer.gb, layer.mb, layer.vb);
  }
  for (std::size_t l = 1; l < layers_.size(); ++l) {
    layers_[l].gw.setZero();
    layers_[l].gb.setZero();
  }
  clear_first_layer_gradient();
}

void Mlp::copy_parameters_from(const Mlp& other) {
  if (other.sizes_ != sizes_)
    throw core::Error("mlp: cannot copy parameters between networks of different sizes");
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    layers_[l].w = other.layers_[l].w;
    layers_[l].b = other.layers_[l].b;
  }
}

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (const Layer& layer : layers_) n += static_cast<std::size_t>(layer.w.size() + layer.b.size());
  return n;
}

}  // namespace coral::policy
