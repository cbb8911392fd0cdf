#include "apps/robot_protocol.h"

#include "apps/registry.h"
#include "core/error.h"
#include "core/json.h"

namespace coral::apps::robot_protocol {
namespace {

using robots::agents::RobotState;

/// Where a field's error points: "the message" (the line is named by parse_line).
const std::string kContext = "the message";

RobotState state_named(const std::string& name) {
  for (RobotState s :
       {RobotState::kIdle, RobotState::kToLocation, RobotState::kWait, RobotState::kInform,
        RobotState::kToStation, RobotState::kToGoal, RobotState::kHolding})
    if (name == robots::agents::to_string(s)) return s;
  throw core::Error("unknown robot state \"" + name + "\"",
                    "IDLE, TO_LOCATION, WAIT, INFORM, TO_STATION, TO_GOAL or HOLDING");
}

Message read_ready(const core::Json& j) {
  return Ready{core::get_field<int>(j, "robot", kContext),
               core::get_field<std::string>(j, "container", kContext)};
}

Message read_state(const core::Json& j) {
  return State{core::get_field<std::string>(j, "agent", kContext),
               state_named(core::get_field<std::string>(j, "state", kContext)),
               std::chrono::nanoseconds(core::get_field<std::int64_t>(j, "time_ns", kContext)),
               core::get_field_or<std::string>(j, "detail", kContext, "")};
}

Message read_stats(const core::Json& j) {
  return Stats{core::get_field<std::size_t>(j, "actions", kContext),
               core::get_field<std::size_t>(j, "stale_stops", kContext),
               core::get_field<std::size_t>(j, "collisions", kContext),
               core::get_field<std::size_t>(j, "malformed", kContext),
               core::get_field<std::size_t>(j, "inauthentic", kContext)};
}

/// The message kinds and their readers.
const Registry<Message (*)(const core::Json&)>& kinds() {
  static const Registry<Message (*)(const core::Json&)> table(
      "kind", {{"ready", "joined", &read_ready},
               {"state", "a state change", &read_state},
               {"stats", "the counters", &read_stats}});
  return table;
}

core::Json to_json(const Ready& m) {
  return {{"kind", "ready"}, {"robot", m.robot}, {"container", m.container}};
}

core::Json to_json(const State& m) {
  return {{"kind", "state"},
          {"agent", m.agent},
          {"state", robots::agents::to_string(m.state)},
          {"time_ns", static_cast<std::int64_t>(m.time.count())},
          {"detail", m.detail}};
}

core::Json to_json(const Stats& m) {
  return {{"kind", "stats"},
          {"actions", m.actions},
          {"stale_stops", m.stale_stops},
          {"collisions", m.collisions},
          {"malformed", m.malformed},
          {"inauthentic", m.inauthentic}};
}

}  // namespace

std::string to_json_line(const Message& message) {
  return std::visit([](const auto& m) { return to_json(m).dump(); }, message);
}

Message parse_line(const std::string& line) {
  const std::string what = "a robot process printed \"" + line + "\"";
  core::Json j;
  try {
    j = core::Json::parse(line);
  } catch (const core::Json::parse_error& e) {
    throw core::Error(what + ": not JSON (" + e.what() + ")",
                      "every line of a robot process is one JSON message");
  }
  try {
    if (!j.is_object()) throw core::Error("not a JSON object");
    return kinds().at(core::get_field<std::string>(j, "kind", kContext))(j);
  } catch (const core::Error& e) {
    throw core::Error(what + ": " + e.what());
  }
}

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

void Reader::take(std::size_t robot, const std::string& line) {
  const std::string who = "robot" + std::to_string(robot) + "'s process (coral robot)";
  Message message;
  try {
    message = parse_line(line);
  } catch (const core::Error& e) {
    fail(who + ": " + e.what());
    return;
  }
  std::visit(Overloaded{[&](const Ready& m) {
                          if (m.robot != static_cast<int>(robot))
                            return fail(who + " says it is robot " + std::to_string(m.robot));
                          std::lock_guard lock(mutex_);
                          ++ready_;
                          changed_.notify_all();
                        },
                        [&](const State& m) {
                          if (on_state_) on_state_(m);
                        },
                        [&](const Stats& m) {
                          std::lock_guard lock(mutex_);
                          totals_.actions += m.actions;
                          totals_.stale_stops += m.stale_stops;
                          totals_.collisions += m.collisions;
                          totals_.malformed += m.malformed;
                          totals_.inauthentic += m.inauthentic;
                        }},
             message);
}

void Reader::ended(std::size_t) {
  std::lock_guard lock(mutex_);
  ++ended_;
  changed_.notify_all();
}

void Reader::wait_ready(std::size_t robots, std::chrono::milliseconds timeout,
                        const std::string& broker) {
  std::unique_lock lock(mutex_);
  const bool done = changed_.wait_for(
      lock, timeout, [&] { return ready_ >= robots || ended_ > 0 || !error_.empty(); });
  if (!error_.empty()) throw core::Error(error_);
  if (!done || ended_ > 0)
    throw core::Error(
        "only " + std::to_string(ready_) + " of " + std::to_string(robots) +
        " robot processes joined through " + broker +
        (ended_ ? " (one exited; see its error above)"
                : " within " +
                      std::to_string(
                          std::chrono::duration_cast<std::chrono::seconds>(timeout).count()) +
                      " s"));
}

void Reader::check() const {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw core::Error(error_);
}

Stats Reader::totals() const {
  std::lock_guard lock(mutex_);
  return totals_;
}

void Reader::fail(const std::string& why) {
  std::lock_guard lock(mutex_);
  if (error_.empty()) error_ = why;
  changed_.notify_all();
}

}  // namespace coral::apps::robot_protocol
