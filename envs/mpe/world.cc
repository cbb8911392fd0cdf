#include "envs/mpe/world.h"
#include "envs/mpe/exact_fp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace coral::envs::mpe {

double penetration(double y, double margin) {
  double softplus;
  if (y < -746.0) {
    softplus = 0.0;  // exp underflows to 0, log1p(0) = 0
  } else if (y < -38.0) {
    softplus = std::exp(y);  // < 2^-54: log1p returns its argument
  } else if (y < 0) {
    softplus = std::log1p(std::exp(y));
  } else if (y > 0) {
    softplus = y + std::log1p(std::exp(-y));
  } else {
    softplus = std::log(2.0);
  }
  return softplus * margin;
}

void check_discrete(std::span<const int> actions, int agents) {
  for (std::size_t k = 0; k < actions.size(); ++k) {
    if (actions[k] >= 0 && actions[k] <= 4) continue;
    const auto a = static_cast<std::size_t>(agents);
    throw core::Error(
        "mpe: action " + std::to_string(actions[k]) + " of agent " + std::to_string(k % a) +
            (actions.size() > a ? " in environment " + std::to_string(k / a) : std::string()) +
            " is not 0..4",
        "discrete actions are 0 none, 1 −x, 2 +x, 3 −y, 4 +y");
  }
}

Worlds::Worlds(WorldSpec spec, int count) : spec_(std::move(spec)), count_(count) {
  entities_ = static_cast<int>(spec_.entities.size());
  core::require(spec_.agents >= 1, "mpe world: at least one agent");
  core::require(spec_.agents <= entities_, "mpe world: the agents are among the entities");
  core::require(count_ >= 1, "mpe world: at least one world");
  pushed_.assign(spec_.entities.size(), 0);
  for (int i = 0; i < spec_.agents; ++i)
    pushed_[static_cast<std::size_t>(i)] = spec_.entities[static_cast<std::size_t>(i)].movable;
  for (int a = 0; a < entities_; ++a) {
    for (int b = a + 1; b < entities_; ++b) {
      const auto& ea = spec_.entities[static_cast<std::size_t>(a)];
      const auto& eb = spec_.entities[static_cast<std::size_t>(b)];
      if (!ea.collide || !eb.collide) continue;
      pairs_.push_back({a, b, ea.movable, eb.movable, ea.size + eb.size});
      if (ea.movable) pushed_[static_cast<std::size_t>(a)] = 1;
      if (eb.movable) pushed_[static_cast<std::size_t>(b)] = 1;
    }
  }
  auto whole_lines = [](int n) { return (static_cast<std::size_t>(n) + 7) / 8 * 8; };
  stride_ = whole_lines(entities_);
  agent_stride_ = whole_lines(spec_.agents);
  const auto n = static_cast<std::size_t>(count_) * stride_;
  const auto u = static_cast<std::size_t>(count_) * agent_stride_;
  for (auto* v : {&px_, &py_, &vx_, &vy_, &fx_, &fy_}) v->assign(n);
  ux_.assign(u);
  uy_.assign(u);
}

void Worlds::set_position(int e, int m, Vec2 p) {
  px_[index(e, m)] = p.x;
  py_[index(e, m)] = p.y;
}

void Worlds::set_velocity(int e, int m, Vec2 v) {
  vx_[index(e, m)] = v.x;
  vy_[index(e, m)] = v.y;
}

Vec2 Worlds::action_force(int e, int i) const {
  const auto k = agent_index(e, i);
  return {ux_[k], uy_[k]};
}

void Worlds::set_discrete(int e, const int* actions) {
  const auto base = agent_index(e, 0);
  for (int i = 0; i < spec_.agents; ++i) {
    const double accel = spec_.entities[static_cast<std::size_t>(i)].accel;
    const int a = actions[i];
    ux_[base + static_cast<std::size_t>(i)] = kDiscreteUx[a] * accel;
    uy_[base + static_cast<std::size_t>(i)] = kDiscreteUy[a] * accel;
  }
}

