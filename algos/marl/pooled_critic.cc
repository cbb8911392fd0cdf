#include "algos/marl/pooled_critic.h"

#include <cmath>

namespace coral::algos::marl {

PooledCritic::PooledCritic(PooledCriticSizes sizes)
    : sizes_(sizes),
      landmark_net_({sizes.landmark, sizes.hidden, sizes.hidden}, policy::Activation::kRelu),
      agent_net_({sizes.agent, sizes.hidden, sizes.hidden}, policy::Activation::kRelu),
      head_({sizes.own + 2 * sizes.hidden, sizes.hidden, sizes.hidden, 1},
            policy::Activation::kRelu) {
  head_.want_input_gradient(true);
}

void PooledCritic::initialize(core::Rng& rng) {
  const float relu_gain = std::sqrt(2.0f);
  landmark_net_.initialize(rng, relu_gain, relu_gain);
  agent_net_.initialize(rng, relu_gain, relu_gain);
  head_.initialize(rng, relu_gain, 1.0f);
}

namespace {

// pooled.col(b) = mean of embedded's columns b·count … b·count + count − 1 (zeros when count = 0).
void mean_pool(const Eigen::MatrixXf& embedded, int count, Eigen::Block<Eigen::MatrixXf> pooled) {
  if (count == 0) {
    pooled.setZero();
    return;
  }
  const float inv = 1.0f / static_cast<float>(count);
  for (Eigen::Index b = 0; b < pooled.cols(); ++b)
    pooled.col(b) = embedded.middleCols(b * count, count).rowwise().sum() * inv;
}

// The pooled mean's gradient spread back: every member gets gradient/count.
void unpool(const Eigen::Ref<const Eigen::MatrixXf>& gradient, int count, Eigen::MatrixXf& spread) {
  spread.resize(gradient.rows(), gradient.cols() * count);
  const float inv = 1.0f / static_cast<float>(count);
  for (Eigen::Index b = 0; b < gradient.cols(); ++b)
    spread.middleCols(b * count, count).colwise() = gradient.col(b) * inv;
}

}  // namespace

const Eigen::MatrixXf& PooledCritic::forward(const Eigen::Ref<const Eigen::MatrixXf>& own,
                                             const Eigen::Ref<const Eigen::MatrixXf>& landmarks,
                                             int l, const Eigen::Ref<const Eigen::MatrixXf>& agents,
                                             int m) {
  const Eigen::Index batch = own.cols(), h = sizes_.hidden;
  l_ = l;
  m_ = m;
  head_input_.resize(sizes_.own + 2 * h, batch);
  head_input_.topRows(sizes_.own) = own;
  if (l > 0)
    mean_pool(landmark_net_.forward(landmarks), l, head_input_.middleRows(sizes_.own, h));
  else
    head_input_.middleRows(sizes_.own, h).setZero();
  if (m > 0)
    mean_pool(agent_net_.forward(agents), m, head_input_.bottomRows(h));
  else
    head_input_.bottomRows(h).setZero();
  return head_.forward(head_input_);
}

void PooledCritic::backward(const Eigen::Ref<const Eigen::MatrixXf>& value_gradient) {
  head_.backward(value_gradient);
  const Eigen::MatrixXf& g = head_.input_gradient();
  const Eigen::Index h = sizes_.hidden;
  if (l_ > 0) {
    unpool(g.middleRows(sizes_.own, h), l_, pooled_gradient_);
    landmark_net_.backward(pooled_gradient_);
  }
  if (m_ > 0) {
    unpool(g.bottomRows(h), m_, pooled_gradient_);
    agent_net_.backward(pooled_gradient_);
  }
}

float PooledCritic::gradient_norm() const {
  const double a = landmark_net_.gradient_norm(), b = agent_net_.gradient_norm(),
               c = head_.gradient_norm();
  return static_cast<float>(std::sqrt(a * a + b * b + c * c));
}

void PooledCritic::adam_step(float learning_rate, float max_norm) {
  const float scale = clip_scale(gradient_norm(), max_norm);
  landmark_net_.scaled_adam_step(learning_rate, scale);
  agent_net_.scaled_adam_step(learning_rate, scale);
  head_.scaled_adam_step(learning_rate, scale);
}

void PooledCritic::zero_gradients() {
  landmark_net_.zero_gradients();
  agent_net_.zero_gradients();
  head_.zero_gradients();
}

void PooledCritic::copy_parameters_from(const PooledCritic& other) {
  landmark_net_.copy_parameters_from(other.landmark_net_);
  agent_net_.copy_parameters_from(other.agent_net_);
  head_.copy_parameters_from(other.head_);
}

void PooledCritic::add_gradients_from(const PooledCritic& other) {
  landmark_net_.add_gradients_from(other.landmark_net_);
  agent_net_.add_gradients_from(other.agent_net_);
  head_.add_gradients_from(other.head_);
}

}  // namespace coral::algos::marl
