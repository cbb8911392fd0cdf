#pragma once
/// \file
/// The camera feed's datagrams (SPEC §6.3).
///
/// Legacy (the thesis' camera PC): 23 bytes of ASCII, two fields `xxxx,yyyy` (4-digit zero-padded
/// integers, `eeee` when the robot is not detected) at byte offsets 2 and 14, green robot first.
/// The other bytes are not interpreted; coral writes `G:xxxx,yyyy R:xxxx,yyyy`. **The legacy
/// format is unauthenticated**: any host on the network can send it and steer the robots; a
/// receiver with a camera key (camera_key.h) refuses it.
///
/// Binary, version 1 (coral's own, for N robots; all fields big-endian):
///   header, 20 bytes: magic "CRCM" | version u8 = 1 | flags u8 | robot count u16 |
///                     frame sequence u32 | capture time i64 (ns on the camera's clock)
///   per robot, 20 bytes: id u16 | status u8 (0 detected, 1 not detected) | reserved u8 = 0 |
///                     x f32 | y f32 | heading f32 (degrees) | uncertainty f32 (1-σ, units)
///   flags bit 0 (authenticated) set: a 32-byte HMAC-SHA256 tag follows, computed under the
///                     camera key over every byte before it (header and robot records).
/// Other flag bits are reserved (0). A datagram is exactly 20 + 20·count bytes, plus 32 when it
/// is authenticated. Decoders throw `FrameError` saying what was wrong.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "robots/camera/camera_key.h"

namespace coral::robots::camera {

using Bytes = std::vector<std::uint8_t>;

/// Why a datagram was rejected (the receiver counts each kind).
enum class FrameFault {
  kGarbage,
  kWrongLength,
  kBadVersion,
  kBadField,
  kUnauthenticated,  ///< a key is required and the datagram carries no tag (or is legacy)
  kForged            ///< its tag does not verify under the key
};

/// A rejected datagram: a `core::Error` with the kind of fault.
class FrameError : public core::Error {
 public:
  FrameError(FrameFault fault, const std::string& what) : core::Error(what), fault_(fault) {}
  FrameFault fault() const { return fault_; }

 private:
  FrameFault fault_;
};

/// Detection status of one robot in one frame.
enum class DetectionStatus : std::uint8_t { kDetected = 0, kNotDetected = 1 };

/// One robot as the camera saw it.
struct RobotObservation {
  std::uint16_t id = 0;
  DetectionStatus status = DetectionStatus::kDetected;
  double x = 0.0, y = 0.0;   ///< arena units
  double heading = 0.0;      ///< degrees, Sphero convention (robots/sim/geometry.h)
  double uncertainty = 0.0;  ///< 1-σ position error, arena units
  bool detected() const { return status == DetectionStatus::kDetected; }
  bool operator==(const RobotObservation&) const = default;
};

/// One camera frame.
struct CameraFrame {
  std::uint32_t sequence = 0;
  std::int64_t capture_time_ns = 0;
  std::vector<RobotObservation> robots;
  bool operator==(const CameraFrame&) const = default;
};

inline constexpr std::size_t kLegacySize = 23;
inline constexpr std::size_t kLegacyFirstField = 2, kLegacySecondField = 14;
inline constexpr std::uint8_t kBinaryVersion = 1;
/// Flags of the binary header.
inline constexpr std::uint8_t kFlagAuthenticated = 0x01;
inline constexpr std::size_t kBinaryHeaderSize = 20, kBinaryRobotSize = 20;
inline constexpr std::size_t kMaxRobots = 1000;
/// The thesis' camera port.
inline constexpr std::uint16_t kDefaultCameraPort = 55000;

/// The legacy datagram of robots with ids 0 (green) and 1: positions rounded and clamped to
/// 0..9999; a robot missing from `frame` or not detected is written `eeee,eeee`.
Bytes encode_legacy(const CameraFrame& frame);
/// Robots 0 (green) and 1 of a legacy datagram (sequence and time are left 0 for the receiver).
CameraFrame decode_legacy(std::span<const std::uint8_t> datagram);

/// The binary datagram of `frame`, authenticated under `key` when one is given; throws
/// `core::Error` for more than `kMaxRobots` robots.
Bytes encode_binary(const CameraFrame& frame, const CameraKey* key = nullptr);
/// Parses a binary datagram. With `key`, only an authenticated datagram whose tag verifies is
/// read (kUnauthenticated, kForged otherwise; the tag is checked before any field is read);
/// without, an authenticated datagram is read and its tag not checked.
CameraFrame decode_binary(std::span<const std::uint8_t> datagram, const CameraKey* key = nullptr);

/// Whether `datagram` starts with the binary format's magic.
bool has_binary_magic(std::span<const std::uint8_t> datagram);

}  // namespace coral::robots::camera
