#pragma once
/// \file
/// The robot agent's end of the camera feed: reads datagrams (legacy or binary, told apart by the
/// binary magic), drops frames that are out of order or already stale, counts every malformed
/// datagram by kind without stopping, keeps each robot's latest fix and says when a fix is older
/// than the limit — the robot agent must then stop its robot (SPEC §6.3).
///
/// With a camera key (camera_key.h) it takes only authenticated binary datagrams whose tag
/// verifies: unauthenticated ones (legacy included), forged ones and replays (a sequence number
/// not after the last accepted frame's) are ignored and counted, so under attack no fix is
/// renewed, the fixes go stale, and the robot stops as for a lost camera.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>

#include "robots/camera/frame_codec.h"
#include "robots/camera/udp.h"
#include "robots/sim/clock.h"

namespace coral::robots::camera {

/// Which datagrams a receiver accepts.
enum class FeedFormat { kAuto, kLegacy, kBinary };

/// Options of a receiver.
struct FeedReceiverConfig {
  std::uint16_t port = kDefaultCameraPort;  ///< 0 = any free port (tests)
  FeedFormat format = FeedFormat::kAuto;
  sim::SimTime max_age = sim::milliseconds(250);  ///< a fix older than this is stale
  /// Set: only datagrams authenticated under this key are taken.
  std::optional<CameraKey> key;
};

/// Counters of what the receiver did with the datagrams it got.
struct FeedStatistics {
  std::size_t accepted = 0;
  std::size_t out_of_order = 0;  ///< sequence not after the last accepted one (without a key)
  std::size_t stale = 0;         ///< older than max_age when it arrived
  std::size_t garbage = 0;       ///< neither format
  std::size_t wrong_length = 0;
  std::size_t bad_version = 0;
  std::size_t bad_field = 0;
  std::size_t unauthenticated = 0;  ///< with a key: no tag, or the legacy format
  std::size_t forged = 0;           ///< with a key: a tag that does not verify
  std::size_t replayed = 0;         ///< with a key: authentic, but its sequence was seen
  std::size_t malformed() const { return garbage + wrong_length + bad_version + bad_field; }
  /// Datagrams refused for want of authenticity.
  std::size_t inauthentic() const { return unauthenticated + forged + replayed; }
  /// Datagrams that were frames (whatever became of them).
  std::size_t frames() const { return accepted + out_of_order + stale; }
};

/// A robot's latest detected position.
struct Fix {
  RobotObservation observation;
  std::uint32_t sequence = 0;
  sim::SimTime capture_time{0};
};

/// Receives the feed on a UDP port. Capture times of binary frames are read on `clock` (the
/// camera and the receiver share it: one process, or synchronized hosts); legacy frames carry no
/// time and are stamped on arrival.
class CameraFeedReceiver {
 public:
  CameraFeedReceiver(sim::Clock& clock, FeedReceiverConfig config = {});

  /// Waits up to `timeout` (real time) for one datagram and processes it; then checks every fix
  /// for staleness. Returns true if a frame was accepted.
  bool poll(std::chrono::milliseconds timeout);
  /// Processes one datagram as if it had arrived now (used by `poll`; also for replaying logs).
  bool process(std::span<const std::uint8_t> datagram);

  /// The latest fix of `robot_id`, fresh or not; nothing if it was never seen.
  std::optional<Fix> latest(std::uint16_t robot_id) const;
  /// The latest fix of `robot_id` if it is not older than `max_age`.
  std::optional<Fix> fresh(std::uint16_t robot_id) const;
  /// The latest accepted frame.
  std::optional<CameraFrame> latest_frame() const;
  /// Called once (from `poll`) when a robot's fix becomes older than `max_age`.
  void on_stale(std::function<void(std::uint16_t robot_id)> listener);

  FeedStatistics statistics() const;
  /// The last rejection message (empty if none).
  std::string last_error() const;
  std::uint16_t port() const { return socket_.port(); }
  const FeedReceiverConfig& config() const { return config_; }

 private:
  void check_staleness();

  sim::Clock& clock_;
  FeedReceiverConfig config_;
  UdpReceiver socket_;
  mutable std::mutex mutex_;
  FeedStatistics stats_;
  std::optional<std::uint32_t> last_sequence_;
  std::uint32_t legacy_sequence_ = 0;  ///< numbers legacy frames (not checked for order)
  std::optional<CameraFrame> latest_frame_;
  std::map<std::uint16_t, Fix> fixes_;
  std::map<std::uint16_t, bool> reported_stale_;
  std::function<void(std::uint16_t)> stale_listener_;
  std::string last_error_;
};

}  // namespace coral::robots::camera
