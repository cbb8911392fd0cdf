#pragma once
/// \file
/// Human- and machine-readable views of Sphero messages: the fields of the payloads coral knows
/// (version and power-state responses; power notification, collision and pre-sleep warning
/// asynchronous messages), for `coral sphero decode` and for logs.

#include <optional>
#include <string>

#include "core/json.h"
#include "robots/sphero/packet.h"

namespace coral::robots::sphero {

/// What a simple response answers, when the caller knows (its data has no type tag of its own).
enum class ResponseKind { kUnknown, kVersion, kPowerState };

/// "version", "power-state" or "" (unknown); throws `core::Error` for another name.
ResponseKind response_kind_from_name(const std::string& name);

/// A collision reported by asynchronous message 0x07 (16 data bytes).
struct CollisionReport {
  int x = 0, y = 0, z = 0;  ///< impact acceleration components (signed 16 bit)
  int axis = 0;             ///< bit 0: x axis, bit 1: y axis
  int x_magnitude = 0, y_magnitude = 0;
  int speed = 0;                   ///< speed at impact (0..255)
  std::uint32_t timestamp_ms = 0;  ///< robot clock
};

/// The data of a collision message; throws `core::Error` if it is not 16 bytes.
CollisionReport parse_collision(const Bytes& data);
/// The 16 data bytes of a collision message.
Bytes collision_data(const CollisionReport& report);

/// The fields of `message` as JSON ({"kind":"response","seq":…,"code":"OK",…} or
/// {"kind":"async","id":…,"name":…,…}); payloads of a known kind are expanded.
core::Json describe_json(const Message& message, ResponseKind kind = ResponseKind::kUnknown);
/// One line of text describing `message`.
std::string describe_text(const Message& message, ResponseKind kind = ResponseKind::kUnknown);

}  // namespace coral::robots::sphero
