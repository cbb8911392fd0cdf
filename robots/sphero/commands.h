#pragma once
/// \file
/// Builders for the Sphero API v1 commands coral uses, with the argument conventions and defaults
/// of the official Orbotix JavaScript SDK (npm `sphero` 0.9.2): multi-byte fields most significant
/// byte first, roll's state defaults to 1 (go), an RGB LED flag of 0 is sent as 1, stop is
/// roll(0, 0, 0). The builders leave `seq` at 0 and `sop2` at 0xFF; a `SpheroLink` numbers them.
/// Arguments out of range throw `core::Error` naming the argument.

#include <cstdint>
#include <string>
#include <vector>

#include "robots/sphero/packet.h"

namespace coral::robots::sphero {

/// Virtual device ids.
inline constexpr std::uint8_t kDeviceCore = 0x00;
inline constexpr std::uint8_t kDeviceSphero = 0x02;

/// Command ids of the core device (DID 0x00).
namespace core_cid {
inline constexpr std::uint8_t kPing = 0x01;
inline constexpr std::uint8_t kVersion = 0x02;
inline constexpr std::uint8_t kGetPowerState = 0x20;
inline constexpr std::uint8_t kSetPowerNotification = 0x21;
inline constexpr std::uint8_t kSleep = 0x22;
inline constexpr std::uint8_t kSetInactivityTimeout = 0x25;
}  // namespace core_cid

/// Command ids of the Sphero device (DID 0x02).
namespace sphero_cid {
inline constexpr std::uint8_t kSetHeading = 0x01;
inline constexpr std::uint8_t kSetStabilization = 0x02;
inline constexpr std::uint8_t kSetRotationRate = 0x03;
inline constexpr std::uint8_t kConfigureCollisions = 0x12;
inline constexpr std::uint8_t kSetRgbLed = 0x20;
inline constexpr std::uint8_t kSetBackLed = 0x21;
inline constexpr std::uint8_t kRoll = 0x30;
inline constexpr std::uint8_t kSetRawMotors = 0x33;
}  // namespace sphero_cid

/// Roll states (the last byte of roll).
enum class RollState : std::uint8_t { kStop = 0, kGo = 1, kFastTurn = 2 };

/// Raw motor modes.
enum class MotorMode : std::uint8_t {
  kOff = 0,
  kForward = 1,
  kReverse = 2,
  kBrake = 3,
  kIgnore = 4
};

/// 00/01: ping.
Command ping();
/// 00/02: version.
Command version();
/// 02/30: roll at `speed` (0..255) towards `heading` (0..359 degrees).
Command roll(int speed, int heading, RollState state = RollState::kGo);
/// Roll with speed 0, heading 0, state 0 (the SDK's stop()).
Command stop();
/// 02/01: set heading (0..359): the current direction becomes `degrees`.
Command set_heading(int degrees);
/// 02/20: main LED colour; `flag` 1 saves it as the user LED colour; a flag of 0 is sent as 1.
Command set_rgb_led(int red, int green, int blue, int flag = 1);
/// 02/21: back LED brightness (0..255).
Command set_back_led(int brightness);
/// 02/02: stabilization on (1) or off (0).
Command set_stabilization(bool on);
/// 02/03: rotation rate (0..255; 0xC8 is the firmware default).
Command set_rotation_rate(int rate);
/// 02/33: raw motors: modes (0..4, `MotorMode`) and powers (0..255) of the left and right motor.
Command set_raw_motors(int left_mode, int left_power, int right_mode, int right_power);
/// 00/25: inactivity timeout in seconds (0..65535).
Command set_inactivity_timeout(int seconds);
/// 00/20: get the power state.
Command get_power_state();
/// 00/22: sleep; wake after `wake` seconds (0 = never), then run `macro` or orbBasic from `line`.
Command sleep(int wake, int macro, int line);
/// Any command.
Command raw(std::uint8_t did, std::uint8_t cid, Bytes data = {});

/// A command named as in `coral sphero encode` ("ping", "roll", "rgb", …) with its decimal (or
/// 0x-prefixed) arguments; `raw DID CID DATA…` takes hex bytes. Throws `core::Error` naming the
/// command and the argument that is missing, extra or out of range.
Command command_from_words(const std::string& name, const std::vector<std::string>& args);

/// The names accepted by `command_from_words`, with their argument lists, one per line.
std::string command_usage();

}  // namespace coral::robots::sphero
