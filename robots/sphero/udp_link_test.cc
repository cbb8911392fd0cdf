// The Sphero link over UDP: a robot agent's link in one place, the simulated robot in another,
// real datagrams on loopback between them.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "robots/camera/udp.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/udp_link.h"

namespace coral::robots::sphero {
namespace {

using sim::milliseconds;

TEST(UdpSpheroLink, DrivesASimulatedRobotOverDatagrams) {
  sim::ScaledSteadyClock clock(1.0);
  sim::RobotSimulator simulator({}, {{100, 100}});
  SimulatedLinkConfig config;
  config.link.command_interval = milliseconds(50);
  SimulatedSpheroLink robot(simulator, 0, clock, config);
  const std::uint16_t reply_port = camera::free_udp_port();  // the agent's link listens there
  UdpRobotServer server(robot, 0, "127.0.0.1", reply_port);
  UdpSpheroLink link("127.0.0.1", server.command_port(), reply_port, clock, config.link);
  EXPECT_EQ(link.reply_port(), reply_port);

  const Response pong = link.request(ping(), milliseconds(2000));
  EXPECT_EQ(pong.mrsp, 0);
  EXPECT_EQ(pong.seq, 0);
  Bytes long_data(30, 0xAB);
  EXPECT_EQ(link.request(raw(0x02, 0x77, long_data), milliseconds(2000)).mrsp, 0x04)
      << "a 37-byte command in two datagrams, reassembled; unknown: EBAD_CMD";
  const sim::Vec2 before = simulator.state(0).position;
  link.send(roll(20, 90));
  link.send(stop());
  link.request(ping(), milliseconds(2000));  // after the stop was executed
  const sim::Vec2 after = simulator.state(0).position;
  EXPECT_GT(std::hypot(after.x - before.x, after.y - before.y), 0.5) << "the robot rolled";
  EXPECT_EQ(robot.received_commands().size(), 5u);

  // Garbage on either port is counted, never fatal.
  camera::UdpSender to_server("127.0.0.1", server.command_port());
  const std::uint8_t junk[] = {0xFF, 0xFF, 0x00, 0x01, 0x07, 0x02, 0x00, 0x00};  // bad checksum
  to_server.send(junk);
  camera::UdpSender to_agent("127.0.0.1", link.reply_port());
  const std::uint8_t junk_reply[] = {0xFF, 0xFF, 0x00, 0x05, 0x01, 0x00};  // bad checksum
  to_agent.send(junk_reply);
  auto answer = link.receive(milliseconds(300));  // the robot's ECHKSUM for the junk command
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(link.request(ping(), milliseconds(2000)).mrsp, 0);
  EXPECT_EQ(robot.malformed(), 1u);
  EXPECT_EQ(link.malformed(), 1u);
}

}  // namespace
}  // namespace coral::robots::sphero
