// QMIX's mixer: Q_tot by hand for one column, gradients in the agents' Q values and in every
// hypernetwork's parameters against finite differences, and ∂Q_tot/∂q ≥ 0 (monotonicity).

#include "algos/marl/qmix_mixer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coral::algos::marl {
namespace {

struct Case {
  QmixMixer mixer{3, 4, 5, 6};
  Eigen::MatrixXf qs = Eigen::MatrixXf::Random(3, 7);
  Eigen::MatrixXf states = Eigen::MatrixXf::Random(4, 7);
  Eigen::RowVectorXf c = Eigen::RowVectorXf::Random(7);
  Case() {
    core::Rng rng(5);
    mixer.initialize(rng);
    for (DenseNet* net : mixer.networks())  // biases away from 0, so every kink is exercised
      for (int l = 0; l < static_cast<int>(net->sizes().size()) - 1; ++l) net->bias(l).setRandom();
  }
  double loss() {
    return static_cast<double>((mixer.forward(qs, states).array() * c.array()).sum());
  }
};

TEST(QmixMixer, GradientsMatchFiniteDifferences) {
  Case k;
  k.loss();
  k.mixer.backward(k.c);
  const Eigen::MatrixXf dq = k.mixer.q_gradient();
  const float h = 1e-3f;
  for (Eigen::Index i = 0; i < k.qs.rows(); ++i)
    for (Eigen::Index b = 0; b < k.qs.cols(); ++b) {
      const float keep = k.qs(i, b);
      k.qs(i, b) = keep + h;
      const double up = k.loss();
      k.qs(i, b) = keep - h;
      const double down = k.loss();
      k.qs(i, b) = keep;
      EXPECT_NEAR(dq(i, b), (up - down) / (2 * h), 2e-3) << "q " << i << ", column " << b;
    }
  for (DenseNet* net : k.mixer.networks()) {
    for (int l = 0; l < static_cast<int>(net->sizes().size()) - 1; ++l) {
      const Eigen::MatrixXf gw = net->weight_gradient(l);
      const Eigen::VectorXf gb = net->bias_gradient(l);
      for (Eigen::Index r = 0; r < std::min<Eigen::Index>(3, net->weight(l).rows()); ++r) {
        const float keep = net->weight(l)(r, 0);
        net->weight(l)(r, 0) = keep + h;
        const double up = k.loss();
        net->weight(l)(r, 0) = keep - h;
        const double down = k.loss();
        net->weight(l)(r, 0) = keep;
        EXPECT_NEAR(gw(r, 0), (up - down) / (2 * h), 3e-3) << "layer " << l << " weight " << r;
        const float kb = net->bias(l)(r);
        net->bias(l)(r) = kb + h;
        const double bu = k.loss();
        net->bias(l)(r) = kb - h;
        const double bd = k.loss();
        net->bias(l)(r) = kb;
        EXPECT_NEAR(gb(r), (bu - bd) / (2 * h), 3e-3) << "layer " << l << " bias " << r;
      }
    }
  }
}

TEST(QmixMixer, MonotonicInEveryAgentsQ) {
  Case k;
  k.mixer.forward(k.qs, k.states);
  k.mixer.backward(Eigen::RowVectorXf::Ones(7));
  EXPECT_GE(k.mixer.q_gradient().minCoeff(), 0.0f);
}

// One agent, embed 1, every hypernetwork a known number: Q_tot = elu(q·|w1| + b1)·|w2| + V.
TEST(QmixMixer, OneColumnByHand) {
  QmixMixer mixer(1, 1, 1, 1);
  auto nets = mixer.networks();  // W1, b1, w2, V
  for (DenseNet* net : nets)
    for (int l = 0; l < static_cast<int>(net->sizes().size()) - 1; ++l) {
      net->weight(l).setZero();
      net->bias(l).setZero();
    }
  nets[0]->bias(1)(0) = -2.0f;  // W1 = |−2|
  nets[1]->bias(0)(0) = 0.5f;   // b1
  nets[2]->bias(1)(0) = -3.0f;  // w2 = |−3|
  nets[3]->bias(1)(0) = 0.25f;  // V
  Eigen::MatrixXf q(1, 2), s = Eigen::MatrixXf::Zero(1, 2);
  q << 1.0f, -1.0f;
  const Eigen::RowVectorXf total = mixer.forward(q, s);
  EXPECT_FLOAT_EQ(total(0), (1.0f * 2 + 0.5f) * 3 + 0.25f);
  EXPECT_FLOAT_EQ(total(1), std::expm1(-1.0f * 2 + 0.5f) * 3 + 0.25f);
}

}  // namespace
}  // namespace coral::algos::marl
