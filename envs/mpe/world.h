#pragma once
/// \file
/// The world of the multi-agent particle environments (MPE), number for number with the
/// maintained Python package MPE2 (mpe2 1.1.0, `_mpe_utils/core.py`; the rules as MPE.md in
/// data/mpe states them), for E worlds of the same entities at once.
///
/// A world holds entities, agents first then the others (landmarks), each with a size, a mass and
/// whether it moves and collides. One step, for every world: each agent's force starts as its
/// action's u (already × its sensitivity); then, for every pair a < b of entities that both
/// collide, in lexicographic order, the contact force `f = ((c·delta)/d)·softplus(−(d −
/// d_min)/k)·k` (delta = p_a − p_b, c = 100, k = 1e-3, d_min the sum of the sizes) is added,
/// `F_a = f + F_a` and `F_b = (−f) + F_b`, to those of the two that move; then every moving
/// entity integrates `p = p + v·dt` (the old velocity), `v = v·(1 − damping)`, `v = v + (F/m)·dt`
/// (dt 0.1, damping 0.25).
///
/// Storage is a structure of arrays: positions, velocities and forces are separate arrays of
/// doubles, entity m of world e at index e·S + m, with S = M rounded up to a whole 64-byte cache
/// line (8 doubles) and every array starting on a line; the actions' u likewise per agent.
/// Worlds are independent, and no two share a cache line, so different threads may step
/// different worlds at once without contending for memory (no false sharing at the seams).
///
/// Bit for bit: float64 state and no fused multiply-add; world.cc and the scenarios are compiled
/// with -ffp-contract=off -fno-fast-math whatever the flags elsewhere (envs/CMakeLists.txt).

#include <cstdint>
#include <span>
#include <vector>

namespace coral::envs::mpe {

/// A point or vector of the world.
struct Vec2 {
  double x = 0, y = 0;
};

/// One entity's constant properties.
struct EntitySpec {
  double size = 0.05;
  double mass = 1.0;
  bool movable = false;
  bool collide = false;
  /// Agents: the factor from an action to its force (MPE's sensitivity 5, or the agent's accel).
  double accel = 5.0;
};

/// A discrete action's direction u (MPE's Discrete(5): 0 none, 1 −x, 2 +x, 3 −y, 4 +y), before
/// the agent's accel (MPE2: u = zeros; u[0] = −1 / +1 or u[1] = −1 / +1; u *= sensitivity).
inline constexpr double kDiscreteUx[5] = {0.0, -1.0, +1.0, 0.0, 0.0};
inline constexpr double kDiscreteUy[5] = {0.0, 0.0, 0.0, -1.0, +1.0};

/// What every world of a batch is made of.
struct WorldSpec {
  int agents = 0;                    ///< the first `agents` entities are the agents
  std::vector<EntitySpec> entities;  ///< agents first
  double dt = 0.1;
  double damping = 0.25;
  double contact_force = 1e2;
  double contact_margin = 1e-3;
};

/// E worlds of one spec.
class Worlds {
 public:
  /// Throws core::Error for no agents, more agents than entities or a count below 1.
  Worlds(WorldSpec spec, int count);

  int count() const { return count_; }
  int entities() const { return entities_; }
  int agents() const { return spec_.agents; }
  const WorldSpec& spec() const { return spec_; }

  /// Entity m of world e.
  Vec2 position(int e, int m) const { return {px_[index(e, m)], py_[index(e, m)]}; }
  Vec2 velocity(int e, int m) const { return {vx_[index(e, m)], vy_[index(e, m)]}; }
  void set_position(int e, int m, Vec2 p);
  void set_velocity(int e, int m, Vec2 v);
  /// World e's arrays of M numbers (x and y of positions).
  const double* xs(int e) const { return px_.data() + index(e, 0); }
  const double* ys(int e) const { return py_.data() + index(e, 0); }
  const double* vxs(int e) const { return vx_.data() + index(e, 0); }
  const double* vys(int e) const { return vy_.data() + index(e, 0); }

  /// The force of agent i's last action in world e (u × accel).
  Vec2 action_force(int e, int i) const;

  /// Sets world e's actions. Discrete (MPE's Discrete(5)): 0 none, 1 −x, 2 +x, 3 −y, 4 +y; the
  /// values must already be checked (check_discrete).
  void set_discrete(int e, const int* actions);
  /// Continuous, 5 float32 numbers per agent: u = (a[2] − a[1], a[4] − a[3]) computed in float32
  /// after clipping to [0, 1] (a[0] is ignored), then widened.
  void set_continuous(int e, const float* actions);
  /// One physics step of world e with the actions set.
  void step(int e);

 private:
  std::size_t index(int e, int m) const {
    return static_cast<std::size_t>(e) * stride_ + static_cast<std::size_t>(m);
  }
  std::size_t agent_index(int e, int i) const {
    return static_cast<std::size_t>(e) * agent_stride_ + static_cast<std::size_t>(i);
  }

  /// Doubles starting on a 64-byte line.
  class Lines {
   public:
    void assign(std::size_t n) {
      storage_.assign(n + 8, 0.0);
      const auto misaligned = reinterpret_cast<std::uintptr_t>(storage_.data()) % 64;
      offset_ = misaligned == 0 ? 0 : (64 - misaligned) / sizeof(double);
    }
    double* data() { return storage_.data() + offset_; }
    const double* data() const { return storage_.data() + offset_; }
    double& operator[](std::size_t k) { return data()[k]; }
    double operator[](std::size_t k) const { return data()[k]; }

   private:
    std::vector<double> storage_;
    std::size_t offset_ = 0;
  };

  struct Pair {
    int a = 0, b = 0;
    bool move_a = false, move_b = false;
    double dist_min = 0;
  };

  WorldSpec spec_;
  int count_ = 0, entities_ = 0;
  std::size_t stride_ = 0, agent_stride_ = 0;  // doubles per world, whole cache lines
  std::vector<Pair> pairs_;                    // colliding pairs, in MPE's loop order
  std::vector<std::uint8_t> pushed_;           // per entity: gets a force each step (integrates F)
  Lines px_, py_, vx_, vy_, fx_, fy_, ux_, uy_;
};

/// Throws core::Error naming the world, the agent and the value when a discrete action is not
/// 0..4.
void check_discrete(std::span<const int> actions, int agents);

/// softplus(y)·k for the contact penetration, exactly numpy's logaddexp(0, y) (log1p(exp(y)) for
/// y < 0, y + log1p(exp(−y)) for y > 0, ln 2 at 0) with two shortcuts that give the same bits:
/// exp(y) is 0 below −746, and log1p(x) is x for x < 2^-54 (below the last bit of 1 + x).
double penetration(double y, double margin);

}  // namespace coral::envs::mpe
