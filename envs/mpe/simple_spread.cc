#include "envs/mpe/simple_spread.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace coral::envs::mpe {

namespace {

constexpr double kDt = 0.1;
constexpr double kDamping = 0.25;
constexpr double kContactForce = 100.0;
constexpr double kContactMargin = 1e-3;
constexpr double kCollisionDistance = 0.3;  // two agent sizes of 0.15
constexpr double kSensitivity = 5.0;

// numpy's logaddexp(0, y), as MPE2 computes the penetration.
double softplus(double y) {
  if (y < 0) return std::log1p(std::exp(y));
  if (y > 0) return y + std::log1p(std::exp(-y));
  return std::log(2.0);
}

double distance(const Vec2& a, const Vec2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

SimpleSpread::SimpleSpread(SpreadConfig config) : config_(config) {
  core::require(config_.agents >= 1, "simple_spread: agents must be at least 1");
  core::require(config_.local_ratio >= 0 && config_.local_ratio <= 1,
                "simple_spread: local_ratio must lie in [0, 1]");
  core::require(config_.max_cycles >= 1, "simple_spread: max_cycles must be at least 1");
  const auto n = static_cast<std::size_t>(config_.agents);
  pos_.assign(n, {});
  vel_.assign(n, {});
  landmarks_.assign(n, {});
  u_.assign(n, {});
  force_.assign(n, {});
  rewards_.assign(n, 0.0);
  collisions_.assign(n, 0);
}

void SimpleSpread::reset(std::uint64_t seed) {
  core::Rng rng(seed);
  auto uniform = [&rng] { return rng.uniform(-1.0, 1.0); };
  for (auto& p : pos_) {
    p.x = uniform();
    p.y = uniform();
  }
  for (auto& l : landmarks_) {
    l.x = uniform();
    l.y = uniform();
  }
  std::fill(vel_.begin(), vel_.end(), Vec2{});
  steps_ = 0;
}

void SimpleSpread::set_state(std::span<const Vec2> agent_pos, std::span<const Vec2> agent_vel,
                             std::span<const Vec2> landmark_pos) {
  const auto n = pos_.size();
  core::require(agent_pos.size() == n && agent_vel.size() == n && landmark_pos.size() == n,
                "simple_spread: a state needs " + std::to_string(n) +
                    " agent positions, velocities and landmark positions");
  std::copy(agent_pos.begin(), agent_pos.end(), pos_.begin());
  std::copy(agent_vel.begin(), agent_vel.end(), vel_.begin());
  std::copy(landmark_pos.begin(), landmark_pos.end(), landmarks_.begin());
  steps_ = 0;
}

void SimpleSpread::step(std::span<const int> actions) {
  core::require(actions.size() == u_.size(), "simple_spread: one action per agent");
  for (std::size_t i = 0; i < u_.size(); ++i) {
    Vec2 u;
    switch (actions[i]) {
      case 0:
        break;
      case 1:
        u.x = -1.0;
        break;
      case 2:
        u.x = +1.0;
        break;
      case 3:
        u.y = -1.0;
        break;
      case 4:
        u.y = +1.0;
        break;
      default:
        throw core::Error("simple_spread: action " + std::to_string(actions[i]) + " of agent " +
                          std::to_string(i) + " is not 0..4");
    }
    u_[i] = {u.x * kSensitivity, u.y * kSensitivity};
  }
  physics();
  score();
}

void SimpleSpread::step_continuous(std::span<const float> actions) {
  core::require(actions.size() == 5 * u_.size(), "simple_spread: five action values per agent");
  for (std::size_t i = 0; i < u_.size(); ++i) {
    float a[5];
    for (int k = 0; k < 5; ++k) a[k] = std::clamp(actions[5 * i + k], 0.0f, 1.0f);
    const float ux = a[2] - a[1], uy = a[4] - a[3];  // in float32, the action's type
    u_[i] = {static_cast<double>(ux) * kSensitivity, static_cast<double>(uy) * kSensitivity};
  }
  physics();
  score();
}

void SimpleSpread::physics() {
  const std::size_t n = pos_.size();
  for (std::size_t i = 0; i < n; ++i) force_[i] = u_[i];
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double dx = pos_[a].x - pos_[b].x, dy = pos_[a].y - pos_[b].y;
      const double d = std::sqrt(dx * dx + dy * dy);
      const double pen = softplus(-(d - kCollisionDistance) / kContactMargin) * kContactMargin;
      const double fx = ((kContactForce * dx) / d) * pen, fy = ((kContactForce * dy) / d) * pen;
      force_[a] = {fx + force_[a].x, fy + force_[a].y};
      force_[b] = {(-fx) + force_[b].x, (-fy) + force_[b].y};
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    pos_[i] = {pos_[i].x + vel_[i].x * kDt, pos_[i].y + vel_[i].y * kDt};
    vel_[i] = {vel_[i].x * (1 - kDamping), vel_[i].y * (1 - kDamping)};
    vel_[i] = {vel_[i].x + (force_[i].x / 1.0) * kDt, vel_[i].y + (force_[i].y / 1.0) * kDt};
  }
  ++steps_;
}

void SimpleSpread::score() {
  const std::size_t n = pos_.size();
  double global = 0.0;
  for (const auto& l : landmarks_) {
    double nearest = distance(pos_[0], l);
    for (std::size_t i = 1; i < n; ++i) nearest = std::min(nearest, distance(pos_[i], l));
    global -= nearest;
  }
  for (std::size_t i = 0; i < n; ++i) {
    int hits = 0;
    for (std::size_t k = 0; k < n; ++k)
      hits += k != i && distance(pos_[k], pos_[i]) < kCollisionDistance;
    collisions_[i] = hits;
    const double local = -1.0 * hits;
    rewards_[i] = global * (1 - config_.local_ratio) + local * config_.local_ratio;
  }
}

void SimpleSpread::observe(int agent, std::span<float> out) const {
  const auto n = pos_.size();
  const auto i = static_cast<std::size_t>(agent);
  core::require(out.size() == 6 * n, "simple_spread: an observation has 6N numbers");
  std::size_t k = 0;
  auto put = [&](double x, double y) {
    out[k++] = static_cast<float>(x);
    out[k++] = static_cast<float>(y);
  };
  put(vel_[i].x, vel_[i].y);
  put(pos_[i].x, pos_[i].y);
  for (const auto& l : landmarks_) put(l.x - pos_[i].x, l.y - pos_[i].y);
  for (std::size_t o = 0; o < n; ++o)
    if (o != i) put(pos_[o].x - pos_[i].x, pos_[o].y - pos_[i].y);
  for (std::size_t o = 0; o + 1 < n; ++o) put(0.0, 0.0);  // communication, always zero
}

}  // namespace coral::envs::mpe
