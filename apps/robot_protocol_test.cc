#include "apps/robot_protocol.h"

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
      Stats{120, 3, 1, 7}};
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
  EXPECT_NE(error_of(R"({"kind":"ready","robot":"zero","container":"robot0"})")
                .find("robot has the wrong type"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"kind":"state","agent":"robot0","state":"DANCING","time_ns":1})")
                .find("unknown robot state \"DANCING\""),
            std::string::npos);
}

}  // namespace
}  // namespace coral::apps::robot_protocol
