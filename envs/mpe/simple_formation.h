#pragma once
/// \file
/// MPE2's `simple_formation_v1`, number for number with the maintained Python package MPE2
/// (mpe2 1.1.0, `simple_formation/simple_formation.py`): N agents must stand on a circle of
/// radius 0.5 around a landmark, evenly spaced.
///
/// Agents `agent_0` … (size 0.05, mass 1, accel 5, no max speed) move, collide with each other
/// and are silent; the landmark (size 0.03) neither moves nor collides. dim_c 0. Reset (coral's
/// RNG): agents uniform in [−1, 1)², the landmark in [−0.5, 0.5)².
///
/// Observation of each agent (6 float32): its velocity, its position, landmark − position.
///
/// Reward, shared (MPE2's global_reward with local_ratio 0: g·(1 − 0) + 0.0·0, so −0.0 becomes
/// +0.0): the targets are anchored to the smallest angle θ_min of the agents around the landmark
/// (atan2(dy, dx), + 2π when negative; the first of equal angles): target k = l + 0.5·(cos(θ_min
/// + k·2π/N), sin(θ_min + k·2π/N)). The distances |p_i − t_k| (sqrt(dx·dx + dy·dy), as
/// np.linalg.norm) are assigned optimally, agent i to target c_i, exactly as scipy 1.10.1's
/// linear_sum_assignment (assign_like_scipy below); g = −mean_i(clip(|p_i − t_{c_i}|, 0, 2)), the
/// mean as numpy sums (numpy_sum) then / N. terminate_on_success: the episode ends when every
/// matched distance is < 0.05. 25 steps, then truncation. With at most 16 agents a step
/// allocates nothing (TargetMatcher).
///
/// cos, sin and atan2 are glibc's (std::), as numpy 1.24 computes them without AVX-512, the way
/// the reference episodes are recorded (tools/mpe2_episodes.py; numpy's arrays and scalars against
/// glibc on 400 000 arguments, C++'s on 200 000; with AVX-512 numpy's SVML differs in the last
/// bit for about a third to two thirds of them). GCC turns the cos/sin pair into glibc's sincos,
/// which gives the same two numbers (checked on 5 000 000 arguments).

#include <memory>
#include <vector>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Scratch of the assignment for n × n costs (9 arrays of n entries; see assign_like_scipy).
struct AssignmentWork {
  double *u, *v, *shortest;
  int *path, *col_of_row, *row_of_col, *remaining;
  char *row_seen, *col_seen;
};

/// scipy 1.10.1's `linear_sum_assignment` for a square table, number for number: the shortest
/// augmenting path method of Crouse (2016) as scipy implements it, rows in order, the columns
/// still to scan kept in scipy's order (reverse, a scanned one replaced by the last), the reduced
/// cost minVal + c − u_i − v_j evaluated left to right, ties going to an unassigned column, and no
/// shift of the costs; so that among equal or nearly equal optima it picks scipy's. Checked
/// against scipy on 90 000 tables (random, small integers, many ties, constant, the scenarios').
/// Writes the column of each row (n entries) for the n × n row-major costs; throws core::Error
/// for a NaN or infinite cost that leaves no finite assignment.
void assign_like_scipy(const double* costs, int n, int* column_of_row, const AssignmentWork& work);

/// assign_like_scipy with its own scratch.
class ScipyAssignment {
 public:
  void solve(const double* costs, int n, int* column_of_row);

 private:
  std::vector<double> reals_;
  std::vector<int> ints_;
  std::vector<char> flags_;
};

/// numpy 1.24's float64 add.reduce of a contiguous array (np.sum, np.mean's sum): pairwise, with
/// blocks below 8 summed in order from 0.0, blocks up to 128 in 8 interleaved partial sums, longer
/// ones split in halves (a multiple of 8 first). Checked against numpy for n up to 1 000.
double numpy_sum(const double* a, int n);

/// What simple_formation's and simple_line's rewards share: the shared reward −mean(clip(d, 0, 2))
/// of the matched distances and whether every one is < 0.05.
struct Matching {
  double reward = 0;
  bool success = false;
};

/// Matches agents 0 … n − 1 of a world to n targets: their distances |p_i − t_k| (np.linalg.norm:
/// sqrt(dx·dx + dy·dy)), assign_like_scipy, then the Matching in agent order. Its scratch is on
/// the stack for n ≤ kInline (nothing allocated), else in buffers of the calling thread that grow
/// once; one TargetMatcher at a time per thread.
class TargetMatcher {
 public:
  static constexpr int kInline = 16;
  explicit TargetMatcher(int n);
  TargetMatcher(const TargetMatcher&) = delete;
  TargetMatcher& operator=(const TargetMatcher&) = delete;

  /// The n targets to fill before match().
  Vec2* targets() { return targets_; }
  Matching match(const Worlds& worlds, int e);

 private:
  int n_;
  Vec2* targets_;
  double *distances_, *clipped_;
  int* column_;
  AssignmentWork work_;
  Vec2 inline_targets_[kInline];
  double inline_distances_[kInline * kInline];
  double inline_reals_[4 * kInline];
  int inline_ints_[5 * kInline];
  char inline_flags_[2 * kInline];
};

/// Options of the scenario (MPE2's defaults).
struct FormationConfig {
  int agents = 4;
  int max_cycles = 25;
  bool continuous_actions = false;
  bool terminate_on_success = false;
};

class FormationScenario final : public Scenario {
 public:
  /// Throws core::Error for fewer than 1 agent or max_cycles < 1.
  explicit FormationScenario(FormationConfig config);

  const FormationConfig& config() const { return config_; }
  std::string name() const override { return "simple_formation_v1"; }
  const WorldSpec& world() const override { return world_; }
  int observation_size(int) const override { return 6; }
  using Scenario::observation_size;
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  void reset(Worlds& worlds, int e, core::Rng& rng) const override;
  void observe(const Worlds& worlds, int e, float* out) const override;
  void reward(const Worlds& worlds, int e, double* out) const override;
  bool terminal(const Worlds& worlds, int e) const override;

  /// Target k of world e's present state (the circle anchored at θ_min).
  Vec2 target(const Worlds& worlds, int e, int k) const;

 private:
  double theta_min(const Worlds& worlds, int e) const;
  Vec2 target_at(const Worlds& worlds, int e, double theta_min, int k) const;
  Matching evaluate(const Worlds& worlds, int e) const;

  FormationConfig config_;
  WorldSpec world_;
};

/// The scenario, shared by the environments that play it.
std::shared_ptr<const FormationScenario> simple_formation(FormationConfig config = {});

class Options;
/// From MPE2's options (N, terminate_on_success, …; registry.h).
std::shared_ptr<const Scenario> make_simple_formation(Options& options);

}  // namespace coral::envs::mpe
