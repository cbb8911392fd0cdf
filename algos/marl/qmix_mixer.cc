#include "algos/marl/qmix_mixer.h"

#include <cmath>

namespace coral::algos::marl {

QmixMixer::QmixMixer(int agents, int state_size, int embed, int hyper_embed)
    : agents_(agents),
      embed_(embed),
      w1_({state_size, hyper_embed, agents * embed}, policy::Activation::kRelu),
      b1_({state_size, embed}, policy::Activation::kRelu),
      w2_({state_size, hyper_embed, embed}, policy::Activation::kRelu),
      v_({state_size, embed, 1}, policy::Activation::kRelu) {}

void QmixMixer::initialize(core::Rng& rng) {
  for (DenseNet* net : networks()) net->initialize(rng, 1.0f, kOutputGain);
}

const Eigen::RowVectorXf& QmixMixer::forward(const Eigen::Ref<const Eigen::MatrixXf>& qs,
                                             const Eigen::Ref<const Eigen::MatrixXf>& states) {
  const Eigen::Index e = embed_;
  qs_ = qs;
  a_ = w1_.forward(states);
  pre_ = b1_.forward(states);
  c_ = w2_.forward(states);
  for (int i = 0; i < agents_; ++i)  // pre += q_i·|W1|_{i,·}, column by column
    pre_.array() += a_.middleRows(i * e, e).array().abs().rowwise() * qs.row(i).array();
  h_ = pre_.unaryExpr([](float x) { return x > 0 ? x : std::expm1(x); });
  total_ = (h_.array() * c_.array().abs()).colwise().sum().matrix() + v_.forward(states).row(0);
  return total_;
}

void QmixMixer::backward(const Eigen::Ref<const Eigen::RowVectorXf>& g) {
  const Eigen::Index e = embed_;
  v_.backward(g);
  const auto sign = [](float x) { return x > 0 ? 1.0f : x < 0 ? -1.0f : 0.0f; };
  dc_ = (h_.array() * c_.unaryExpr(sign).array()).rowwise() * g.array();
  // ∂L/∂pre = g·|w2|·ELU′(pre), ELU′ = 1 above 0, exp(pre) below.
  dpre_ = (c_.array().abs().rowwise() * g.array()) *
          pre_.unaryExpr([](float x) { return x > 0 ? 1.0f : std::exp(x); }).array();
  w2_.backward(dc_);
  b1_.backward(dpre_);
  da_.resize(agents_ * e, g.cols());
  dq_.resize(agents_, g.cols());
  for (int i = 0; i < agents_; ++i) {
    const auto w = a_.middleRows(i * e, e).array();
    da_.middleRows(i * e, e).array() =
        (dpre_.array() * w.unaryExpr(sign)).rowwise() * qs_.row(i).array();
    dq_.row(i) = (dpre_.array() * w.abs()).colwise().sum().matrix();
  }
  w1_.backward(da_);
}

void QmixMixer::copy_parameters_from(const QmixMixer& other) {
  w1_.copy_parameters_from(other.w1_);
  b1_.copy_parameters_from(other.b1_);
  w2_.copy_parameters_from(other.w2_);
  v_.copy_parameters_from(other.v_);
}

}  // namespace coral::algos::marl
