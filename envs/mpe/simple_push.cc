#include "envs/mpe/simple_push.h"
#include "envs/mpe/exact_fp.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "envs/mpe/options.h"

namespace coral::envs::mpe {

namespace {

// |a − b| as MPE2's np.sqrt(np.sum(np.square(a − b))) computes it for 2-vectors.
double distance(double ax, double ay, double bx, double by) {
  const double dx = ax - bx, dy = ay - by;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

PushScenario::PushScenario(PushConfig config) : config_(config) {
  core::require(config_.max_cycles >= 1, "simple_push: max_cycles must be at least 1");
  world_.agents = 2;
  world_.dim_c = 2;
  world_.memory_ints = 1;
  EntitySpec agent;
  agent.size = 0.05;
  agent.movable = true;
  agent.collide = true;
  agent.silent = true;
  EntitySpec landmark;
  landmark.size = 0.05;
  world_.entities = {agent, agent, landmark, landmark};
  for (int j = 0; j < kLandmarks; ++j) {
    for (int k = 0; k < 3; ++k) landmark_color_[j][k] = 0.1;
    landmark_color_[j][j + 1] = landmark_color_[j][j + 1] + 0.8;
  }
}

std::shared_ptr<const PushScenario> simple_push(PushConfig config) {
  return std::make_shared<const PushScenario>(config);
}

std::shared_ptr<const Scenario> make_simple_push(Options& options) {
  const auto common = options.common();
  return simple_push({common.max_cycles, common.continuous_actions});
}

std::vector<MemoryField> PushScenario::memory() const { return {{"goal", true, 0, 1}}; }

void PushScenario::reset(Worlds& worlds, int e, core::Rng& rng) const {
  worlds.ints(e)[0] = static_cast<int>(rng.below(kLandmarks));
  for (int m = 0; m < worlds.entities(); ++m) {  // agents, then landmarks
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    worlds.set_position(e, m, {x, y});
  }
}

void PushScenario::prepare(Worlds& worlds, int e) const {
  const int goal = worlds.ints(e)[0];
  if (goal < 0 || goal >= kLandmarks)
    throw core::Error("simple_push: memory.goal is " + std::to_string(goal) +
                      ", not a landmark's index (0 or 1)");
}

void PushScenario::observe(const Worlds& worlds, int e, float* out) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const double* vx = worlds.vxs(e);
  const double* vy = worlds.vys(e);
  const int goal = worlds.ints(e)[0];
  const int g = 2 + goal;  // the goal's entity
  // The adversary: velocity, landmarks, the good agent.
  float* o = out + observation_offset(kAdversary);
  double x = px[kAdversary], y = py[kAdversary];
  *o++ = static_cast<float>(vx[kAdversary]);
  *o++ = static_cast<float>(vy[kAdversary]);
  for (int j = 2; j < 2 + kLandmarks; ++j) {
    *o++ = static_cast<float>(px[j] - x);
    *o++ = static_cast<float>(py[j] - y);
  }
  *o++ = static_cast<float>(px[kGood] - x);
  *o++ = static_cast<float>(py[kGood] - y);
  // The good agent: velocity, goal, own colour, landmarks, their colours, the adversary.
  o = out + observation_offset(kGood);
  x = px[kGood];
  y = py[kGood];
  *o++ = static_cast<float>(vx[kGood]);
  *o++ = static_cast<float>(vy[kGood]);
  *o++ = static_cast<float>(px[g] - x);
  *o++ = static_cast<float>(py[g] - y);
  double color[3] = {0.25, 0.25, 0.25};
  color[goal + 1] = color[goal + 1] + 0.5;
  for (const double c : color) *o++ = static_cast<float>(c);
  for (int j = 2; j < 2 + kLandmarks; ++j) {
    *o++ = static_cast<float>(px[j] - x);
    *o++ = static_cast<float>(py[j] - y);
  }
  for (const auto& c : landmark_color_)
    for (const double v : c) *o++ = static_cast<float>(v);
  *o++ = static_cast<float>(px[kAdversary] - x);
  *o++ = static_cast<float>(py[kAdversary] - y);
}

void PushScenario::reward(const Worlds& worlds, int e, double* out) const {
  const double* px = worlds.xs(e);
  const double* py = worlds.ys(e);
  const int g = 2 + worlds.ints(e)[0];
  // MPE2: min over the good agents (one) of |p_a − g|, and |g − p_adv| (the same number as
  // |p_adv − g|: each square is of a negated difference).
  const double good = distance(px[kGood], py[kGood], px[g], py[g]);
  const double adversary = distance(px[g], py[g], px[kAdversary], py[kAdversary]);
  out[kAdversary] = good - adversary;
  out[kGood] = -good;
}

Colour PushScenario::colour(const Worlds& worlds, int e, int m) const {
  if (m == kAdversary) return {0.75, 0.25, 0.25};
  if (m == kGood) {
    double c[3] = {0.25, 0.25, 0.25};
    const int j = worlds.ints(e)[0] + 1;
    c[j] = c[j] + 0.5;
    return {c[0], c[1], c[2]};
  }
  const double* c = landmark_color_[m - 2];
  return {c[0], c[1], c[2]};
}

}  // namespace coral::envs::mpe