void Worlds::set_continuous(int e, const float* actions) {
  const auto base = agent_index(e, 0);
  for (int i = 0; i < spec_.agents; ++i) {
    float a[5];
    for (int k = 0; k < 5; ++k) a[k] = std::clamp(actions[5 * i + k], 0.0f, 1.0f);
    const float ux = a[2] - a[1], uy = a[4] - a[3];  // in float32, the action's type
    const double accel = spec_.entities[static_cast<std::size_t>(i)].accel;
    // MPE2: u = zeros; u[0] += a[2] − a[1] (0.0 + the widened float32); u *= sensitivity.
    ux_[base + static_cast<std::size_t>(i)] = (0.0 + static_cast<double>(ux)) * accel;
    uy_[base + static_cast<std::size_t>(i)] = (0.0 + static_cast<double>(uy)) * accel;
  }
}

void Worlds::step(int e) {
  const std::size_t base = index(e, 0);
  double* px = px_.data() + base;
  double* py = py_.data() + base;
  double* vx = vx_.data() + base;
  double* vy = vy_.data() + base;
  double* fx = fx_.data() + base;
  double* fy = fy_.data() + base;
  const double* ux = ux_.data() + agent_index(e, 0);
  const double* uy = uy_.data() + agent_index(e, 0);
  const int agents = spec_.agents;
  for (int m = 0; m < entities_; ++m) {
    fx[m] = m < agents ? ux[m] : 0.0;
    fy[m] = m < agents ? uy[m] : 0.0;
  }
  // The pairs in blocks: first every distance and exponent of a block (vectorizable), then the
  // penetrations (scalar libm calls), then the forces (vectorizable), then their sums in MPE's
  // order. Each number is the same IEEE operation on the same operands as MPE's loop computes.
  const double c = spec_.contact_force, k = spec_.contact_margin;
  constexpr std::size_t kBlock = 64;
  double bx[kBlock], by[kBlock], bd[kBlock], bp[kBlock];
  const std::size_t count = pairs_.size();
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t size = std::min(kBlock, count - first);
    const Pair* block = pairs_.data() + first;
    for (std::size_t q = 0; q < size; ++q) {
      const double dx = px[block[q].a] - px[block[q].b], dy = py[block[q].a] - py[block[q].b];
      bx[q] = dx;
      by[q] = dy;
      bd[q] = std::sqrt(dx * dx + dy * dy);
      bp[q] = -(bd[q] - block[q].dist_min) / k;
    }
    for (std::size_t q = 0; q < size; ++q) bp[q] = penetration(bp[q], k);
    for (std::size_t q = 0; q < size; ++q) {
      bx[q] = ((c * bx[q]) / bd[q]) * bp[q];
      by[q] = ((c * by[q]) / bd[q]) * bp[q];
    }
    for (std::size_t q = 0; q < size; ++q) {
      const Pair& pair = block[q];
      if (pair.move_a) {
        fx[pair.a] = bx[q] + fx[pair.a];
        fy[pair.a] = by[q] + fy[pair.a];
      }
      if (pair.move_b) {
        fx[pair.b] = (-bx[q]) + fx[pair.b];
        fy[pair.b] = (-by[q]) + fy[pair.b];
      }
    }
  }
  const double dt = spec_.dt, keep = 1 - spec_.damping;
  for (int m = 0; m < entities_; ++m) {
    const auto& entity = spec_.entities[static_cast<std::size_t>(m)];
    if (!entity.movable) continue;
    px[m] = px[m] + vx[m] * dt;
    py[m] = py[m] + vy[m] * dt;
    vx[m] = vx[m] * keep;
    vy[m] = vy[m] * keep;
    if (pushed_[static_cast<std::size_t>(m)]) {
      vx[m] = vx[m] + (fx[m] / entity.mass) * dt;
      vy[m] = vy[m] + (fy[m] / entity.mass) * dt;
    }
  }
}

}  // namespace coral::envs::mpe
