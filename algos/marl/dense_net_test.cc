// DenseNet: gradients against finite differences for ReLU and tanh, orthogonal initialization,
// Adam's step against its formula, and the policy::Mlp it writes computing the same outputs.

#include "algos/marl/dense_net.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <string>

namespace coral::algos::marl {
namespace {

// L = Σ_batch Σ_out c_o·y_o (a fixed linear read-out of the outputs).
double loss(DenseNet& net, const Eigen::MatrixXf& x, const Eigen::MatrixXf& c) {
  return static_cast<double>((net.forward(x).array() * c.array()).sum());
}

// OpenBLAS's pthread build starts worker threads when it loads; dense_net.cc stops them before
// main, so a process that links the learners runs no thread of its own but the main one (ctest
// runs each test in a process of its own) — also after a product. ThreadSanitizer adds one: its
// background thread, started by the first thread created (OpenBLAS's, at load).
#if defined(__SANITIZE_THREAD__)
constexpr long kRuntimeThreads = 1;
#else
constexpr long kRuntimeThreads = 0;
#endif
TEST(DenseNet, OpenBlasRunsNoThreadOfItsOwn) {
  const auto threads = [] {
    return std::distance(std::filesystem::directory_iterator("/proc/self/task"),
                         std::filesystem::directory_iterator{});
  };
  EXPECT_EQ(threads(), 1 + kRuntimeThreads);
  DenseNet net({64, 256, 64}, policy::Activation::kRelu);
  core::Rng rng(1);
  net.initialize(rng, 1.0f, 1.0f);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Ones(64, 512);
  EXPECT_TRUE(std::isfinite(net.forward(x).sum()));
  EXPECT_EQ(threads(), 1 + kRuntimeThreads);
}

TEST(DenseNet, GradientsMatchFiniteDifferences) {
  for (auto activation : {policy::Activation::kTanh, policy::Activation::kRelu}) {
    DenseNet net({4, 7, 6, 3}, activation);
    core::Rng rng(11);
    net.initialize(rng, 1.3f, 0.7f);
    for (int l = 0; l < 3; ++l)
      for (Eigen::Index k = 0; k < net.bias(l).size(); ++k)
        net.bias(l)[k] = static_cast<float>(rng.uniform(-0.3, 0.3));
    Eigen::MatrixXf x(4, 5), c(3, 5);
    for (Eigen::Index k = 0; k < x.size(); ++k)
      x.data()[k] = static_cast<float>(rng.uniform(-1, 1));
    for (Eigen::Index k = 0; k < c.size(); ++k)
      c.data()[k] = static_cast<float>(rng.uniform(-1, 1));
    net.forward(x);
    net.backward(c);
    const float h = 1e-3f;  // small beside the pre-activations, so no ReLU kink is crossed
    // Moves one parameter both ways and compares the slope with its gradient.
    auto check = [&](float& parameter, float gradient, const std::string& what) {
      const float keep = parameter;
      parameter = keep + h;
      const double up = loss(net, x, c);
      parameter = keep - h;
      const double down = loss(net, x, c);
      parameter = keep;
      EXPECT_NEAR(gradient, (up - down) / (2 * h), 5e-3) << what;
    };
    for (int l = 0; l < 3; ++l) {
      for (Eigen::Index k = 0; k < net.weight(l).size(); k += 3)
        check(net.weight(l).data()[k], net.weight_gradient(l).data()[k],
              "layer " + std::to_string(l) + " weight " + std::to_string(k));
      for (Eigen::Index k = 0; k < net.bias(l).size(); ++k)
        check(net.bias(l)[k], net.bias_gradient(l)[k],
              "layer " + std::to_string(l) + " bias " + std::to_string(k));
    }
  }
}

TEST(DenseNet, OrthogonalInitializationHasTheGain) {
  DenseNet net({10, 6, 10}, policy::Activation::kRelu);
  core::Rng rng(2);
  net.initialize(rng, 2.0f, 0.5f);
  // 6 × 10: orthonormal rows × gain; 10 × 6: orthonormal columns × gain.
  const Eigen::MatrixXf rows = net.weight(0) * net.weight(0).transpose();
  EXPECT_TRUE(rows.isApprox(4.0f * Eigen::MatrixXf::Identity(6, 6), 1e-4f));
  const Eigen::MatrixXf cols = net.weight(1).transpose() * net.weight(1);
  EXPECT_TRUE(cols.isApprox(0.25f * Eigen::MatrixXf::Identity(6, 6), 1e-4f));
  EXPECT_EQ(net.bias(0).squaredNorm(), 0.0f);
}

TEST(DenseNet, AdamStepFollowsTheFormulaAndClipsTheNorm) {
  DenseNet net({1, 1}, policy::Activation::kRelu);
  net.weight(0)(0, 0) = 1.0f;
  Eigen::MatrixXf x(1, 1), g(1, 1);
  x << 2.0f;
  g << 3.0f;  // dL/dy = 3, so dL/dw = 6, dL/db = 3; norm √45
  net.forward(x);
  net.backward(g);
  EXPECT_FLOAT_EQ(net.gradient_norm(), std::sqrt(45.0f));
  net.adam_step(0.1f, 0.0f);
  // First Adam step: m̂ = g, v̂ = g², so each parameter moves by lr·g/(|g| + ε) ≈ lr.
  EXPECT_NEAR(net.weight(0)(0, 0), 1.0f - 0.1f, 1e-5);
  EXPECT_NEAR(net.bias(0)[0], -0.1f, 1e-5);
  EXPECT_EQ(net.gradient_norm(), 0.0f);  // cleared
}

TEST(DenseNet, ThePolicyMlpItWritesComputesTheSameOutputs) {
  DenseNet net({5, 8, 8, 4}, policy::Activation::kRelu);
  core::Rng rng(9);
  net.initialize(rng, std::sqrt(2.0f), 1.0f);
  policy::Mlp mlp = net.to_mlp();
  Eigen::MatrixXf x(5, 3);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = static_cast<float>(rng.uniform(-2, 2));
  const Eigen::MatrixXf y = net.forward(x);
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXd out = mlp.forward(x.col(c).cast<double>());
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(out[k], y(k, c), 1e-5) << c << " " << k;
  }
}

}  // namespace
}  // namespace coral::algos::marl
