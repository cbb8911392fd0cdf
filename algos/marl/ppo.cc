#include "algos/marl/ppo.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace coral::algos::marl {

void PpoSettings::add_to(core::Json& out) const {
  out.update({{"actor_lr", actor_lr},
              {"critic_lr", critic_lr},
              {"clip", clip},
              {"value_clip", value_clip},
              {"entropy", entropy},
              {"gamma", gamma},
              {"lambda", lambda},
              {"huber_delta", huber_delta},
              {"max_grad_norm", max_grad_norm},
              {"hidden", hidden},
              {"layers", layers},
              {"activation", "relu"}});
}

void gae(int steps, int streams, std::span<const float> rewards, std::span<const float> values,
         std::span<const std::uint8_t> ends, float gamma, float lambda, std::span<float> advantages,
         std::span<float> returns) {
  const auto t_count = static_cast<std::size_t>(steps), s_count = static_cast<std::size_t>(streams);
  const std::size_t n = t_count * s_count;
  if (rewards.size() != n || ends.size() != n || advantages.size() != n || returns.size() != n ||
      values.size() != n + s_count)
    throw core::Error("gae: arrays of steps × streams (values: steps + 1 rows) expected");
  for (std::size_t s = 0; s < s_count; ++s) {
    float next_advantage = 0.0f;
    for (std::size_t t = t_count; t-- > 0;) {
      const std::size_t k = t * s_count + s;
      const float carry = ends[k] ? 0.0f : 1.0f;
      const float delta = rewards[k] + gamma * carry * values[k + s_count] - values[k];
      next_advantage = delta + gamma * lambda * carry * next_advantage;
      advantages[k] = next_advantage;
      returns[k] = next_advantage + values[k];
    }
  }
}

Surrogate clipped_surrogate(float logp, float old_logp, float advantage, float clip) {
  const float ratio = std::exp(logp - old_logp);
  const float unclipped = ratio * advantage;
  const float clipped = std::clamp(ratio, 1.0f - clip, 1.0f + clip) * advantage;
  Surrogate s;
  if (clipped < unclipped) {
    s.loss = -clipped;
    s.clipped = true;  // constant in log π: no gradient
  } else {
    s.loss = -unclipped;
    s.dloss_dlogp = -unclipped;  // ∂(−ρ·A)/∂log π = −ρ·A
  }
  return s;
}

CategoricalTerms categorical(std::span<const float> logits, int action,
                             std::span<float> probabilities, std::span<float> dlogp,
                             std::span<float> dentropy) {
  const std::size_t k = logits.size();
  float top = logits[0];
  for (float z : logits) top = std::max(top, z);
  float total = 0.0f;
  for (std::size_t i = 0; i < k; ++i) total += std::exp(logits[i] - top);
  const float log_total = std::log(total) + top;
  CategoricalTerms terms;
  for (std::size_t i = 0; i < k; ++i) {
    const float logp = logits[i] - log_total;
    probabilities[i] = std::exp(logp);
    terms.entropy -= probabilities[i] * logp;
  }
  terms.logp = logits[static_cast<std::size_t>(action)] - log_total;
  terms.log_normalizer = log_total;
  if (!dlogp.empty())
    for (std::size_t i = 0; i < k; ++i)
      dlogp[i] = (static_cast<int>(i) == action ? 1.0f : 0.0f) - probabilities[i];
  if (!dentropy.empty())
    for (std::size_t i = 0; i < k; ++i)
      dentropy[i] = -probabilities[i] * ((logits[i] - log_total) + terms.entropy);
  return terms;
}

int sample_action(std::span<const float> probabilities, core::Rng& rng) {
  float draw = static_cast<float>(rng.uniform());
  const int actions = static_cast<int>(probabilities.size());
  for (int c = 0; c < actions; ++c) {
    draw -= probabilities[static_cast<std::size_t>(c)];
    if (draw < 0) return c;
  }
  return actions - 1;
}

