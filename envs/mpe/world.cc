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

void check_discrete(std::span<const int> actions, const Worlds& worlds) {
  const auto agents = static_cast<std::size_t>(worlds.agents());
  if (worlds.moves_only()) {  // the common case, one comparison per action
    bool all = true;
    for (const int a : actions) all &= static_cast<unsigned>(a) <= 4u;
    if (all) return;
  }
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const int i = static_cast<int>(k % agents);
    const int n = worlds.discrete_actions(i);
    if (actions[k] >= 0 && actions[k] < n) continue;
    throw core::Error(
        "mpe: action " + std::to_string(actions[k]) + " of agent " + std::to_string(i) +
            (actions.size() > agents ? " in environment " + std::to_string(k / agents)
                                     : std::string()) +
            " is not 0.." + std::to_string(n - 1),
        n == 5 ? "discrete actions are 0 none, 1 −x, 2 +x, 3 −y, 4 +y"
               : "a discrete action is movement + 5 × word (MPE2's Discrete(moves × words))");
  }
}

ActionLayout action_layout(const WorldSpec& spec) {
  ActionLayout out;
  out.offset.assign(1, 0);
  for (int i = 0; i < spec.agents; ++i) {
    const auto& agent = spec.entities[static_cast<std::size_t>(i)];
    int choices = agent.movable ? 5 : 1, width = agent.movable ? 5 : 0;
    if (!agent.silent) {
      choices *= spec.dim_c;
      width += spec.dim_c;
    }
    out.discrete.push_back(choices);
    out.width.push_back(width);
    out.offset.push_back(out.offset.back() + width);
  }
  return out;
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
  core::require(spec_.dim_c >= 0 && spec_.memory_ints >= 0 && spec_.memory_reals >= 0,
                "mpe world: counts are not negative");
  actions_ = action_layout(spec_);
  for (int i = 0; i < spec_.agents; ++i) {
    const auto& agent = spec_.entities[static_cast<std::size_t>(i)];
    if (!agent.silent) speaks_.push_back(i);
    moves_only_ = moves_only_ && agent.movable && agent.silent;
  }
  for (const auto& entity : spec_.entities) any_max_speed_ = any_max_speed_ || entity.max_speed > 0;
  auto whole_lines = [](int n) { return (static_cast<std::size_t>(n) + 7) / 8 * 8; };
  stride_ = whole_lines(entities_);
  agent_stride_ = whole_lines(spec_.agents);
  const auto n = static_cast<std::size_t>(count_) * stride_;
  const auto u = static_cast<std::size_t>(count_) * agent_stride_;
  for (auto* v : {&px_, &py_, &vx_, &vy_, &fx_, &fy_}) v->assign(n);
  ux_.assign(u);
  uy_.assign(u);
  c_.assign(u * static_cast<std::size_t>(spec_.dim_c), 0.0);
  action_c_ = c_;
  accel_.assign(u, 0.0);
  max_speed_.assign(u, 0.0);
  for (int e = 0; e < count_; ++e) {
    for (int i = 0; i < spec_.agents; ++i) {
      const auto& agent = spec_.entities[static_cast<std::size_t>(i)];
      set_motion(e, i, agent.accel, agent.max_speed);
    }
  }
  ints_stride_ = static_cast<std::size_t>(spec_.memory_ints);
  reals_stride_ = static_cast<std::size_t>(spec_.memory_reals);
  ints_.assign(static_cast<std::size_t>(count_) * ints_stride_, 0);
  reals_.assign(static_cast<std::size_t>(count_) * reals_stride_, 0.0);
}

void Worlds::clear(int e) {
  for (int m = 0; m < entities_; ++m) set_velocity(e, m, {});
  const auto dim_c = static_cast<std::size_t>(spec_.dim_c);
  std::fill_n(c_.data() + comm_index(e, 0), dim_c * agent_stride_, 0.0);
  std::fill_n(action_c_.data() + comm_index(e, 0), dim_c * agent_stride_, 0.0);
  for (int i = 0; i < spec_.agents; ++i) {
    const auto& agent = spec_.entities[static_cast<std::size_t>(i)];
    set_motion(e, i, agent.accel, agent.max_speed);
  }
  std::fill_n(ints(e), ints_stride_, 0);
  std::fill_n(reals(e), reals_stride_, 0.0);
}

void Worlds::set_comm(int e, int i, const double* c) {
  std::copy_n(c, spec_.dim_c, c_.data() + comm_index(e, i));
}

