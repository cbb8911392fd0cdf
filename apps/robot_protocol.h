#pragma once
/// \file
/// What a `coral robot` process tells the `coral demo --mqtt` that started it, on its stdout:
/// one JSON object per line, its "kind" naming the message.
///
///     {"kind":"ready","robot":0,"container":"robot0"}      joined the platform, its agent runs
///     {"kind":"state","agent":"robot0","state":"WAIT","time_ns":1500000000,"detail":"…"}
///                                                           a state change (simulated time)
///     {"kind":"stats","actions":120,"stale_stops":0,"collisions":0,"malformed":0,
///      "inauthentic":0}
///                                                           its counters, as it leaves
///
/// The process prints nothing else there (its log goes to stderr), so a line that is not one of
/// these is an error: `parse_line` throws, and the demo reports it with the robot's name.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <variant>

#include "robots/agents/robot_agent.h"

namespace coral::apps::robot_protocol {

/// The robot process joined the platform and started its agent.
struct Ready {
  int robot = 0;          ///< the robot's index
  std::string container;  ///< its container's name
  bool operator==(const Ready&) const = default;
};

/// Its robot agent changed state.
struct State {
  std::string agent;
  robots::agents::RobotState state = robots::agents::RobotState::kIdle;
  std::chrono::nanoseconds time{0};  ///< simulated time since the mission's start
  std::string detail;                ///< e.g. the landmark it drives to ("" for none)
  bool operator==(const State&) const = default;
};

/// Its counters, printed once as it leaves.
struct Stats {
  std::size_t actions = 0, stale_stops = 0, collisions = 0;
  std::size_t malformed = 0;  ///< camera datagrams its feed could not read
  /// With --camera-key: datagrams its feed ignored as unsigned, forged or replayed.
  std::size_t inauthentic = 0;
  bool operator==(const Stats&) const = default;
};

using Message = std::variant<Ready, State, Stats>;

/// The message as one line of JSON (no newline).
std::string to_json_line(const Message& message);

/// Reads one line; throws `core::Error` naming the line and what is wrong with it (not JSON, no
/// or an unknown "kind", a missing or mistyped field, an unknown robot state).
Message parse_line(const std::string& line);

/// The demo's side: the lines of its robot processes (robot k's from k's reader thread). It
/// counts the ready ones, sums their counters, passes state changes on, and keeps the first line
/// that is not of the protocol — or a "ready" of another robot — as the error, naming the robot.
/// Thread-safe.
class Reader {
 public:
  /// `on_state` gets each state change, on the thread that took its line.
  explicit Reader(std::function<void(const State&)> on_state) : on_state_(std::move(on_state)) {}

  /// One line of robot `robot`'s process.
  void take(std::size_t robot, const std::string& line);
  /// Robot `robot`'s process closed its stdout (it left or died).
  void ended(std::size_t robot);

  /// Waits until `robots` processes are ready; throws `core::Error` as soon as one ended or a line
  /// was not of the protocol (that error), or after `timeout` (naming `broker`, which they join).
  void wait_ready(std::size_t robots, std::chrono::milliseconds timeout, const std::string& broker);
  /// Throws the first protocol error, if there was one.
  void check() const;
  /// The sum of the counters the processes printed as they left.
  Stats totals() const;

 private:
  void fail(const std::string& why);

  std::function<void(const State&)> on_state_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t ready_ = 0, ended_ = 0;
  Stats totals_;
  std::string error_;
};

}  // namespace coral::apps::robot_protocol
