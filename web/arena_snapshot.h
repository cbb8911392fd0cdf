#pragma once
/// \file
/// What the dashboard's arena view draws: one frame of robots (position, heading, the state of
/// each robot's agent), goals and the arena's bounds, in arena units (the thesis' arena is
/// 400 × 400, y up).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coral::web {

/// One robot in a frame.
struct ArenaRobot {
  /// Stable id, e.g. "robot-1"; the page keeps each robot's trail by it.
  std::string id;
  double x = 0;
  double y = 0;
  /// Heading in degrees (0 = +x, counter-clockwise), when known.
  std::optional<double> heading_degrees;
  /// The state of the robot's agent, e.g. "IDLE", "TO_LOCATION" (SPEC §6.1).
  std::string state;
  /// The robot agent's name, when there is one.
  std::string agent;
  /// CSS colour of its marker (e.g. "#2e7d32"); empty = the page picks one.
  std::string color;
  /// The id of the goal it was allocated (the fleet's Contract Net), if any; the page draws a
  /// line to it.
  std::string goal;
  /// It took over that goal from a robot that was lost (the page marks both).
  bool took_over = false;
};

/// A goal (landmark or station).
struct ArenaGoal {
  std::string id;
  double x = 0;
  double y = 0;
  /// Success radius (SPEC §4: within distance < 5).
  double radius = 5;
  /// Whether a robot covers it now.
  bool covered = false;
};

/// The rectangle robots move in.
struct ArenaBounds {
  double min_x = 0;
  double min_y = 0;
  double max_x = 400;
  double max_y = 400;
};

/// One frame of the arena.
struct ArenaSnapshot {
  std::vector<ArenaRobot> robots;
  std::vector<ArenaGoal> goals;
  ArenaBounds bounds;
  /// What is shown, e.g. "to landmarks" or "showcase scene".
  std::string title;
};

/// `{"title", "bounds": {...}, "robots": [...], "goals": [...]}`.
nlohmann::json to_json(const ArenaSnapshot& snapshot);

}  // namespace coral::web