void Worlds::set_motion(int e, int i, double accel, double max_speed) {
  // any_max_speed_ is the spec's (fixed at construction: worlds are stepped on many threads).
  if (max_speed > 0 && !any_max_speed_)  // (no message built unless it is thrown)
    throw core::Error("mpe world: a max speed for an agent whose spec's entities have none",
                      "give the entity a max speed in the WorldSpec");
  accel_[agent_index(e, i)] = accel;
  max_speed_[agent_index(e, i)] = max_speed;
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
  if (moves_only_) {
    for (int i = 0; i < spec_.agents; ++i) {
      const auto k = base + static_cast<std::size_t>(i);
      ux_[k] = kDiscreteUx[actions[i]] * accel_[k];
      uy_[k] = kDiscreteUy[actions[i]] * accel_[k];
    }
    return;
  }
  const auto dim_c = static_cast<std::size_t>(spec_.dim_c);
  for (int i = 0; i < spec_.agents; ++i) {
    const auto k = base + static_cast<std::size_t>(i);
    const auto& agent = spec_.entities[static_cast<std::size_t>(i)];
    int a = actions[i];
    ux_[k] = uy_[k] = 0.0;
    if (agent.movable) {
      const int move = a % 5;
      a /= 5;
      ux_[k] = kDiscreteUx[move] * accel_[k];
      uy_[k] = kDiscreteUy[move] * accel_[k];
    }
    if (!agent.silent) {
      double* c = action_c_.data() + k * dim_c;
      std::fill_n(c, dim_c, 0.0);
      c[a] = 1.0;
    }
  }
}

void Worlds::set_continuous(int e, const float* actions) {
  const auto base = agent_index(e, 0);
  const auto dim_c = static_cast<std::size_t>(spec_.dim_c);
  for (int i = 0; i < spec_.agents; ++i) {
    const auto k = base + static_cast<std::size_t>(i);
    const auto& agent = spec_.entities[static_cast<std::size_t>(i)];
    const float* a = actions + actions_.offset[static_cast<std::size_t>(i)];
    ux_[k] = uy_[k] = 0.0;
    if (agent.movable) {
      float m[5];
      for (int q = 0; q < 5; ++q) m[q] = std::clamp(a[q], 0.0f, 1.0f);
      const float ux = m[2] - m[1], uy = m[4] - m[3];  // in float32, the action's type
      // MPE2: u = zeros; u[0] += a[2] − a[1] (0.0 + the widened float32); u *= sensitivity.
      ux_[k] = (0.0 + static_cast<double>(ux)) * accel_[k];
      uy_[k] = (0.0 + static_cast<double>(uy)) * accel_[k];
      a += 5;
    }
    if (!agent.silent) {  // MPE2: c = the action's float32 numbers (+ 0.0 of no noise)
      double* c = action_c_.data() + k * dim_c;
      for (std::size_t q = 0; q < dim_c; ++q)
        c[q] = static_cast<double>(std::clamp(a[q], 0.0f, 1.0f)) + 0.0;
    }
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
  const double c = spec_.contact_force, k = spec_.contact_margin, inverse_k = 1 / k;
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
      bp[q] = -(bd[q] - block[q].dist_min) * inverse_k;  // the exponent, to 1e-15
    }
    // Far apart (the exponent below −747, so surely below −746) the penetration is 0 whatever
    // the exponent's last bits; nearer, the exponent exactly as MPE divides it.
    for (std::size_t q = 0; q < size; ++q)
      bp[q] = bp[q] < -747.0 ? 0.0 : penetration(-(bd[q] - block[q].dist_min) / k, k);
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
  // The speed limit after the integration (each entity's own numbers: MPE2 clamps each right
  // after integrating it, the same values).
  for (int m = 0; any_max_speed_ && m < entities_; ++m) {
    const auto& entity = spec_.entities[static_cast<std::size_t>(m)];
    const double limit = m < agents ? max_speed_[agent_index(e, m)] : entity.max_speed;
    if (!entity.movable || !(limit > 0)) continue;
    const double speed = std::sqrt(vx[m] * vx[m] + vy[m] * vy[m]);
    if (speed > limit) {
      vx[m] = (vx[m] / speed) * limit;
      vy[m] = (vy[m] / speed) * limit;
    }
  }
  const auto dim_c = static_cast<std::size_t>(spec_.dim_c);
  for (const int i : speaks_)
    std::copy_n(action_c_.data() + comm_index(e, i), dim_c, c_.data() + comm_index(e, i));
}

}  // namespace coral::envs::mpe
