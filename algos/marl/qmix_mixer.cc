#include "algos/marl/qmix_mixer.h"

#include <cmath>

namespace coral::algos::marl {

namespace {

float sign(float x) { return x > 0 ? 1.0f : x < 0 ? -1.0f : 0.0f; }

}  // namespace

QmixMixer::QmixMixer(int agents, int state_size, int embed, int hyper_embed)
    : agents_(agents),
      embed_(embed),
      w1_({state_size, hyper_embed, agents * embed}, policy::Activation::kRelu),
      b1_({state_size, embed}, policy::Activation::kRelu),
      w2_({state_size, hyper_embed, embed}, policy::Activation::kRelu),
      v_({state_size, embed, 1}, policy::Activation::kRelu) {}

void QmixMixer::initialize(core::Rng& rng) {
  for (DenseNet* net : networks()) net->initialize(rng, 1.0f, 0.1f);
}

const Eigen::RowVectorXf& QmixMixer::forward(const Eigen::Ref<const Eigen::MatrixXf>& qs,
                                             const Eigen::Ref<const Eigen::MatrixXf>& states) {
  const Eigen::Index batch = qs.cols(), e = embed_;
  qs_ = qs;
  a_ = w1_.forward(states);
  const Eigen::MatrixXf& b1 = b1_.forward(states);
  c_ = w2_.forward(states);
  const Eigen::MatrixXf& v = v_.forward(states);
  pre_ = b1;
  for (Eigen::Index b = 0; b < batch; ++b)
    for (int i = 0; i < agents_; ++i)
      for (Eigen::Index k = 0; k < e; ++k) pre_(k, b) += qs(i, b) * std::fabs(a_(i * e + k, b));
  h_ = pre_.unaryExpr([](float x) { return x > 0 ? x : std::expm1(x); });
  total_ = v.row(0);
  for (Eigen::Index b = 0; b < batch; ++b)
    for (Eigen::Index k = 0; k < e; ++k) total_(b) += h_(k, b) * std::fabs(c_(k, b));
  return total_;
}

void QmixMixer::backward(const Eigen::Ref<const Eigen::RowVectorXf>& g) {
  const Eigen::Index batch = g.cols(), e = embed_;
  v_.backward(g);
  Eigen::MatrixXf dc(e, batch), dpre(e, batch), da(agents_ * e, batch);
  for (Eigen::Index b = 0; b < batch; ++b)
    for (Eigen::Index k = 0; k < e; ++k) {
      dc(k, b) = g(b) * h_(k, b) * sign(c_(k, b));
      const float dh = g(b) * std::fabs(c_(k, b));
      dpre(k, b) = pre_(k, b) > 0 ? dh : dh * std::exp(pre_(k, b));  // ELU′
    }
  w2_.backward(dc);
  b1_.backward(dpre);
  dq_.setZero(agents_, batch);
  for (Eigen::Index b = 0; b < batch; ++b)
    for (int i = 0; i < agents_; ++i)
      for (Eigen::Index k = 0; k < e; ++k) {
        const float w = a_(i * e + k, b);
        da(i * e + k, b) = dpre(k, b) * qs_(i, b) * sign(w);
        dq_(i, b) += dpre(k, b) * std::fabs(w);
      }
  w1_.backward(da);
}

void QmixMixer::copy_parameters_from(const QmixMixer& other) {
  w1_.copy_parameters_from(other.w1_);
  b1_.copy_parameters_from(other.b1_);
  w2_.copy_parameters_from(other.w2_);
  v_.copy_parameters_from(other.v_);
}

}  // namespace coral::algos::marl
