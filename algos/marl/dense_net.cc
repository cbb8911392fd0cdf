#include "algos/marl/dense_net.h"

#include <cmath>

#include <cblas.h>
#include <Eigen/QR>

#include "core/error.h"

namespace coral::algos::marl {

std::vector<int> hidden_layer_sizes(int inputs, int hidden, int layers, int outputs) {
  std::vector<int> sizes = {inputs};
  for (int l = 0; l < layers; ++l) sizes.push_back(hidden);
  sizes.push_back(outputs);
  return sizes;
}

// OpenBLAS's own worker threads, stopped before main: coral runs BLAS on one thread (the
// learners shard the work themselves, gemm below), and Debian's pthread build starts a worker
// at load time that spins for its first ~0.1 s — a core taken from the other threads of a
// 2-core machine (measured: `coral mpe bench --threads 2` at 8 M instead of 46 M agent-steps/s
// in short runs). Called with one thread, OpenBLAS never starts them again.
extern "C" int blas_thread_shutdown_(void);

namespace {

const bool kBlasOnOneThread = [] {
  openblas_set_num_threads(1);
  blas_thread_shutdown_();
  return true;
}();

// c (m × n) = α·op(a)·op(b) + β·c, column-major, through OpenBLAS's sgemm: it picks the
// processor's kernels at run time (AVX-512 here), about 4× Eigen's SSE2 build on PPO's shapes
// (bench/RESULTS.md). One BLAS thread: the caller parallelizes over fixed shards, so the sums are
// the same whatever the thread count.
void gemm(bool ta, bool tb, int m, int n, int k, float alpha, const float* a, long lda,
          const float* b, long ldb, float beta, float* c, long ldc) {
  cblas_sgemm(CblasColMajor, ta ? CblasTrans : CblasNoTrans, tb ? CblasTrans : CblasNoTrans, m, n,
              k, alpha, a, static_cast<int>(lda), b, static_cast<int>(ldb), beta, c,
              static_cast<int>(ldc));
}

}  // namespace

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
  const auto batch = static_cast<int>(inputs.cols());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Layer& layer = layers_[l];
    const auto rows = static_cast<int>(layer.w.rows()), cols = static_cast<int>(layer.w.cols());
    layer.z.resize(rows, batch);
    gemm(false, false, rows, batch, cols, 1.0f, layer.w.data(), rows, x->data(), cols, 0.0f,
         layer.z.data(), rows);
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

void DenseNet::backward(const Eigen::Ref<const Eigen::MatrixXf>& output_gradient,
                        bool parameter_gradients) {
  for (std::size_t l = layers_.size(); l-- > 0;) {
    Layer& layer = layers_[l];
    if (l + 1 == layers_.size()) {
      layer.delta = output_gradient;
    } else {
      Layer& above = layers_[l + 1];
      const auto rows = static_cast<int>(above.w.rows()), cols = static_cast<int>(above.w.cols());
      const auto batch = static_cast<int>(above.delta.cols());
      layer.delta.resize(cols, batch);
      gemm(true, false, cols, batch, rows, 1.0f, above.w.data(), rows, above.delta.data(), rows,
           0.0f, layer.delta.data(), cols);
      if (hidden_ == policy::Activation::kRelu) {
        layer.delta.array() *= (layer.z.array() > 0.0f).cast<float>();
      } else {
        layer.delta.array() *= 1.0f - layer.a.array().square();
      }
    }
    if (!parameter_gradients) continue;
    const Eigen::MatrixXf& below = l == 0 ? input_ : layers_[l - 1].a;
    const auto rows = static_cast<int>(layer.gw.rows()), cols = static_cast<int>(layer.gw.cols());
    gemm(false, true, rows, cols, static_cast<int>(below.cols()), 1.0f, layer.delta.data(), rows,
         below.data(), cols, 1.0f, layer.gw.data(), rows);
    layer.gb += layer.delta.rowwise().sum();
  }
  if (want_input_gradient_) {
    const Layer& first = layers_.front();
    const auto rows = static_cast<int>(first.w.rows()), cols = static_cast<int>(first.w.cols());
    const auto batch = static_cast<int>(first.delta.cols());
    input_gradient_.resize(cols, batch);
    gemm(true, false, cols, batch, rows, 1.0f, first.w.data(), rows, first.delta.data(), rows, 0.0f,
         input_gradient_.data(), cols);
  }
}

float DenseNet::gradient_norm() const {
  double total = 0;
  for (const auto& layer : layers_)
    total += static_cast<double>(layer.gw.squaredNorm()) + layer.gb.squaredNorm();
  return static_cast<float>(std::sqrt(total));
}

void DenseNet::adam_step(float learning_rate, float max_norm, float epsilon) {
  scaled_adam_step(learning_rate, clip_scale(gradient_norm(), max_norm), epsilon);
}

void DenseNet::scaled_adam_step(float learning_rate, float scale, float epsilon) {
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

void DenseNet::soft_update_from(const DenseNet& other, float tau) {
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    layers_[l].w = tau * other.layers_[l].w + (1.0f - tau) * layers_[l].w;
    layers_[l].b = tau * other.layers_[l].b + (1.0f - tau) * layers_[l].b;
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
