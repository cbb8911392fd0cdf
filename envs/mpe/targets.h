#pragma once
/// \file
/// What MPE2's simple_formation_v1 and simple_line_v1 share (simple_formation.h, simple_line.h):
/// agents matched to as many targets, exactly as MPE2 matches them (scipy 1.10.1's
/// linear_sum_assignment, numpy's sum), the shared reward −mean(clip(d, 0, 2)) of the matched
/// distances through MPE2's global term with local_ratio 0 (g·(1 − 0) + 0.0·0, so −0.0 becomes
/// +0.0), and terminate_on_success when every matched distance is < 0.05. A scenario of this kind
/// says only where the targets are (TargetScenario::targets).

#include <vector>

#include "envs/mpe/scenario.h"

namespace coral::envs::mpe {

/// Scratch of the assignment for n × n costs (9 arrays of n entries; see assign_like_scipy).
struct AssignmentWork {
  double *u, *v, *shortest;
  int *path, *col_of_row, *row_of_col, *remaining;
  char *row_seen, *col_seen;
};

/// scipy 1.10.1's `linear_sum_assignment` for a square table, number for number: for n ≤ 4 every
/// assignment is tried and a clear optimum (the second best more than 1e-9 of the costs worse)
/// returned; otherwise, and for larger tables, assign_by_augmenting_paths. Writes the column of
/// each row (n entries) for the n × n row-major costs; throws core::Error for a NaN or infinite
/// cost that leaves no finite assignment.
void assign_like_scipy(const double* costs, int n, int* column_of_row, const AssignmentWork& work);

/// scipy 1.10.1's own method, step for step: the shortest
/// augmenting path method of Crouse (2016) as scipy implements it, rows in order, the columns
/// still to scan kept in scipy's order (reverse, a scanned one replaced by the last), the reduced
/// cost minVal + c − u_i − v_j evaluated left to right, ties going to an unassigned column, and no
/// shift of the costs; so that among equal or nearly equal optima it picks scipy's. Checked
/// against scipy on 90 000 tables (random, small integers, many ties, constant, the scenarios').
void assign_by_augmenting_paths(const double* costs, int n, int* column_of_row,
                                const AssignmentWork& work);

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

/// The options of a target scenario (MPE2's defaults).
struct TargetsConfig {
  int agents = 4;
  int max_cycles = 25;
  bool continuous_actions = false;
  bool terminate_on_success = false;
};

class Options;
/// N, max_cycles, continuous_actions and terminate_on_success from MPE2's options.
TargetsConfig read_targets_config(Options& options);

/// A scenario whose agents go to as many targets: its reward and termination.
class TargetScenario : public Scenario {
 public:
  const TargetsConfig& config() const { return config_; }
  int max_cycles() const override { return config_.max_cycles; }
  bool continuous_actions() const override { return config_.continuous_actions; }
  /// Every agent's target in world e's present state (agents() points).
  virtual void targets(const Worlds& worlds, int e, Vec2* out) const = 0;
  /// Each agent's velocity, position, then each landmark − position (MPE2's observation of both).
  int observation_size(int) const final { return 4 + 2 * landmarks(); }
  using Scenario::observation_size;
  void observe(const Worlds& worlds, int e, float* out) const final;
  void reward(const Worlds& worlds, int e, double* out) const final;
  bool terminal(const Worlds& worlds, int e) const final;

 protected:
  /// Throws core::Error naming `scenario` for fewer than 1 agent or max_cycles < 1.
  TargetScenario(TargetsConfig config, const char* scenario);

  int landmarks() const { return static_cast<int>(world().entities.size()) - config_.agents; }

  TargetsConfig config_;

 private:
  Matching evaluate(const Worlds& worlds, int e) const;
};

}  // namespace coral::envs::mpe
