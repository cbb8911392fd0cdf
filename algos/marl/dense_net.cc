#include "algos/marl/dense_net.h"

#include <cmath>

#include <Eigen/QR>

#include "core/error.h"

namespace coral::algos::marl {

DenseNet::DenseNet(std::vector<int> sizes, policy::Activation hidden)
    : sizes_(std::move(sizes)), hidden_(hidden) {
  core::require(sizes_.size() >= 2, "dense net: at least an input and an output size");
  core::require(hidden_ == policy::Activation::kRelu || hidden_ == policy::Activation::kTanh,
                "dense net: hidden units are relu or tanh");
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    Layer layer;
    layer.w = Eigen::MatrixXf::Zero(sizes_[l + 1], sizes_[l]);
    layer.gw = layer.mw = layer.vw = layer.w;
    layer.b = Eigen::VectorXf::Zero(sizes_[l + 1]);
    layer.gb = layer.mb = layer.vb = layer.b;
    layers_.push_back(std::move(layer));
  }
}

void DenseNet::initialize(core::Rng& rng, float hidden_gain, float output_gain) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    const auto rows = layer.w.rows(), cols = layer.w.cols();
    const auto n = std::max(rows, cols);
    Eigen::MatrixXd g(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) g(i, j) = rng.normal();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
    Eigen::MatrixXd q = qr.householderQ();
    // Signs of R's diagonal make the draw uniform over orthogonal matrices (Mezzadri 2007).
    const Eigen::MatrixXd r = qr.matrixQR().triangularView<Eigen::Upper>();
    for (Eigen::Index j = 0; j < n; ++j)
      if (r(j, j) < 0) q.col(j) = -q.col(j);
    const float gain = l + 1 == layers_.size() ? output_gain : hidden_gain;
    layer.w = (q.topLeftCorner(rows, cols) * gain).cast<float>();
    layer.b.setZero();
  }
}

const Eigen::MatrixXf& DenseNet::forward(const Eigen::Ref<const Eigen::MatrixXf>& inputs) {
  input_ = inputs;
  const Eigen::MatrixXf* x = &input_;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    layer.z.noalias() = layer.w * *x;
    layer.z.colwise() += layer.b;
    if (l + 1 == layers_.size()) {
      layer.a = layer.z;
    } else if (hidden_ == policy::Activation::kRelu) {
      layer.a = layer.z.cwiseMax(0.0f);
    } else {
      layer.a = layer.z.array().tanh().matrix();
    }
    x = &layer.a;
  }
  return layers_.back().a;
}

void DenseNet::backward(const Eigen::Ref<const Eigen::MatrixXf>& output_gradient) {
  for (std::size_t l = layers_.size(); l-- > 0;) {
    Layer& layer = layers_[l];
    if (l + 1 == layers_.size()) {
      layer.delta = output_gradient;
    } else {
      Layer& above = layers_[l + 1];
      layer.delta.noalias() = above.w.transpose() * above.delta;
      if (hidden_ == policy::Activation::kRelu) {
        layer.delta.array() *= (layer.z.array() > 0.0f).cast<float>();
      } else {
        layer.delta.array() *= 1.0f - layer.a.array().square();
      }
    }
    const Eigen::MatrixXf& below = l == 0 ? input_ : layers_[l - 1].a;
    layer.gw.noalias() += layer.delta * below.transpose();
    layer.gb += layer.delta.rowwise().sum();
  }
}

float DenseNet::gradient_norm() const {
  double total = 0;
  for (const auto& layer : layers_)
    total += static_cast<double>(layer.gw.squaredNorm()) + layer.gb.squaredNorm();
  return static_cast<float>(std::sqrt(total));
}

void DenseNet::adam_step(float learning_rate, float max_norm, float epsilon) {
  float scale = 1.0f;
  if (max_norm > 0) {
    const float norm = gradient_norm();
    if (norm > max_norm) scale = max_norm / (norm + 1e-6f);
  }
  ++adam_steps_;
  const float beta1 = 0.9f, beta2 = 0.999f;
  const float c1 = 1.0f - static_cast<float>(std::pow(beta1, adam_steps_));
  const float c2 = 1.0f - static_cast<float>(std::pow(beta2, adam_steps_));
  const float step = learning_rate * std::sqrt(c2) / c1;
  for (auto& layer : layers_) {
    layer.mw = beta1 * layer.mw + (1 - beta1) * scale * layer.gw;
    layer.vw = beta2 * layer.vw + (1 - beta2) * (scale * layer.gw).cwiseAbs2();
    layer.w.array() -=
        step * layer.mw.array() / (layer.vw.array().sqrt() + epsilon * std::sqrt(c2));
    layer.mb = beta1 * layer.mb + (1 - beta1) * scale * layer.gb;
    layer.vb = beta2 * layer.vb + (1 - beta2) * (scale * layer.gb).cwiseAbs2();
    layer.b.array() -=
        step * layer.mb.array() / (layer.vb.array().sqrt() + epsilon * std::sqrt(c2));
  }
  zero_gradients();
}

void DenseNet::zero_gradients() {
  for (auto& layer : layers_) {
    layer.gw.setZero();
    layer.gb.setZero();
  }
}

void DenseNet::copy_parameters_from(const DenseNet& other) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    layers_[l].w = other.layers_[l].w;
    layers_[l].b = other.layers_[l].b;
  }
}

void DenseNet::add_gradients_from(const DenseNet& other) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    layers_[l].gw += other.layers_[l].gw;
    layers_[l].gb += other.layers_[l].gb;
  }
}

policy::Mlp DenseNet::to_mlp() const {
  policy::Mlp mlp(sizes_, hidden_, policy::Activation::kIdentity);
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    mlp.weight(static_cast<int>(l)) = layers_[l].w.cast<double>();
    mlp.bias(static_cast<int>(l)) = layers_[l].b.cast<double>();
  }
  return mlp;
}

}  // namespace coral::algos::marl
