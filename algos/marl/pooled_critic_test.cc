// The pooled critic: the value does not change when the landmarks or the other agents are
// listed in another order, one critic evaluates any count, and its gradients (through the
// pooling, into both embeddings) match finite differences.

#include "algos/marl/pooled_critic.h"

#include <gtest/gtest.h>

namespace coral::algos::marl {
namespace {

Eigen::MatrixXf random_matrix(core::Rng& rng, int rows, int cols) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

TEST(PooledCritic, TheValueDoesNotDependOnTheEntitiesOrderAndAnyCountWorks) {
  PooledCritic critic({4, 2, 4, 16});
  core::Rng rng(3);
  critic.initialize(rng);
  const Eigen::MatrixXf own = random_matrix(rng, 4, 2), landmarks = random_matrix(rng, 2, 6),
                        agents = random_matrix(rng, 4, 4);
  const Eigen::MatrixXf v = critic.forward(own, landmarks, 3, agents, 2);
  Eigen::MatrixXf landmarks2 = landmarks, agents2 = agents;
  landmarks2.col(0).swap(landmarks2.col(2));  // sample 0's landmarks in another order
  agents2.col(2).swap(agents2.col(3));        // sample 1's other agents swapped
  const Eigen::MatrixXf w = critic.forward(own, landmarks2, 3, agents2, 2);
  EXPECT_NEAR(v(0, 0), w(0, 0), 1e-5);
  EXPECT_NEAR(v(0, 1), w(0, 1), 1e-5);
  // Another sample's entities change the value (the test can fail).
  landmarks2.col(3) *= 3.0f;
  EXPECT_GT(std::abs(critic.forward(own, landmarks2, 3, agents2, 2)(0, 1) - v(0, 1)), 1e-4);
  // Eight landmarks and seven other agents, or none at all, with the same weights.
  EXPECT_EQ(critic.forward(own, random_matrix(rng, 2, 16), 8, random_matrix(rng, 4, 14), 7).cols(),
            2);
  EXPECT_EQ(critic.forward(own, Eigen::MatrixXf(2, 0), 0, Eigen::MatrixXf(4, 0), 0).cols(), 2);
}

TEST(PooledCritic, GradientsMatchFiniteDifferences) {
  PooledCritic critic({4, 2, 4, 8});
  core::Rng rng(5);
  critic.initialize(rng);
  const Eigen::MatrixXf own = random_matrix(rng, 4, 3), landmarks = random_matrix(rng, 2, 9),
                        agents = random_matrix(rng, 4, 6), c = random_matrix(rng, 1, 3);
  auto loss = [&] {
    return static_cast<double>(
        (critic.forward(own, landmarks, 3, agents, 2).array() * c.array()).sum());
  };
  critic.forward(own, landmarks, 3, agents, 2);
  critic.backward(c);
  const float h = 1e-3f;
  int checked = 0;
  for (DenseNet* net : {&critic.landmark_net(), &critic.agent_net(), &critic.head()}) {
    for (int l = 0; l < 2; ++l) {
      Eigen::MatrixXf& w = net->weight(l);
      const Eigen::MatrixXf gradient = net->weight_gradient(l);
      for (Eigen::Index k = 0; k < w.size(); k += 5) {
        const float keep = w.data()[k];
        w.data()[k] = keep + h;
        const double up = loss();
        w.data()[k] = keep - h;
        const double down = loss();
        w.data()[k] = keep;
        EXPECT_NEAR(gradient.data()[k], (up - down) / (2 * h), 2e-3) << "layer " << l << " " << k;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(critic.landmark_net().weight_gradient(0).norm(), 0.0f);
  EXPECT_GT(critic.agent_net().weight_gradient(0).norm(), 0.0f);
}

}  // namespace
}  // namespace coral::algos::marl
