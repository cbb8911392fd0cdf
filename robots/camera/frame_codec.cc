#include "robots/camera/frame_codec.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace coral::robots::camera {
namespace {

constexpr char kMagic[4] = {'C', 'R', 'C', 'M'};

void put(Bytes& out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

std::uint64_t get(std::span<const std::uint8_t> in, std::size_t offset, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | in[offset + static_cast<std::size_t>(i)];
  return v;
}

void put_float(Bytes& out, double value) {
  put(out, std::bit_cast<std::uint32_t>(static_cast<float>(value)), 4);
}
double get_float(std::span<const std::uint8_t> in, std::size_t offset) {
  return std::bit_cast<float>(static_cast<std::uint32_t>(get(in, offset, 4)));
}

std::string legacy_field(const RobotObservation* r) {
  if (r == nullptr || !r->detected()) return "eeee,eeee";
  auto clamp = [](double v) {
    return static_cast<int>(std::lround(std::fmin(9999.0, std::fmax(0.0, v))));
  };
  char text[16];
  std::snprintf(text, sizeof text, "%04d,%04d", clamp(r->x), clamp(r->y));
  return text;
}

RobotObservation parse_legacy_field(std::span<const std::uint8_t> d, std::size_t offset,
                                    std::uint16_t id) {
  const std::string field(d.begin() + static_cast<std::ptrdiff_t>(offset),
                          d.begin() + static_cast<std::ptrdiff_t>(offset + 9));
  RobotObservation r;
  r.id = id;
  if (field[4] != ',') {
    throw FrameError(FrameFault::kBadField, "legacy camera datagram: field at byte " +
                                                std::to_string(offset) + " is '" + field +
                                                "', not xxxx,yyyy");
  }
  const std::string xs = field.substr(0, 4), ys = field.substr(5, 4);
  if (xs == "eeee" || ys == "eeee") {
    r.status = DetectionStatus::kNotDetected;
    return r;
  }
  for (char c : xs + ys) {
    if (c < '0' || c > '9') {
      throw FrameError(FrameFault::kBadField, "legacy camera datagram: field at byte " +
                                                  std::to_string(offset) + " is '" + field +
                                                  "', not 4-digit numbers or eeee");
    }
  }
  r.x = std::stoi(xs);
  r.y = std::stoi(ys);
  return r;
}

}  // namespace

Bytes encode_legacy(const CameraFrame& frame) {
  const RobotObservation* robot[2] = {nullptr, nullptr};
  for (const auto& r : frame.robots) {
    if (r.id < 2 && robot[r.id] == nullptr) robot[r.id] = &r;
  }
  const std::string text = "G:" + legacy_field(robot[0]) + " R:" + legacy_field(robot[1]);
  return Bytes(text.begin(), text.end());
}

CameraFrame decode_legacy(std::span<const std::uint8_t> datagram) {
  if (datagram.size() != kLegacySize) {
    throw FrameError(
        FrameFault::kWrongLength,
        "legacy camera datagram has " + std::to_string(datagram.size()) + " bytes, not 23");
  }
  CameraFrame frame;
  frame.robots.push_back(parse_legacy_field(datagram, kLegacyFirstField, 0));
  frame.robots.push_back(parse_legacy_field(datagram, kLegacySecondField, 1));
  return frame;
}

bool has_binary_magic(std::span<const std::uint8_t> d) {
  return d.size() >= 4 && std::memcmp(d.data(), kMagic, 4) == 0;
}

Bytes encode_binary(const CameraFrame& frame, const CameraKey* key) {
  core::require(frame.robots.size() <= kMaxRobots,
                "camera frame with " + std::to_string(frame.robots.size()) + " robots is too large",
                "at most 1000");
  Bytes out(kMagic, kMagic + 4);
  out.reserve(kBinaryHeaderSize + kBinaryRobotSize * frame.robots.size());
  put(out, kBinaryVersion, 1);
  put(out, key ? kFlagAuthenticated : 0, 1);
  put(out, frame.robots.size(), 2);
  put(out, frame.sequence, 4);
  put(out, static_cast<std::uint64_t>(frame.capture_time_ns), 8);
  for (const auto& r : frame.robots) {
    put(out, r.id, 2);
    put(out, static_cast<std::uint8_t>(r.status), 1);
    put(out, 0, 1);
    put_float(out, r.x);
    put_float(out, r.y);
    put_float(out, r.heading);
    put_float(out, r.uncertainty);
  }
  if (key) {
    const Tag tag = key->sign(out);
    out.insert(out.end(), tag.begin(), tag.end());
  }
  return out;
}

CameraFrame decode_binary(std::span<const std::uint8_t> d, const CameraKey* key) {
  if (!has_binary_magic(d))
    throw FrameError(FrameFault::kGarbage, "camera datagram does not start with the magic CRCM");
  if (d.size() < kBinaryHeaderSize) {
    throw FrameError(FrameFault::kWrongLength, "camera datagram of " + std::to_string(d.size()) +
                                                   " bytes is shorter than the 20-byte header");
  }
  if (d[4] != kBinaryVersion) {
    throw FrameError(FrameFault::kBadVersion, "camera datagram has format version " +
                                                  std::to_string(d[4]) +
                                                  "; this receiver reads version 1");
  }
  const std::uint8_t flags = d[5];
  if ((flags & ~kFlagAuthenticated) != 0) {
    throw FrameError(FrameFault::kBadField, "camera datagram has unknown flags " +
                                                std::to_string(flags) +
                                                " (only bit 0, authenticated, is defined)");
  }
  const bool authenticated = (flags & kFlagAuthenticated) != 0;
  if (key && !authenticated) {
    throw FrameError(FrameFault::kUnauthenticated,
                     "camera datagram carries no HMAC tag, and this receiver has a camera key");
  }
  const std::size_t count = get(d, 6, 2);
  const std::size_t body = kBinaryHeaderSize + kBinaryRobotSize * count;
  const std::size_t want = body + (authenticated ? kTagSize : 0);
  if (d.size() != want) {
    throw FrameError(FrameFault::kWrongLength,
                     "camera datagram of " + std::to_string(d.size()) + " bytes for " +
                         std::to_string(count) + " robots; expected " + std::to_string(want) +
                         (authenticated ? " (with its 32-byte tag)" : ""));
  }
  if (key && !key->verify(d.first(body), d.subspan(body))) {
    throw FrameError(FrameFault::kForged,
                     "camera datagram's HMAC tag does not verify under the camera key (forged, "
                     "corrupted, or signed with another key)");
  }
  CameraFrame frame;
  frame.sequence = static_cast<std::uint32_t>(get(d, 8, 4));
  frame.capture_time_ns = static_cast<std::int64_t>(get(d, 12, 8));
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t o = kBinaryHeaderSize + kBinaryRobotSize * i;
    RobotObservation r;
    r.id = static_cast<std::uint16_t>(get(d, o, 2));
    if (d[o + 2] > 1) {
      throw FrameError(FrameFault::kBadField, "camera datagram: robot " + std::to_string(r.id) +
                                                  " has status " + std::to_string(d[o + 2]) +
                                                  " (0 detected, 1 not detected)");
    }
    r.status = static_cast<DetectionStatus>(d[o + 2]);
    r.x = get_float(d, o + 4);
    r.y = get_float(d, o + 8);
    r.heading = get_float(d, o + 12);
    r.uncertainty = get_float(d, o + 16);
    if (r.detected() && !(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.heading) &&
                          std::isfinite(r.uncertainty))) {
      throw FrameError(FrameFault::kBadField, "camera datagram: robot " + std::to_string(r.id) +
                                                  " has a non-finite field");
    }
    frame.robots.push_back(r);
  }
  return frame;
}

}  // namespace coral::robots::camera
