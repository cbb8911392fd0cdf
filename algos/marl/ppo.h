#pragma once
/// \file
/// The pieces of PPO (Schulman et al. 2017, "Proximal Policy Optimization Algorithms") as MAPPO
/// and IPPO use them (Yu et al. 2022, "The Surprising Effectiveness of PPO in Cooperative
/// Multi-Agent Games"):
///  - generalized advantage estimation, GAE(λ) (Schulman et al. 2016);
///  - the clipped surrogate objective and its derivative with respect to the log-probability;
///  - a categorical policy's log-probability and entropy with their gradients in the logits;
///  - the clipped Huber value loss on normalized targets and value normalization (MAPPO's
///    ValueNorm: debiased running mean and mean square with β = 0.99999).
/// Each is a small function on spans, checked against hand computations and finite differences
/// (ppo_test); the trainer (mappo.h) puts them together.

#include <cstdint>
#include <span>

#include "core/json.h"
#include "core/rng.h"

namespace coral::algos::marl {

/// The settings every PPO trainer of the family shares, at the MAPPO paper's MPE values (mappo.h
/// names their sources): learning rates, the surrogate's and the value's clip, the entropy bonus,
/// γ, λ, the Huber threshold, the gradient-norm clip and the networks' hidden layers (ReLU).
struct PpoSettings {
  float actor_lr = 7e-4f;
  float critic_lr = 7e-4f;
  float clip = 0.2f;
  float value_clip = 0.2f;
  float entropy = 0.01f;
  float gamma = 0.99f;
  float lambda = 0.95f;
  float huber_delta = 10.0f;
  float max_grad_norm = 10.0f;
  int hidden = 64;
  int layers = 2;
  /// The settings as a configuration's JSON entries, added to `out`.
  void add_to(core::Json& out) const;
};

/// GAE over `steps` steps of `streams` parallel streams, every array laid out [t][stream]:
///   δ_t = r_t + γ·m_t·V_{t+1} − V_t,   A_t = δ_t + γ·λ·m_t·A_{t+1},   R_t = A_t + V_t,
/// with m_t = 0 where step t ended its stream's episode (nothing is carried across an end) and
/// 1 otherwise. `values` has steps + 1 rows, the last the value after the rollout's last step.
void gae(int steps, int streams, std::span<const float> rewards, std::span<const float> values,
         std::span<const std::uint8_t> ends, float gamma, float lambda, std::span<float> advantages,
         std::span<float> returns);

/// The clipped surrogate for one sample, as a loss to minimize:
///   L = −min(ρ·A, clip(ρ, 1 − ε, 1 + ε)·A),   ρ = exp(log π − log π_old).
struct Surrogate {
  float loss = 0;
  float dloss_dlogp = 0;  ///< ∂L/∂log π: −ρ·A where the unclipped term is the one taken, else 0
  bool clipped = false;  ///< the clipped term was the smaller (the gradient is 0)
};
Surrogate clipped_surrogate(float logp, float old_logp, float advantage, float clip);

/// A categorical distribution over logits z: log-probability of `action`, entropy, and their
/// gradients in z (∂log p_a/∂z_k = [k = a] − p_k; ∂H/∂z_k = −p_k·(log p_k + H)), written into
/// `dlogp` and `dentropy` (sizes of z; may be empty). `probabilities` (size of z) is written too.
struct CategoricalTerms {
  float logp = 0;
  float entropy = 0;
  float log_normalizer = 0;  ///< log Σ exp z: log p_a = z_a − it for every action a
};
CategoricalTerms categorical(std::span<const float> logits, int action,
                             std::span<float> probabilities, std::span<float> dlogp,
                             std::span<float> dentropy);

/// An action drawn from `probabilities` with one uniform number (the inverse of the cumulative
/// distribution; the last action takes what round-off leaves).
int sample_action(std::span<const float> probabilities, core::Rng& rng);

/// One rollout step's actions for `samples` samples whose logits are the columns of a column-major
/// actions × samples array: sample k is drawn (sample_action) with rngs[k / team], one stream per
/// environment of `team` agents. Writes each action into `chosen` and its log-probability into
/// `logp` (both of at least `samples`), and adds the entropies, one after the other, to
/// `entropy`. `probabilities` is scratch of at least `actions`. Throws core::Error naming the
/// span that is too small (or too few streams for the environments).
void sample_step(const float* logits, int actions, int samples, int team, std::span<core::Rng> rngs,
                 std::span<float> probabilities, std::span<int> chosen, std::span<float> logp,
                 double& entropy);

/// The actor's gradient in the logits z for one sample of a minibatch: ∂/∂z of
/// scale·(L_clip − c_H·H), with L_clip the clipped surrogate of the sample's action and H the
/// entropy (MAPPO's actor loss; scale = 1/minibatch size). Written into `gradient` (size of z);
/// `probabilities`, `dlogp` and `dentropy` are the caller's scratch, each the size of z (checked:
/// core::Error otherwise).
void actor_logit_gradient(std::span<const float> logits, int action, float old_logp,
                          float advantage, float clip, float entropy_coefficient, float scale,
                          std::span<float> probabilities, std::span<float> dlogp,
                          std::span<float> dentropy, float* gradient);

/// Advantages normalized in place over the whole rollout: mean 0, divided by (standard deviation
/// + 1e-5), as MAPPO's trainer does.
void normalize_advantages(std::span<float> advantages);

/// A Fisher–Yates shuffle of `order` with `rng`: an epoch's minibatch order.
void shuffle_order(std::span<int> order, core::Rng& rng);

/// Huber loss with threshold δ and its derivative in the error e: e²/2 inside |e| ≤ δ, else
/// δ·(|e| − δ/2).
struct Huber {
  float loss = 0;
  float derivative = 0;
};
Huber huber(float error, float delta);

/// MAPPO's value loss for one sample: the target and value normalized, the value clipped to
/// within `clip` of the old one, the larger of the two Huber losses taken (PPO's value clipping;
/// clip ≤ 0 turns it off). Returns the loss and ∂loss/∂value.
Huber clipped_value_loss(float value, float old_value, float target, float clip, float delta);

/// Running normalization of value targets (MAPPO's ValueNorm): debiased exponential averages of
/// the mean and the mean square with weight β per batch; the variance is floored at 1e-2.
class ValueNorm {
 public:
  explicit ValueNorm(double beta = 0.99999) : beta_(beta) {}
  /// Folds in a batch of targets.
  void update(std::span<const float> targets);
  double mean() const;
  double variance() const;
  float normalize(float x) const;
  float denormalize(float y) const;

 private:
  double beta_;
  double mean_ = 0, mean_square_ = 0, debias_ = 0;
};

}  // namespace coral::algos::marl