void sample_step(const float* logits, int actions, int samples, int team, std::span<core::Rng> rngs,
                 std::span<float> probabilities, std::span<int> chosen, std::span<float> logp,
                 double& entropy) {
  const auto n = static_cast<std::size_t>(samples), a_count = static_cast<std::size_t>(actions);
  auto fits = [](std::size_t have, std::size_t need, const char* what) {
    if (have < need)
      throw core::Error("sample_step: " + std::string(what) + " holds " + std::to_string(have) +
                        ", the step needs " + std::to_string(need));
  };
  core::require(actions >= 1 && samples >= 0 && team >= 1,
                "sample_step: at least one action and one agent per environment");
  fits(probabilities.size(), a_count, "probabilities");
  fits(chosen.size(), n, "chosen");
  fits(logp.size(), n, "logp");
  fits(rngs.size(), (n + static_cast<std::size_t>(team) - 1) / static_cast<std::size_t>(team),
       "rngs (one per environment)");
  const std::span<float> p = probabilities.first(a_count);
  for (std::size_t k = 0; k < n; ++k) {
    const std::span<const float> z(logits + k * a_count, a_count);
    const auto terms = categorical(z, 0, p, {}, {});
    const int a = sample_action(p, rngs[k / static_cast<std::size_t>(team)]);
    chosen[k] = a;
    logp[k] = z[static_cast<std::size_t>(a)] - terms.log_normalizer;
    entropy += terms.entropy;
  }
}

void actor_logit_gradient(std::span<const float> logits, int action, float old_logp,
                          float advantage, float clip, float entropy_coefficient, float scale,
                          std::span<float> probabilities, std::span<float> dlogp,
                          std::span<float> dentropy, float* gradient) {
  const std::size_t k = logits.size();
  if (probabilities.size() != k || dlogp.size() != k || dentropy.size() != k)
    throw core::Error("actor_logit_gradient: probabilities, dlogp and dentropy must each hold " +
                      std::to_string(k) + " numbers (one per logit), not " +
                      std::to_string(probabilities.size()) + ", " + std::to_string(dlogp.size()) +
                      " and " + std::to_string(dentropy.size()));
  const auto terms = categorical(logits, action, probabilities, dlogp, dentropy);
  const Surrogate s = clipped_surrogate(terms.logp, old_logp, advantage, clip);
  for (std::size_t a = 0; a < k; ++a)
    gradient[a] = (s.dloss_dlogp * dlogp[a] - entropy_coefficient * dentropy[a]) * scale;
}

void normalize_advantages(std::span<float> advantages) {
  const auto total = static_cast<double>(advantages.size());
  double mean = 0, square = 0;
  for (float a : advantages) mean += a;
  mean /= total;
  for (float a : advantages) square += (a - mean) * (a - mean);
  const float deviation = static_cast<float>(std::sqrt(square / total));
  for (float& a : advantages) a = static_cast<float>((a - mean) / (deviation + 1e-5f));
}

void shuffle_order(std::span<int> order, core::Rng& rng) {
  if (order.size() < 2) return;
  for (std::size_t k = order.size() - 1; k > 0; --k)
    std::swap(order[k], order[rng.below(static_cast<std::uint64_t>(k) + 1)]);
}

Huber huber(float error, float delta) {
  const float a = std::abs(error);
  if (a <= delta) return {0.5f * error * error, error};
  return {delta * (a - 0.5f * delta), error > 0 ? delta : -delta};
}

Huber clipped_value_loss(float value, float old_value, float target, float clip, float delta) {
  const Huber plain = huber(target - value, delta);
  Huber out{plain.loss, -plain.derivative};  // ∂/∂value of h(target − value)
  if (clip > 0) {
    const float clipped_value = old_value + std::clamp(value - old_value, -clip, clip);
    const Huber c = huber(target - clipped_value, delta);
    if (c.loss > plain.loss) {
      const bool inside = std::abs(value - old_value) < clip;
      out = {c.loss, inside ? -c.derivative : 0.0f};
    }
  }
  return out;
}

void ValueNorm::update(std::span<const float> targets) {
  if (targets.empty()) return;
  double sum = 0, sum_square = 0;
  for (float x : targets) {
    sum += x;
    sum_square += static_cast<double>(x) * x;
  }
  const double n = static_cast<double>(targets.size());
  mean_ = beta_ * mean_ + (1 - beta_) * (sum / n);
  mean_square_ = beta_ * mean_square_ + (1 - beta_) * (sum_square / n);
  debias_ = beta_ * debias_ + (1 - beta_);
}

double ValueNorm::mean() const { return mean_ / std::max(debias_, 1e-5); }

double ValueNorm::variance() const {
  const double m = mean();
  return std::max(mean_square_ / std::max(debias_, 1e-5) - m * m, 1e-2);
}

float ValueNorm::normalize(float x) const {
  return static_cast<float>((x - mean()) / std::sqrt(variance()));
}

float ValueNorm::denormalize(float y) const {
  return static_cast<float>(y * std::sqrt(variance()) + mean());
}

}  // namespace coral::algos::marl
