#pragma once
/// \file
/// The arena at fleet scale (issue 15): E arenas of N robots stepped together, with goals drawn
/// per episode, and goal-conditioned local observations of a fixed size, so that one shared
/// network drives any N.
///
/// The world is the thesis' arena (thesis §5.1, SPEC §4): integer positions 1…side (400), moves
/// of 4 units along +x, +y, −x, −y (actions 0–3, the thesis' order; a move that would leave the
/// arena is not made), plus action 4, stay (a robot must be able to hold its goal). Robots move
/// together. Rewards are the thesis' arena rewards, per robot: −0.1 every step; −1000 for each
/// robot closer than 10 to another after the move (the episode ends: a collision); +100 to every
/// robot when the task is done (the episode ends: a success); the episode is cut at max_steps.
///
/// Tasks:
///  - kAny (coverage): done when every goal has a robot within < 5 of it. A robot observes its
///    own position and the relative positions of its k nearest goals and k nearest robots. With
///    `free_goals` (off by default) the goals another robot claims are left out of the k nearest:
///    a robot claims its nearest goal if it is within 2 × collision_distance (so one goal at
///    most), and of several claiming one goal the nearest keeps it (ties by index). A robot sees
///    the goals still to be covered and the one it holds, and of two robots the shield holds
///    apart in front of one goal, the farther turns to another.
///  - kAssigned: each robot is told its goal (at reset, the assignment of the episode's goals
///    that minimizes the total distance, core/assignment.h; on the platform, the broker's);
///    done when every robot is within < 5 of its own goal. A robot observes its position, its
///    goal relative to it, then its k nearest robots.
/// Observation (floats, lengths divided by the side): [x, y], then for kAssigned [gx − x, gy − y],
/// then k triples (dx, dy, 1) per goal (kAny) and per robot, nearest first (ties by index), with
/// (0, 0, 0) where there are fewer than k. The robots' (dx, dy) are divided by neighbour_scale
/// instead (default 40, four collision distances) and clipped to [−1, 1]: what matters of another
/// robot is its place within a few moves, which divided by the side would be a few hundredths
/// (neighbour_scale = 0 divides them by the side, unclipped, like the goals). With goal_scale > 0
/// (off by default) each goal entry — the own goal's pair, each goal triple — is followed by its
/// (dx, dy) divided by goal_scale and clipped to [−1, 1] ((0, 0) for an absent goal): the last
/// moves onto a goal, a few units, then read in whole numbers rather than in hundredths.
///
/// Goals are drawn uniformly in [margin, side − margin]² at least goal_spacing apart; starts
/// likewise at least start_spacing apart and not within the success distance of a goal.
/// Optional shaping (`shaping`, off by default: the thesis' rewards): potential-based (Ng,
/// Harada & Russell 1999), F = γ·Φ(s′) − Φ(s) with Φ = 0 at an episode's end, which leaves the
/// optimal policies unchanged; Φ = −(0.1 / move)·(distance to the own goal) for kAssigned and
/// −(0.1 / move)·(mean over goals of the distance to the nearest robot) for kAny, so a move
/// straight toward the goal earns about what a step costs; `shaping_scale` multiplies Φ (10: a
/// move toward the goal earns ten steps' cost, a signal a collision's −1000 does not drown).
///
/// Optional shield (`shield`, off by default; Alshiekh et al. 2018, "Safe Reinforcement Learning
/// via Shielding"): a move is made only if it ends at least collision_distance + move from every
/// other robot's position before the step; otherwise the robot stays. Staying is always allowed,
/// so if every robot keeps the rule no two ever come closer than collision_distance (a robot
/// that moves ends ≥ c + m from where the other was, and the other moved at most m), and starts
/// are start_spacing ≥ collision_distance apart: with the shield there are no collisions. The
/// rule reads only positions within c + m, what a robot's camera fix and its neighbours' give it
/// on the platform. It needs goal_spacing ≥ 2 × success_distance + collision_distance + move, so
/// that a robot holding its goal never bars the last move onto the next goal.
///
/// Reproducible: environment e draws from its own stream (seed, "fleet", e). Finished episodes
/// restart in the same step (the observations returned are the new episode's).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/assignment.h"
#include "core/json.h"
#include "core/rng.h"

namespace coral::envs::fleet {

enum class Task { kAny, kAssigned };
/// "any" or "assigned"; throws core::Error naming the alternatives.
Task task_from_name(const std::string& name);
std::string task_name(Task task);

struct FleetConfig {
  Task task = Task::kAny;
  int robots = 8;
  int side = 400;
  int move = 4;
  int neighbours = 4;           ///< k
  double neighbour_scale = 40;  ///< the robots' relative positions ÷ this, clipped (0: ÷ side)
  double goal_scale = 0;  ///< > 0: each goal's relative position also ÷ this, clipped (see above)
  double goal_spacing = 24;  ///< 2 × success_distance + collision_distance + move (the shield's)
  double start_spacing = 20;
  double margin = 10;
  double step_reward = -0.1;
  double success_reward = 100;
  double collision_reward = -1000;
  double success_distance = 5;     ///< within < this of a goal
  double collision_distance = 10;  ///< closer than this to another robot
  int max_steps = 3000;
  bool shield = false;
  bool free_goals = false;  ///< kAny: goals another robot claims are left out of the k nearest
  bool shaping = false;
  double shaping_gamma = 0.99;
  double shaping_scale = 1;  ///< Φ × this (any positive scale keeps the optimal policies)

