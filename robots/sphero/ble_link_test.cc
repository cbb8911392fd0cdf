// The BLE link against a stand-in BlueZ on a private D-Bus bus (never the system bus).

#include <gtest/gtest.h>

#include "core/error.h"
#include "robots/sphero/ble_link.h"
#include "robots/sphero/ble_standin.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/describe.h"

namespace coral::robots::sphero {
namespace {

TEST(BleLink, UnlocksThenTalksToASprkPlus) {
  testing::PrivateBus bus;
  testing::FakeBluezSprk robot(bus.address());
  sim::ScaledSteadyClock clock;
  BleConfig config;
  config.bus_address = bus.address();
  config.device_path = robot.device_path();
  config.connect_timeout = std::chrono::milliseconds(5000);
  config.link.command_interval = sim::milliseconds(10);  // keep the test short
  BleSpheroLink link(clock, config);
  EXPECT_TRUE(robot.connected());
  EXPECT_TRUE(robot.notifying());
  EXPECT_EQ(link.characteristic_path("a1"), robot.device_path() + "/service000c/char0");

  const Response pong = link.request(ping(), sim::milliseconds(3000));
  EXPECT_EQ(pong.mrsp, 0);
  EXPECT_EQ(pong.seq, 0);
  const Response power = link.request(get_power_state(), sim::milliseconds(3000));
  EXPECT_EQ(describe_json(power, ResponseKind::kPowerState)["payload"]["state"], "OK");
  EXPECT_EQ(link.request(roll(20, 90), sim::milliseconds(3000)).seq, 2);
  // A 30-byte command goes out as two writes (20 + 17 bytes) and is still understood.
  EXPECT_EQ(link.request(raw(0x02, 0x99, Bytes(30, 0x55)), sim::milliseconds(3000)).mrsp, 0x04);
  // An asynchronous message from the robot reaches receive().
  robot.notify(encode(AsyncMessage{0x01, {0x03}}));
  std::optional<Message> m = link.receive(sim::milliseconds(3000));
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(std::get<AsyncMessage>(*m).id, 0x01);

  const std::vector<testing::GattWrite> writes = robot.writes();
  ASSERT_EQ(writes.size(), 3u + 3u + 2u);
  EXPECT_EQ(writes[0].characteristic, "bd");
  EXPECT_EQ(std::string(writes[0].value.begin(), writes[0].value.end()), "011i3");
  EXPECT_EQ(writes[1].characteristic, "b2");
  EXPECT_EQ(writes[1].value, std::vector<std::uint8_t>{7});
  EXPECT_EQ(writes[2].characteristic, "bf");
  EXPECT_EQ(writes[2].value, std::vector<std::uint8_t>{1});
  EXPECT_EQ(to_hex(writes[3].value), "FF FF 00 01 00 01 FD");
  EXPECT_EQ(writes[3].characteristic, "a1");
  EXPECT_EQ(to_hex(writes[5].value), to_hex(encode(Command{0xFF, 2, 0x30, 2, {20, 0, 90, 1}})));
  EXPECT_EQ(writes[6].value.size(), 20u);
  EXPECT_EQ(writes[7].value.size(), 17u);
  EXPECT_EQ(link.malformed(), 0u);
}

TEST(BleLink, MissingDeviceIsAClearError) {
  testing::PrivateBus bus;
  testing::FakeBluezSprk robot(bus.address());
  sim::ScaledSteadyClock clock;
  BleConfig config;
  config.bus_address = bus.address();
  config.device_path = "/org/bluez/hci0/dev_00_00_00_00_00_00";
  try {
    BleSpheroLink link(clock, config);
    FAIL() << "connected to a device that does not exist";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("dev_00_00_00_00_00_00"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coral::robots::sphero
