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
/// (dt 0.1, damping 0.25); then an entity with a max speed whose speed |v| exceeds it gets
/// `v = (v / |v|)·max_speed`; then every agent's communication state becomes its action's
/// (zeros for a silent agent).
///
/// Actions (MPE2's SimpleEnv): an agent that moves has 5 movement choices (or 5 continuous
/// numbers), one that speaks has dim_c words (or dim_c numbers). A discrete action is one integer
/// in [0, moves·words): movement `a % 5`, word `a / 5` (a word alone for an agent that does not
/// move); a continuous action is the movement's 5 numbers then the word's dim_c numbers.
///
/// Scenario memory: what a scenario keeps per world beside the entities (a goal's index, the
/// treasure a collector holds, …), integers and doubles in WorldSpec's counts.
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
  /// The speed a moving entity is clamped to after each step; 0 for none (MPE2's None).
  double max_speed = 0.0;
  /// Agents: says nothing (MPE2's silent); its communication state stays zero.
  bool silent = true;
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
  int dim_c = 0;         ///< words of the communication channel
  int memory_ints = 0;   ///< the scenario's integers per world
  int memory_reals = 0;  ///< the scenario's doubles per world
};

/// Each agent's action space (the actions above): its discrete choices, its continuous numbers,
/// and where they start in a world's continuous action (`offset` has one entry more than there
/// are agents: the whole width).
struct ActionLayout {
  std::vector<int> discrete, width, offset;
};
ActionLayout action_layout(const WorldSpec& spec);

/// E worlds of one spec.
class Worlds {
 public:
  /// Throws core::Error for no agents, more agents than entities or a count below 1.
  Worlds(WorldSpec spec, int count);

  int count() const { return count_; }
  int entities() const { return entities_; }
  int agents() const { return spec_.agents; }
  const WorldSpec& spec() const { return spec_; }
  int dim_c() const { return spec_.dim_c; }

  /// Agent i's action space: discrete choices, continuous numbers and where its numbers start in
  /// a world's continuous action (action_width() numbers in all).
  int discrete_actions(int i) const { return actions_.discrete[static_cast<std::size_t>(i)]; }
  int action_width(int i) const { return actions_.width[static_cast<std::size_t>(i)]; }
  int action_offset(int i) const { return actions_.offset[static_cast<std::size_t>(i)]; }
  int action_width() const { return actions_.offset.back(); }
  /// Every agent moves and none speaks (simple_spread, simple_tag, …): actions are 0..4.
  bool moves_only() const { return moves_only_; }

  /// Readies world e for a new episode: every velocity and communication 0, the agents' motion
  /// the spec's, the memory 0 (positions are the scenario's to place).
  void clear(int e);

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

  /// Agent i's communication state in world e (dim_c numbers).
  const double* comm(int e, int i) const { return c_.data() + comm_index(e, i); }
  void set_comm(int e, int i, const double* c);
  /// Agent i's accel and max speed in world e (the spec's until a scenario changes them; a max
  /// speed only where some entity of the spec has one, else core::Error).
  double accel(int e, int i) const { return accel_[agent_index(e, i)]; }
  double max_speed(int e, int i) const { return max_speed_[agent_index(e, i)]; }
  void set_motion(int e, int i, double accel, double max_speed);
  /// World e's scenario memory (WorldSpec::memory_ints / memory_reals numbers).
  int* ints(int e) { return ints_.data() + static_cast<std::size_t>(e) * ints_stride_; }
  const int* ints(int e) const { return ints_.data() + static_cast<std::size_t>(e) * ints_stride_; }
  double* reals(int e) { return reals_.data() + static_cast<std::size_t>(e) * reals_stride_; }
  const double* reals(int e) const {
    return reals_.data() + static_cast<std::size_t>(e) * reals_stride_;
  }
  /// The curriculum stage the scenario reads (MPE2's curriculum_stage), the same for every world.
  int stage() const { return stage_; }
  void set_stage(int stage) { stage_ = stage; }

  /// The force of agent i's last action in world e (u × accel).
  Vec2 action_force(int e, int i) const;

  /// Sets world e's actions, one integer per agent, already checked (check_discrete). Movement
  /// 0 none, 1 −x, 2 +x, 3 −y, 4 +y; a word w is the one-hot communication e_w.
  void set_discrete(int e, const int* actions);
  /// Continuous, action_width() float32 numbers: each clipped to [0, 1]; the movement's u =
  /// (a[2] − a[1], a[4] − a[3]) computed in float32 (a[0] is ignored), then widened; the word's
  /// numbers are the communication as they are.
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
  std::size_t comm_index(int e, int i) const {
    return agent_index(e, i) * static_cast<std::size_t>(spec_.dim_c);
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
  ActionLayout actions_;
  std::vector<int> speaks_;  // agents that are not silent
  bool any_max_speed_ = false;
  bool moves_only_ = true;  // every agent moves and none speaks: an action is a movement 0..4
  Lines px_, py_, vx_, vy_, fx_, fy_, ux_, uy_;
  std::vector<double> c_, action_c_;  // per agent dim_c: the state, the last action's
  std::vector<double> accel_, max_speed_;
  std::vector<int> ints_;
  std::vector<double> reals_;
  std::size_t ints_stride_ = 0, reals_stride_ = 0;
  int stage_ = 0;
};

/// Throws core::Error naming the environment, the agent and the value when a discrete action
/// is outside the agent's choices (actions: worlds × agents).
void check_discrete(std::span<const int> actions, const Worlds& worlds);

/// softplus(y)·k for the contact penetration, exactly numpy's logaddexp(0, y) (log1p(exp(y)) for
/// y < 0, y + log1p(exp(−y)) for y > 0, ln 2 at 0) with two shortcuts that give the same bits:
/// exp(y) is 0 below −746, and log1p(x) is x for x < 2^-54 (below the last bit of 1 + x).
double penetration(double y, double margin);

}  // namespace coral::envs::mpe
