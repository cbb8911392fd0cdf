#include "policy/mlp.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "policy/features.h"

// Counts heap allocations while `g_counting` is set (the hot path must make none).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
[[gnu::noinline]] void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC would otherwise see free() called on what a new-expression returned
// (-Wmismatched-new-delete, in the optimized builds with sanitizers).
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace coral::policy {
namespace {

double loss(Mlp& net, const Eigen::VectorXd& x, const Eigen::VectorXd& target) {
  return 0.5 * (net.forward(x) - target).squaredNorm();
}

void check_gradients(Activation hidden, Activation output) {
  core::Rng rng(11);
  Mlp net({5, 4, 3, 2}, hidden, output);
  net.initialize(rng);
  for (int l = 0; l < net.num_layers(); ++l) {
    for (Eigen::Index k = 0; k < net.bias(l).size(); ++k) net.bias(l)[k] = rng.uniform(-0.5, 0.5);
  }
  Eigen::VectorXd x(5), t(2);
  for (int k = 0; k < 5; ++k) x[k] = rng.uniform(-1, 1);
  t << 0.3, -0.7;
  net.forward(x);
  net.backward(net.output() - t);
  const double h = 1e-6;
  for (int l = 0; l < net.num_layers(); ++l) {
    for (Eigen::Index r = 0; r < net.weight(l).rows(); ++r) {
      for (Eigen::Index c = 0; c < net.weight(l).cols(); ++c) {
        const double w = net.weight(l)(r, c);
        net.weight(l)(r, c) = w + h;
        const double up = loss(net, x, t);
        net.weight(l)(r, c) = w - h;
        const double down = loss(net, x, t);
        net.weight(l)(r, c) = w;
        EXPECT_NEAR(net.weight_gradient(l)(r, c), (up - down) / (2 * h), 1e-7)
            << activation_name(hidden) << " layer " << l << " w(" << r << "," << c << ")";
      }
      const double b = net.bias(l)[r];
      net.bias(l)[r] = b + h;
      const double up = loss(net, x, t);
      net.bias(l)[r] = b - h;
      const double down = loss(net, x, t);
      net.bias(l)[r] = b;
      EXPECT_NEAR(net.bias_gradient(l)[r], (up - down) / (2 * h), 1e-7);
    }
  }
}

TEST(Mlp, GradientsEqualFiniteDifferences) {
  check_gradients(Activation::kSigmoid, Activation::kIdentity);
  check_gradients(Activation::kTanh, Activation::kIdentity);
  check_gradients(Activation::kRelu, Activation::kIdentity);
  check_gradients(Activation::kTanh, Activation::kSigmoid);
}

TEST(Mlp, SparseInputPathComputesTheDenseMath) {
  const GridGeometry g;
  const OneHotPlanes planes(g);
  core::Rng rng(5);
  Mlp dense({2700, 40, 40, 4}, Activation::kSigmoid),
      sparse({2700, 40, 40, 4}, Activation::kSigmoid);
  dense.initialize(rng);
  sparse.copy_parameters_from(dense);
  Eigen::VectorXd x(2700), grad(4);
  for (int step = 0; step < 50; ++step) {
    const int state = static_cast<int>(rng.below(900));
    planes.dense(state, {x.data(), 2700});
    const auto active = planes.active(state);
    const Eigen::VectorXd yd = dense.forward(x);
    const Eigen::VectorXd ys = sparse.forward_sparse(active);
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(yd[a], ys[a], 1e-13 * (1 + std::abs(yd[a])));
    grad.setZero();
    grad[step % 4] = yd[step % 4] - 1.0;
    dense.backward(grad);
    sparse.backward(grad);
    for (int l = 0; l < 3; ++l) {
      EXPECT_LE((dense.weight_gradient(l) - sparse.weight_gradient(l)).cwiseAbs().maxCoeff(),
                1e-13);
    }
    dense.sgd_step(0.1);
    sparse.sgd_step(0.1);
  }
  for (int l = 0; l < 3; ++l) {
    EXPECT_LE((dense.weight(l) - sparse.weight(l)).cwiseAbs().maxCoeff(), 1e-12) << "layer " << l;
    EXPECT_LE((dense.bias(l) - sparse.bias(l)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(sparse.weight_gradient(l).cwiseAbs().maxCoeff(), 0.0);  // cleared by the step
  }
}

TEST(Mlp, AdamAndSgdFitASmallRegression) {
  for (bool adam : {false, true}) {
    core::Rng rng(2);
    Mlp net({2, 16, 1}, Activation::kTanh);
    net.initialize(rng);
    Eigen::VectorXd x(2), g(1);
    auto target = [](double a, double b) { return std::sin(2 * a) * b; };
    double first = 0, last = 0;
    for (int epoch = 0; epoch < 300; ++epoch) {
      double total = 0;
      core::Rng data(9);
      for (int n = 0; n < 64; ++n) {
        x << data.uniform(-1, 1), data.uniform(-1, 1);
        const double e = net.forward(x)[0] - target(x[0], x[1]);
        total += 0.5 * e * e;
        g << e;
        net.backward(g);
        if (n % 8 == 7) adam ? net.adam_step(0.01) : net.sgd_step(0.05);
      }
      if (epoch == 0) first = total;
      last = total;
    }
    EXPECT_LT(last, 0.1 * first) << (adam ? "adam" : "sgd");
  }
}

TEST(Mlp, HotPathAllocatesNothing) {
  core::Rng rng(1);
  Mlp net({2700, 40, 40, 4}, Activation::kRelu);
  net.initialize(rng);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2700), g = Eigen::VectorXd::Ones(4);
  const int active[3] = {10, 1000, 2000};
  net.adam_step(1e-3);  // allocates the moments once
  g_allocations = 0;
  g_counting = true;
  for (int n = 0; n < 10; ++n) {
    net.forward_sparse(active);
    net.backward(g);
    net.sgd_step(0.01);
    net.forward(x);
    net.backward(g);
    net.adam_step(1e-3);
    net.forward_sparse(active);
    net.backward(g);
    net.adam_step(1e-3, {}, true);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(Mlp, LazyAdamStepsOnlyTheTouchedColumns) {
  core::Rng rng(8);
  Mlp lazy({6, 3, 2}, Activation::kTanh), dense({6, 3, 2}, Activation::kTanh);
  lazy.initialize(rng);
  dense.copy_parameters_from(lazy);
  const Eigen::MatrixXd before = lazy.weight(0);
  const int active[2] = {1, 4};
  Eigen::VectorXd g(2);
  g << 0.5, -0.25;
  for (Mlp* net : {&lazy, &dense}) {
    net->forward_sparse(active);
    net->backward(g);
  }
  lazy.adam_step(0.01, {}, true);
  dense.adam_step(0.01);
  // The first step is identical where the gradient is non-zero; elsewhere dense Adam takes no
  // step either (zero gradient, zero moments), so the two agree.
  EXPECT_TRUE(lazy.weight(0) == dense.weight(0));
  EXPECT_TRUE(lazy.weight(1) == dense.weight(1));
  EXPECT_EQ(lazy.weight(0).col(0), before.col(0));
  EXPECT_NE(lazy.weight(0).col(1), before.col(1));
}

TEST(Mlp, BadArgumentsAreErrors) {
  EXPECT_THROW(Mlp({3}, Activation::kRelu), core::Error);
  EXPECT_THROW(Mlp({3, 0, 1}, Activation::kRelu), core::Error);
  Mlp net({4, 2}, Activation::kRelu);
  const int unsorted[2] = {3, 1};
  EXPECT_THROW(net.forward_sparse(unsorted), core::Error);
  const int outside[1] = {4};
  EXPECT_THROW(net.forward_sparse(outside), core::Error);
  EXPECT_THROW(net.forward(Eigen::VectorXd::Zero(3)), core::Error);
  EXPECT_THROW(activation_from_name("softplus", "layout.hidden"), core::Error);
}

}  // namespace
}  // namespace coral::policy
