// The simulated Sphero link: numbering, pacing, framing, responses, motion and collision messages.

#include <gtest/gtest.h>

#include "core/error.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/describe.h"
#include "robots/sphero/simulated_link.h"

namespace coral::robots::sphero {
namespace {

using sim::milliseconds;

TEST(SimulatedLink, AnswersLikeASprkPlus) {
  sim::VirtualClock clock;
  sim::RobotSimulator simulator({}, {{100, 100}});
  SimulatedSpheroLink link(simulator, 0, clock);
  const Response pong = link.request(ping());
  EXPECT_EQ(pong.mrsp, 0);
  EXPECT_EQ(pong.seq, 0);
  const Response v = link.request(version());
  EXPECT_EQ(v.seq, 1);
  EXPECT_EQ(describe_json(v, ResponseKind::kVersion)["payload"]["model"], 7);
  const Response p = link.request(get_power_state());
  EXPECT_EQ(describe_json(p, ResponseKind::kPowerState)["payload"]["battery_volts"], 4.1);
  EXPECT_EQ(link.request(raw(0x02, 0x77)).mrsp, 0x04) << "unknown command: EBAD_CMD";
  Command quiet = set_back_led(255);
  quiet.sop2 = 0xFE;  // no answer wanted
  link.send(quiet);
  EXPECT_FALSE(link.receive(milliseconds(100)).has_value());
  EXPECT_THROW(link.request(quiet), core::Error);
  EXPECT_EQ(link.received_commands().size(), 5u)
      << "a request that wants no answer is refused before it is sent";
}

TEST(SimulatedLink, PacesCommandsAndSplitsWrites) {
  sim::VirtualClock clock;
  sim::RobotSimulator simulator({}, {{100, 100}});
  SimulatedSpheroLink link(simulator, 0, clock);
  link.send(ping());
  const sim::SimTime first = clock.now();
  link.send(ping());
  EXPECT_EQ(clock.now() - first, milliseconds(60));
  Bytes long_data(30, 0xAB);
  link.send(raw(0x02, 0x40, long_data));  // 37 bytes: two writes of 20 and one of 17... reassembled
  const auto received = link.received_commands();
  ASSERT_EQ(received.size(), 3u);
  EXPECT_EQ(received[2].data, long_data);
  EXPECT_EQ(received[2].seq, 2);
  EXPECT_EQ(link.malformed(), 0u);
}

TEST(SimulatedLink, ThesisActionThroughTheLink) {
  sim::VirtualClock clock;
  sim::RobotSimulator simulator({}, {{100, 100}});
  SimulatedLinkConfig config;
  config.link.command_interval = milliseconds(50);  // roll, then stop 50 ms later, as the thesis
  SimulatedSpheroLink link(simulator, 0, clock, config);
  link.send(roll(20, sim::heading_for_action(1)));
  link.send(stop());
  clock.sleep_for(milliseconds(300));
  simulator.advance_to(clock.now());
  EXPECT_NEAR(simulator.state(0).position.y, 104.0, 0.05);
  EXPECT_NEAR(simulator.state(0).position.x, 100.0, 1e-9);
  // With the default 60 ms pacing the stop comes 10 ms later and the robot goes a bit further.
  SimulatedSpheroLink paced(simulator, 0, clock);
  paced.send(roll(20, 180));
  paced.send(stop());
  clock.sleep_for(milliseconds(300));
  simulator.advance_to(clock.now());
  EXPECT_NEAR(simulator.state(0).position.x, 100.0 - 4.0 * 60 / 50, 0.1);
}

TEST(SimulatedLink, ContactArrivesAsCollisionMessage) {
  sim::VirtualClock clock;
  sim::RobotSimulator simulator({}, {{100, 200}, {130, 200}});
  SimulatedSpheroLink a(simulator, 0, clock), b(simulator, 1, clock);
  EXPECT_EQ(a.request(roll(60, 0)).mrsp, 0);
  EXPECT_EQ(b.request(roll(60, 180)).mrsp, 0);
  std::optional<Message> m = a.receive(milliseconds(500));
  ASSERT_TRUE(m.has_value());
  const auto* async = std::get_if<AsyncMessage>(&*m);
  ASSERT_NE(async, nullptr);
  EXPECT_EQ(async->id, 0x07);
  const CollisionReport report = parse_collision(async->data);
  EXPECT_GT(report.speed, 0);
  EXPECT_LT(report.timestamp_ms, 500u);
  ASSERT_TRUE(b.receive(milliseconds(10)).has_value());
}

}  // namespace
}  // namespace coral::robots::sphero
