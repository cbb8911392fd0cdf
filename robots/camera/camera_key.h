#pragma once
/// \file
/// The camera feed's shared key (`--camera-key FILE`): with it the camera signs every binary
/// (version 1) datagram with HMAC-SHA256 over its header and robot records (frame_codec.h), and a
/// receiver holding the same key takes only datagrams whose tag verifies. The legacy format has
/// no room for a tag: it is unauthenticated, and a receiver with a key refuses it.
///
/// The key file holds the key's bytes; white space around them (a final newline) is not part of
/// it. At least 16 bytes; make one with `head -c 32 /dev/urandom | base64 > camera.key` and give
/// the same file to the camera and to every robot. Thread-safe: one key may sign and verify on
/// several threads at once.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

namespace coral::robots::camera {

/// Bytes of an HMAC-SHA256 tag.
inline constexpr std::size_t kTagSize = 32;
using Tag = std::array<std::uint8_t, kTagSize>;

class CameraKey {
 public:
  /// Shortest key accepted, in bytes.
  static constexpr std::size_t kMinimumSize = 16;
  /// The key `bytes`; throws core::Error when it is shorter than kMinimumSize.
  explicit CameraKey(std::string bytes);
  /// The key in `path`; throws core::Error naming the file when it cannot be read or is too
  /// short.
  static CameraKey load(const std::filesystem::path& path);

  /// HMAC-SHA256 of `message` under this key.
  Tag sign(std::span<const std::uint8_t> message) const;
  /// Whether `tag` is the HMAC-SHA256 of `message` (compared in constant time).
  bool verify(std::span<const std::uint8_t> message, std::span<const std::uint8_t> tag) const;

 private:
  struct Mac;
  std::shared_ptr<Mac> mac_;
};

}  // namespace coral::robots::camera
