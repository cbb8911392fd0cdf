// PPO's pieces against hand computations and finite differences.

#include "algos/marl/ppo.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "algos/marl/dense_net.h"
#include "core/error.h"
#include "core/rng.h"

namespace coral::algos::marl {
namespace {

TEST(Gae, MatchesTheRecursionByHandAndStopsAtAnEpisodesEnd) {
  // Two streams, three steps; stream 1's episode ends at step 1 (its step 2 starts another).
  const float g = 0.9f, l = 0.8f;
  const std::vector<float> r = {1, 0, 0, 2, 3, 1};                             // [t][s]
  const std::vector<float> v = {0.5f, 1, 0.2f, 0.3f, 0.4f, 0.6f, 0.7f, 0.9f};  // 4 rows
  const std::vector<std::uint8_t> ends = {0, 0, 0, 1, 0, 0};
  std::vector<float> adv(6), ret(6);
  gae(3, 2, r, v, ends, g, l, adv, ret);
  // Stream 0: δ2 = 3 + .9·.7 − .4, δ1 = 0 + .9·.4 − .2, δ0 = 1 + .9·.2 − .5.
  const float d2 = 3 + g * 0.7f - 0.4f, d1 = 0 + g * 0.4f - 0.2f, d0 = 1 + g * 0.2f - 0.5f;
  EXPECT_FLOAT_EQ(adv[4], d2);
  EXPECT_FLOAT_EQ(adv[2], d1 + g * l * d2);
  EXPECT_FLOAT_EQ(adv[0], d0 + g * l * (d1 + g * l * d2));
  // Stream 1: step 1 ends the episode, so δ1 = 2 − .3 and nothing comes back from step 2.
  const float e2 = 1 + g * 0.9f - 0.6f, e1 = 2 - 0.3f, e0 = 0 + g * 0.3f - 1;
  EXPECT_FLOAT_EQ(adv[5], e2);
  EXPECT_FLOAT_EQ(adv[3], e1);
  EXPECT_FLOAT_EQ(adv[1], e0 + g * l * e1);
  for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(ret[k], adv[k] + v[k]);
  EXPECT_THROW(gae(3, 2, r, std::vector<float>(6), ends, g, l, adv, ret), std::exception);
}

TEST(ClippedSurrogate, LossAndGradientByHandAndByFiniteDifferences) {
  const float eps = 0.2f;
  // Inside the clip range the loss is −ρ·A.
  Surrogate s = clipped_surrogate(std::log(1.1f), 0.0f, 2.0f, eps);
  EXPECT_NEAR(s.loss, -2.2f, 1e-6);
  EXPECT_FALSE(s.clipped);
  // A > 0 and ρ above 1 + ε: clipped, no gradient; A < 0 and ρ below 1 − ε likewise.
  s = clipped_surrogate(std::log(1.5f), 0.0f, 2.0f, eps);
  EXPECT_NEAR(s.loss, -2.4f, 1e-6);
  EXPECT_TRUE(s.clipped);
  EXPECT_EQ(s.dloss_dlogp, 0.0f);
  s = clipped_surrogate(std::log(0.5f), 0.0f, -1.0f, eps);
  EXPECT_NEAR(s.loss, 0.8f, 1e-6);
  EXPECT_TRUE(s.clipped);
  // A < 0 and ρ above 1 + ε is not clipped (the pessimistic bound keeps the larger loss).
  s = clipped_surrogate(std::log(1.5f), 0.0f, -1.0f, eps);
  EXPECT_NEAR(s.loss, 1.5f, 1e-6);
  EXPECT_FALSE(s.clipped);
  core::Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const float logp = static_cast<float>(rng.uniform(-2.0, 0.0));
    const float old = logp + static_cast<float>(rng.uniform(-0.5, 0.5));
    const float a = static_cast<float>(rng.uniform(-3.0, 3.0));
    const double h = 1e-3;
    const double fd = (clipped_surrogate(static_cast<float>(logp + h), old, a, eps).loss -
                       clipped_surrogate(static_cast<float>(logp - h), old, a, eps).loss) /
                      (2 * h);
    const Surrogate at = clipped_surrogate(logp, old, a, eps);
    const float ratio = std::exp(logp - old);
    if (std::abs(ratio - (1 + eps)) < 0.01f || std::abs(ratio - (1 - eps)) < 0.01f)
      continue;  // a kink
    EXPECT_NEAR(at.dloss_dlogp, fd, 2e-2 * (1 + std::abs(fd))) << logp << " " << old << " " << a;
  }
}

TEST(Categorical, LogProbabilityEntropyAndTheirGradientsByFiniteDifferences) {
  std::vector<float> z = {0.3f, -1.2f, 2.0f, 0.0f, 0.5f}, p(5), dlogp(5), dh(5);
  const auto terms = categorical(z, 2, p, dlogp, dh);
  double total = 0;
  for (float x : z) total += std::exp(static_cast<double>(x));
  EXPECT_NEAR(terms.logp, 2.0 - std::log(total), 1e-6);
  double h_sum = 0, p_sum = 0;
  for (float x : z) {
    const double q = std::exp(static_cast<double>(x)) / total;
    h_sum -= q * std::log(q);
    p_sum += q;
  }
  EXPECT_NEAR(terms.entropy, h_sum, 1e-6);
  float sum = 0;
  for (float q : p) sum += q;
  EXPECT_NEAR(sum, 1.0f, 1e-6);
  for (std::size_t k = 0; k < z.size(); ++k) {
    auto up = z, down = z;
    up[k] += 1e-3f;
    down[k] -= 1e-3f;
    std::vector<float> scratch(5);
    const auto a = categorical(up, 2, scratch, {}, {}), b = categorical(down, 2, scratch, {}, {});
    EXPECT_NEAR(dlogp[k], (a.logp - b.logp) / 2e-3, 2e-3) << k;
    EXPECT_NEAR(dh[k], (a.entropy - b.entropy) / 2e-3, 2e-3) << k;
  }
}

TEST(ValueLoss, HuberAndClippingByHandAndByFiniteDifferences) {
  EXPECT_FLOAT_EQ(huber(3.0f, 10.0f).loss, 4.5f);
  EXPECT_FLOAT_EQ(huber(-12.0f, 10.0f).loss, 10.0f * (12.0f - 5.0f));
  EXPECT_FLOAT_EQ(huber(-12.0f, 10.0f).derivative, -10.0f);
  // The value moved beyond the clip from the old one, away from the target: the clipped error
  // is smaller, so the plain one counts, with its gradient.
  Huber v = clipped_value_loss(2.0f, 1.0f, 0.0f, 0.2f, 10.0f);
  EXPECT_FLOAT_EQ(v.loss, 2.0f);
  EXPECT_FLOAT_EQ(v.derivative, 2.0f);
  // Moved beyond the clip towards the target, overshooting it: the clipped error is the larger
  // and constant in the value, so no gradient.
  v = clipped_value_loss(-0.5f, 1.0f, 0.0f, 0.2f, 10.0f);
  EXPECT_FLOAT_EQ(v.loss, 0.5f * 0.8f * 0.8f);
  EXPECT_EQ(v.derivative, 0.0f);
  core::Rng rng(4);
  for (int k = 0; k < 200; ++k) {
    const float value = static_cast<float>(rng.uniform(-3, 3)),
                old = static_cast<float>(rng.uniform(-3, 3));
    const float target = static_cast<float>(rng.uniform(-15, 15));
    if (std::abs(std::abs(value - old) - 0.2f) < 0.01f) continue;  // at the clip's edge
    const float h = 1e-3f;
    const double fd = (clipped_value_loss(value + h, old, target, 0.2f, 10.0f).loss -
                       clipped_value_loss(value - h, old, target, 0.2f, 10.0f).loss) /
                      (2.0 * h);
    EXPECT_NEAR(clipped_value_loss(value, old, target, 0.2f, 10.0f).derivative, fd,
                2e-2 * (1 + std::abs(fd)));
  }
}

TEST(ActorLogitGradient, TheSurrogateAndEntropyLossByFiniteDifferences) {
  // scale·(L_clip(log π_a(z)) − c·H(z)) as a function of the logits, differentiated numerically;
  // a ratio inside the clip range and one beyond it, each with a positive and a negative
  // advantage (beyond it with A > 0 the surrogate's part is 0; with A < 0 it is not).
  const std::vector<float> z = {0.3f, -1.2f, 2.0f, 0.0f, 0.5f};
  std::vector<float> p(5), dlogp(5), dh(5), grad(5);
  const float c = 0.01f, scale = 0.25f, clip = 0.2f;
  auto loss = [&](const std::vector<float>& at, float old_logp, float advantage) {
    std::vector<float> scratch(5);
    const auto t = categorical(at, 2, scratch, {}, {});
    return static_cast<double>(scale) *
           (clipped_surrogate(t.logp, old_logp, advantage, clip).loss - c * t.entropy);
  };
  const float logp = categorical(z, 2, p, {}, {}).logp;
  for (const float old : {logp + 0.05f, logp - 1.0f}) {
    for (const float advantage : {1.5f, -0.7f}) {
      actor_logit_gradient(z, 2, old, advantage, clip, c, scale, p, dlogp, dh, grad.data());
      for (std::size_t k = 0; k < z.size(); ++k) {
        auto up = z, down = z;
        up[k] += 1e-3f;
        down[k] -= 1e-3f;
        EXPECT_NEAR(grad[k], (loss(up, old, advantage) - loss(down, old, advantage)) / 2e-3, 1e-3)
            << k << " " << old << " " << advantage;
      }
    }
  }
  // Beyond the clip with a positive advantage only the entropy's gradient is left.
  actor_logit_gradient(z, 2, logp - 1.0f, 1.5f, clip, c, scale, p, dlogp, dh, grad.data());
  for (std::size_t k = 0; k < z.size(); ++k) EXPECT_FLOAT_EQ(grad[k], -c * dh[k] * scale);
}

TEST(SampleAction, DrawsEachActionAtItsProbabilityAndNeverAnImpossibleOne) {
  const std::vector<float> p = {0.1f, 0.0f, 0.6f, 0.3f};
  core::Rng rng(7);
  std::vector<int> count(4, 0);
  const int draws = 200000;
  for (int d = 0; d < draws; ++d) ++count[static_cast<std::size_t>(sample_action(p, rng))];
  EXPECT_EQ(count[1], 0);
  for (std::size_t a : {0u, 2u, 3u})  // 5 standard deviations of a binomial at 200 000 draws
    EXPECT_NEAR(count[a] / double(draws), p[a], 5 * std::sqrt(p[a] * (1 - p[a]) / draws)) << a;
  // Round-off that leaves the sum short of the draw falls to the last action.
  core::Rng again(7);
  EXPECT_EQ(sample_action(std::vector<float>{0.0f, 0.0f}, again), 1);
}

TEST(SampleStep, OneStreamPerEnvironmentAndTheLogProbabilitiesOfTheDraws) {
  // 2 environments of 3 agents, 4 actions: the draws of environment e come from rngs[e] in
  // agent order, whatever the other environment does.
  const int actions = 4, team = 3, samples = 6;
  std::vector<float> logits(static_cast<std::size_t>(actions * samples));
  for (std::size_t i = 0; i < logits.size(); ++i) logits[i] = std::sin(0.7f * i);
  auto draw = [&](const std::vector<float>& z, std::vector<int>& chosen, std::vector<float>& logp,
                  double& entropy) {
    std::vector<core::Rng> rngs = {core::Rng(1), core::Rng(2)};
    std::vector<float> probs(4);
    sample_step(z.data(), actions, samples, team, rngs, probs, chosen, logp, entropy);
  };
  std::vector<int> chosen(6);
  std::vector<float> logp(6);
  double entropy = 0.5;  // the step's entropies are added to it
  draw(logits, chosen, logp, entropy);
  std::vector<core::Rng> replay = {core::Rng(1), core::Rng(2)};
  double expected_entropy = 0;
  for (int k = 0; k < samples; ++k) {
    const std::span<const float> z(logits.data() + k * actions, 4);
    std::vector<float> q(4);
    const auto t = categorical(z, chosen[static_cast<std::size_t>(k)], q, {}, {});
    EXPECT_FLOAT_EQ(logp[static_cast<std::size_t>(k)], t.logp) << k;
    expected_entropy += t.entropy;
    EXPECT_EQ(chosen[static_cast<std::size_t>(k)],
              sample_action(q, replay[static_cast<std::size_t>(k / team)]))
        << k;
  }
  EXPECT_NEAR(entropy, 0.5 + expected_entropy, 1e-9);
  // Environment 1's logits changed: environment 0's draws stay as they were, 1's change.
  std::vector<float> other = logits;
  for (std::size_t i = static_cast<std::size_t>(team * actions); i < other.size(); ++i)
    other[i] = 4.0f * std::cos(1.3f * static_cast<float>(i));
  std::vector<int> chosen_other(6);
  double unused = 0;
  draw(other, chosen_other, logp, unused);
  for (int k = 0; k < team; ++k)
    EXPECT_EQ(chosen_other[static_cast<std::size_t>(k)], chosen[static_cast<std::size_t>(k)]) << k;
  EXPECT_NE(std::vector<int>(chosen_other.begin() + team, chosen_other.end()),
            std::vector<int>(chosen.begin() + team, chosen.end()));
  // Sizes that do not fit are named.
  std::vector<core::Rng> rngs = {core::Rng(1), core::Rng(2)}, one_rng = {core::Rng(1)};
  std::vector<float> probs(4);
  std::vector<int> short_chosen(5);
  EXPECT_THROW(
      sample_step(logits.data(), actions, samples, team, rngs, probs, short_chosen, logp, unused),
      core::Error);
  EXPECT_THROW(
      sample_step(logits.data(), actions, samples, team, one_rng, probs, chosen, logp, unused),
      core::Error);
}

TEST(HiddenLayerSizes, InputsHiddenLayersOutputs) {
  EXPECT_EQ(hidden_layer_sizes(4, 8, 2, 3), (std::vector<int>{4, 8, 8, 3}));
  EXPECT_EQ(hidden_layer_sizes(4, 8, 0, 3), (std::vector<int>{4, 3}));
}

TEST(NormalizeAdvantages, MeanZeroAndUnitDeviation) {
  std::vector<float> a = {1, 2, 3, 4, 10};
  normalize_advantages(a);
  const double mean = std::accumulate(a.begin(), a.end(), 0.0) / 5;
  double square = 0;
  for (float x : a) square += x * x;
  EXPECT_NEAR(mean, 0, 1e-6);
  EXPECT_NEAR(std::sqrt(square / 5), 1, 1e-4);
  // By hand: mean 4, deviation √10.
  EXPECT_NEAR(a[4], 6 / (std::sqrt(10.0) + 1e-5), 1e-6);
}

TEST(ShuffleOrder, APermutationTheSameForTheSameStream) {
  std::vector<int> a(100), b(100);
  std::iota(a.begin(), a.end(), 0);
  std::iota(b.begin(), b.end(), 0);
  core::Rng r1(5), r2(5);
  shuffle_order(a, r1);
  shuffle_order(b, r2);
  EXPECT_EQ(a, b);
  // Pinned: the order the trainers' recorded runs were made with (Fisher–Yates from the end,
  // core::Rng::below); a change here changes every run.
  core::Rng r3(5);
  std::vector<int> expected(100);
  std::iota(expected.begin(), expected.end(), 0);
  for (std::size_t k = 99; k > 0; --k) std::swap(expected[k], expected[r3.below(k + 1)]);
  EXPECT_EQ(a, expected);
  EXPECT_NE(a[0] + 100 * a[1], 0 + 100 * 1);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  std::vector<int> empty;
  shuffle_order(empty, r1);  // nothing to do, and no underflow
  EXPECT_TRUE(empty.empty());
}

TEST(ValueNorm, DebiasedRunningMomentsByHand) {
  ValueNorm norm(0.9);
  norm.update(std::vector<float>{1, 3});  // batch mean 2, mean square 5
  norm.update(std::vector<float>{4, 4});  // 4, 16
  const double mean = 0.9 * (0.1 * 2) + 0.1 * 4, square = 0.9 * (0.1 * 5) + 0.1 * 16;
  const double debias = 0.9 * 0.1 + 0.1;
  EXPECT_NEAR(norm.mean(), mean / debias, 1e-12);
  EXPECT_NEAR(norm.variance(), square / debias - (mean / debias) * (mean / debias), 1e-12);
  EXPECT_NEAR(norm.denormalize(norm.normalize(7.5f)), 7.5f, 1e-5);
  ValueNorm flat;
  flat.update(std::vector<float>{5, 5});
  EXPECT_NEAR(flat.variance(), 1e-2, 1e-9);  // floored
  EXPECT_NEAR(flat.normalize(5.0f), 0.0f, 1e-3);
}

}  // namespace
}  // namespace coral::algos::marl
