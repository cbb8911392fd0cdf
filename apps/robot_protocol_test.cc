#include "apps/robot_protocol.h"

#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace coral::apps::robot_protocol {
namespace {

using robots::agents::RobotState;

std::string error_of(const std::string& line) {
  try {
    parse_line(line);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProtocol, EveryMessageRoundTrips) {
  const std::vector<Message> messages = {
      Ready{1, "robot1"},
      State{"robot0", RobotState::kToLocation, std::chrono::nanoseconds(1'234'567'891), "g2"},
      State{"robot1", RobotState::kToStation, std::chrono::nanoseconds(0), ""},
      Stats{120, 3, 1, 7, 4}};
  for (const auto& message : messages) {
    const std::string line = to_json_line(message);
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    EXPECT_EQ(parse_line(line), message) << line;
  }
  EXPECT_EQ(to_json_line(Ready{0, "robot0"}), R"({"container":"robot0","kind":"ready","robot":0})");
}

TEST(RobotProtocol, TheDetailMayBeLeftOut) {
  const auto m = parse_line(R"({"kind":"state","agent":"robot0","state":"WAIT","time_ns":5})");
  ASSERT_TRUE(std::holds_alternative<State>(m));
  EXPECT_EQ(std::get<State>(m).state, RobotState::kWait);
  EXPECT_EQ(std::get<State>(m).detail, "");
}

TEST(RobotProtocol, AnUnknownKindNamesTheLineAndTheKinds) {
  const std::string line = R"({"kind":"hello","robot":0})";
  const auto error = error_of(line);
  EXPECT_NE(error.find("a robot process printed \"" + line + "\""), std::string::npos) << error;
  EXPECT_NE(error.find("unknown kind \"hello\" (ready, state or stats)"), std::string::npos)
      << error;
  EXPECT_NE(error_of(R"({"robot":0})").find("has no field \"kind\""), std::string::npos);
}

TEST(RobotProtocol, MalformedJsonNamesTheLine) {
  for (const std::string line : {"ready robot 0 container robot0", R"({"kind":"ready")", ""}) {
    const auto error = error_of(line);
    EXPECT_NE(error.find("\"" + line + "\": not JSON"), std::string::npos) << error;
  }
  EXPECT_NE(error_of("[1,2]").find("not a JSON object"), std::string::npos);
}

TEST(RobotProtocol, AMissingOrMistypedFieldIsNamed) {
  EXPECT_NE(error_of(R"({"kind":"ready","robot":0})").find("has no field \"container\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stats","actions":1,"stale_stops":0,"collisions":0})")
                .find("has no field \"malformed\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"stats","actions":1,"stale_stops":0,"collisions":0,"malformed":0})")
                .find("has no field \"inauthentic\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"ready","robot":"zero","container":"robot0"})")
                .find("robot has the wrong type"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"state","agent":"robot0","state":"DANCING","time_ns":1})")
                .find("unknown robot state \"DANCING\""),
            std::string::npos);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

constexpr std::chrono::milliseconds kLong{60000};  // never reached when the reader is right

TEST(RobotProtocolReader, CountsTheReadyAndSumsTheCounters) {
  std::vector<State> states;
  Reader reader([&](const State& s) { states.push_back(s); });
  reader.take(0, to_json_line(Ready{0, "robot0"}));
  EXPECT_NE(error_of([&] {
              reader.wait_ready(2, std::chrono::milliseconds(0), "tcp://b:1");
            }).find("only 1 of 2 robot processes joined through tcp://b:1"),
            std::string::npos);
  reader.take(1, to_json_line(Ready{1, "robot1"}));
  EXPECT_NO_THROW(reader.wait_ready(2, kLong, "tcp://b:1"));
  const State wait{"robot1", RobotState::kWait, std::chrono::seconds(3), ""};
  reader.take(1, to_json_line(wait));
  reader.take(0, to_json_line(Stats{10, 1, 0, 2, 6}));
  reader.take(1, to_json_line(Stats{5, 0, 1, 3, 1}));
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0], wait);
  EXPECT_EQ(reader.totals(), (Stats{15, 1, 1, 5, 7}));
  EXPECT_NO_THROW(reader.check());
}

TEST(RobotProtocolReader, ALineNotOfTheProtocolIsAnErrorNamingTheRobotAndTheLine) {
  Reader reader({});
  reader.take(0, to_json_line(Ready{0, "robot0"}));
  reader.take(1, "state 1.5 robot1 WAIT");
  reader.take(1, "a second bad line");  // the first error is the one reported
  const auto waited = error_of([&] { reader.wait_ready(2, kLong, "tcp://b:1"); });
  EXPECT_NE(waited.find("robot1's process (coral robot): a robot process printed \"state 1.5 "
                        "robot1 WAIT\": not JSON"),
            std::string::npos)
      << waited;
  EXPECT_EQ(error_of([&] { reader.check(); }), waited);
}

TEST(RobotProtocolReader, AReadyOfAnotherRobotIsAnError) {
  Reader reader({});
  reader.take(1, to_json_line(Ready{0, "robot0"}));
  EXPECT_EQ(error_of([&] { reader.check(); }), "robot1's process (coral robot) says it is robot 0");
}

TEST(RobotProtocolReader, AProcessThatEndsStopsTheWait) {
  Reader reader({});
  reader.take(0, to_json_line(Ready{0, "robot0"}));
  reader.ended(1);
  EXPECT_NE(error_of([&] { reader.wait_ready(2, kLong, "tcp://b:1"); }).find("one exited"),
            std::string::npos);
  EXPECT_NO_THROW(reader.check());  // not a protocol error: the process said why on stderr
}

}  // namespace
}  // namespace coral::apps::robot_protocol
