#include "envs/mpe/simple_crypto.h"
#include "envs/mpe/exact_fp.h"

#include <string>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

constexpr int kGoal = 0, kKey = 1;  // the memory's integers

// Landmark j's colour component k: MPE2's np.zeros(dim_c) with color[j] += 1.
double color(int j, int k) { return k == j ? 1.0 : 0.0; }

// MPE2's (c == np.zeros(dim_c)).all(): −0.0 counts as zero too.
bool silent_state(const double* c) {
  for (int k = 0; k < CryptoScenario::kDimC; ++k)
    if (c[k] != 0.0) return false;
  return true;
}

// np.sum(np.square(c − e_g)): numpy adds the four squares left to right.
double squared_error(const double* c, int goal) {
  double sum = 0;
  for (int k = 0; k < CryptoScenario::kDimC; ++k) {
    const double d = c[k] - color(goal, k);
    sum = k == 0 ? d * d : sum + d * d;
  }
  return sum;
}

}  // namespace

CryptoScenario::CryptoScenario(CryptoConfig config) : config_(config) {
  core::require(config_.max_cycles >= 1, "simple_crypto: max_cycles must be at least 1");
  world_.agents = 3;
  world_.dim_c = kDimC;
  world_.memory_ints = 2;
  EntitySpec agent;
  agent.size = 0.05;
  agent.movable = false;
  agent.collide = false;
  agent.silent = false;
  EntitySpec landmark;
  landmark.size = 0.05;
  world_.entities = {agent, agent, agent, landmark, landmark};
}

std::shared_ptr<const CryptoScenario> simple_crypto(CryptoConfig config) {
  return std::make_shared<const CryptoScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_crypto(Options& options) {
  const auto common = options.common();
  return simple_crypto({common.max_cycles, common.continuous_actions});
}

std::string CryptoScenario::agent_name(int i) const {
  return i == kEve ? "eve_0" : i == kBob ? "bob_0" : "alice_0";
}

std::vector<MemoryField> CryptoScenario::memory() const {
  return {{"goal", true, kGoal, 1}, {"key", true, kKey, 1}};
}

void CryptoScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  worlds.ints(e)[kGoal] = static_cast<int>(rng.below(kLandmarks));
  worlds.ints(e)[kKey] = static_cast<int>(rng.below(kLandmarks));
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks (never used)
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void CryptoScenario::prepare(Worlds& worlds, int e) const {
  for (const int field : {kGoal, kKey}) {
    const int j = worlds.ints(e)[field];
    if (j < 0 || j >= kLandmarks)
      throw core::Error(std::string("simple_crypto: memory.") + (field == kGoal ? "goal" : "key") +
                        " is " + std::to_string(j) + ", not a landmark's index (0 or 1)");
  }
}

void CryptoScenario::observe(const Worlds& worlds, int e, float* out) const {
  const int goal = worlds.ints(e)[kGoal], key = worlds.ints(e)[kKey];
  const double* said = worlds.comm(e, kAlice);
  float* o = out + observation_offset(kEve);  // alice's communication
  for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(said[k]);
  o = out + observation_offset(kBob);  // the key, alice's communication
  for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(color(key, k));
  for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(said[k]);
  o = out + observation_offset(kAlice);  // the goal, the key
  for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(color(goal, k));
  for (int k = 0; k < kDimC; ++k) *o++ = static_cast<float>(color(key, k));
}

void CryptoScenario::reward(const Worlds& worlds, int e, double* out) const {
  const int goal = worlds.ints(e)[kGoal];
  const double* eve = worlds.comm(e, kEve);
  const double* bob = worlds.comm(e, kBob);
  // MPE2 starts each reward from the integer 0 (so a zero term is +0.0) and leaves out a
  // listener whose state is all zeros.
  const bool eve_spoke = !silent_state(eve), bob_spoke = !silent_state(bob);
  const double eve_error = eve_spoke ? squared_error(eve, goal) : 0.0;
  const double bob_error = bob_spoke ? squared_error(bob, goal) : 0.0;
  out[kEve] = eve_spoke ? 0.0 - eve_error : 0.0;
  const double adversary = eve_spoke ? 0.0 + eve_error : 0.0;
  const double good = bob_spoke ? 0.0 - bob_error : 0.0;
  out[kBob] = out[kAlice] = adversary + good;
}

Colour CryptoScenario::colour(const Worlds& worlds, int e, int m) const {
  // Landmark j is the one-hot e_j of dim_c, drawn by its first three numbers; bob wears the
  // goal's, eve red, alice grey.
  const auto landmark = [](int j) {
    return Colour{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0};
  };
  if (m >= agents()) return landmark(m - agents());
  if (m == 0) return {0.75, 0.25, 0.25};
  if (m == 1) return landmark(worlds.ints(e)[kGoal]);
  return {0.25, 0.25, 0.25};
}

}  // namespace coral::envs::mpe