  static constexpr int kActions = 5;
  int observation_size() const {
    const int local = goal_scale > 0 ? 2 : 0;
    return 2 + (task == Task::kAssigned ? 2 + local : (3 + local) * neighbours) + 3 * neighbours;
  }
  /// Throws core::Error naming the field that is wrong (and why the goals or starts could not
  /// be placed, when the arena is too crowded for the spacing).
  void validate() const;
  core::Json to_json() const;
  /// The inverse of to_json (a policy file's "env" config); throws core::Error naming `source`
  /// and the field that is missing or mistyped, or the field validate() refuses. Fields absent
  /// from files written before they existed take their defaults (shield, shaping_scale).
  static FleetConfig from_json(const core::Json& json, const std::string& source);
};

/// How an episode ended.
enum class Outcome : std::uint8_t { kRunning = 0, kSuccess = 1, kCollision = 2, kTimeout = 3 };

/// Caller-owned buffers of one batch step.
struct FleetStep {
  std::span<float> observations;  ///< [env][robot][observation_size]
  std::span<float> rewards;       ///< [env][robot]
  std::span<std::uint8_t> ends;   ///< [env]: 1 where an episode ended in this step
  std::span<Outcome> outcomes;    ///< [env]: how it ended (kRunning where it did not)
  std::span<int> lengths;         ///< [env]: the ended episode's steps (0 where it did not)
  /// [env][robot][observation_size]: where an episode ended, its last observation (before the
  /// next episode's first goes to `observations`); empty: not written.
  std::span<float> final_observations = {};
  /// [env][kTeamFeatures]: where an episode ended, its last team features; empty: not written.
  std::span<float> final_team_features = {};
};

class FleetBatch {
 public:
  FleetBatch(FleetConfig config, int envs, std::uint64_t seed);

  const FleetConfig& config() const { return config_; }
  int envs() const { return envs_; }
  int robots() const { return config_.robots; }
  int observation_size() const { return config_.observation_size(); }

  /// Starts every environment's first episode; writes the observations.
  void reset(std::span<float> observations);
  /// One step of every environment (actions [env][robot] in 0…4); throws core::Error naming
  /// the environment and robot of an action out of range, before anything moves.
  void step(std::span<const int> actions, const FleetStep& out);

  /// Environment e's robots' and goals' positions ([robot] x, then y), and robot i's goal
  /// (kAssigned).
  std::span<const int> robot_x(int e) const { return span_of(rx_, e); }
  std::span<const int> robot_y(int e) const { return span_of(ry_, e); }
  std::span<const int> goal_x(int e) const { return span_of(gx_, e); }
  std::span<const int> goal_y(int e) const { return span_of(gy_, e); }
  std::span<const int> goal_of(int e) const { return span_of(goal_of_, e); }
  int steps(int e) const { return steps_[static_cast<std::size_t>(e)]; }

  /// Environment e's team state in kTeamFeatures numbers, the same count for any N and the same
  /// for any order of the robots (a centralized critic's global input, algos/marl/fleet_ppo.h):
  /// the episode's elapsed fraction of max_steps; the fraction of goals covered (kAny) or of
  /// robots on their own goal (kAssigned); the mean distance of a goal to its nearest robot
  /// (kAny) or of a robot to its goal (kAssigned) and the smallest distance between two robots,
  /// both over the side and capped at 1; the fraction of robots within 2 × collision_distance of
  /// another.
  static constexpr int kTeamFeatures = 5;
  void team_features(int e, std::span<float> out) const;

  /// Places environment e's robots and goals (tests, evaluation from chosen layouts); goal_of
  /// is recomputed for kAssigned. Writes e's observations into `observations` (its n rows).
  void set_layout(int e, std::span<const int> xs, std::span<const int> ys,
                  std::span<const int> goal_xs, std::span<const int> goal_ys,
                  std::span<float> observations);

 private:
  std::span<const int> span_of(const std::vector<int>& v, int e) const {
    return std::span<const int>(v).subspan(static_cast<std::size_t>(e) * config_.robots,
                                           static_cast<std::size_t>(config_.robots));
  }
  // Environment e's robots' places, goals, and each robot's goal (kAssigned), in place.
  struct Layout {
    const int *x, *y, *gx, *gy, *goal_of;
  };
  Layout layout(int e) const;
  void new_episode(int e);
  void assign(int e);
  void observe(int e, float* out);
  double potential(int e) const;
  bool done(int e) const;

  FleetConfig config_;
  int envs_;
  std::vector<core::Rng> rngs_;
  std::vector<int> rx_, ry_, gx_, gy_, goal_of_, steps_;
  std::vector<double> potential_;
  core::AssignmentSolver solver_;
  std::vector<double> costs_;
  std::vector<int> order_, nx_, ny_;
  std::vector<double> dist_;
  std::vector<std::uint8_t> hit_;
  std::vector<int> claimant_;  // free_goals: per goal, the robot that claims it (or −1)
};

}  // namespace coral::envs::fleet
