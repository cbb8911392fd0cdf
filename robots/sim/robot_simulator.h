#pragma once
/// \file
/// A rolling-robot simulator for N Sphero-like robots in the arena (SPEC §4, §6): each robot's
/// velocity approaches the commanded one with a bounded acceleration while it rolls, friction
/// brings it to rest after a stop, and robots are discs that cannot overlap (contacts are
/// resolved, detected and reported). The speed scale is set, unless given, so that the thesis'
/// action — roll(20) for 50 ms, then stop — moves a robot 4 units, the learning model's move.
///
/// Time advances in fixed steps (1 ms by default) when `advance_to` is called, so the same
/// commands at the same times give bit-identical trajectories. All members are thread-safe.

#include <cstdint>
#include <functional>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "robots/sim/clock.h"
#include "robots/sim/geometry.h"

namespace coral::robots::sim {

/// Physical constants of the simulation, in arena units and seconds.
struct SimulatorConfig {
  double width = 400.0, height = 400.0;  ///< robot centres stay in [0, width] × [0, height]
  double radius = 5.0;  ///< robots touch at a distance of 10, the arena's collision distance
  double acceleration = 4000.0;  ///< units/s² towards the commanded velocity while rolling
  double friction = 4000.0;      ///< units/s² of deceleration when stopped
  double speed_scale = 0.0;      ///< units/s per Sphero speed unit; 0 = calibrate (below)
  SimTime step = milliseconds(1);
  /// Calibration: roll(reference_speed) for reference_duration, then stop, moves
  /// reference_distance.
  int reference_speed = 20;
  SimTime reference_duration = milliseconds(50);
  double reference_distance = 4.0;
};

/// One robot's state.
struct RobotState {
  Vec2 position, velocity;
  int speed = 0;    ///< commanded Sphero speed (0..255)
  int heading = 0;  ///< commanded heading (degrees)
  bool rolling = false;
};

/// Two robots that touched (the start of a contact; a lasting contact is reported once).
struct Contact {
  SimTime time{0};
  int first = 0, second = 0;   ///< robot indices, first < second
  Vec2 point;                  ///< midpoint between the centres
  double closing_speed = 0.0;  ///< relative speed along the line of centres (units/s)
};

/// The simulated robots.
class RobotSimulator {
 public:
  /// Robots at `starts`; throws `core::Error` for an invalid configuration or overlapping starts.
  explicit RobotSimulator(const SimulatorConfig& config = {}, const std::vector<Vec2>& starts = {});

  /// Adds a robot at `position`; returns its index.
  int add_robot(Vec2 position);
  int robot_count() const;

  /// Integrates up to `t` (whole steps); earlier times are ignored.
  void advance_to(SimTime t);
  /// The time the simulation has reached.
  SimTime time() const;

  /// Roll command (Sphero roll with state go): advances to `at`, then drives `robot` at `speed`
  /// (0..255; 0 brakes) towards `heading` degrees. Throws `core::Error` for a bad robot index.
  void roll(int robot, int speed, int heading, SimTime at);
  /// Stop (roll with state 0): advances to `at`, then lets friction stop `robot`.
  void stop(int robot, SimTime at);
  /// Puts `robot` at rest at `position` (test set-up, resets after a mission).
  void place(int robot, Vec2 position);

  /// The state of `robot` now.
  RobotState state(int robot) const;
  /// Every contact so far, in time order.
  std::vector<Contact> contacts() const;
  /// Calls `listener` (under the simulator's lock: do not call back into it) for each new contact.
  void on_contact(std::function<void(const Contact&)> listener);

  /// The speed scale in use (units/s per speed unit).
  double speed_scale() const { return config_.speed_scale; }
  const SimulatorConfig& config() const { return config_; }

  /// How far the reference action moves a robot with `config` and `speed_scale` (no walls, alone).
  static double reference_displacement(const SimulatorConfig& config, double speed_scale);

 private:
  void check_index(int robot) const;
  void step_locked();
  static void integrate(const SimulatorConfig& c, RobotState& r, double dt);

  SimulatorConfig config_;
  mutable std::mutex mutex_;
  std::vector<RobotState> robots_;
  std::set<std::pair<int, int>> touching_;
  std::vector<Contact> contacts_;
  std::vector<std::function<void(const Contact&)>> listeners_;
  SimTime time_{0};
};

}  // namespace coral::robots::sim
