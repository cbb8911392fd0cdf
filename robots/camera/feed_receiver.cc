#include "robots/camera/feed_receiver.h"

namespace coral::robots::camera {

CameraFeedReceiver::CameraFeedReceiver(sim::Clock& clock, FeedReceiverConfig config)
    : clock_(clock), config_(config), socket_(config.port) {}

bool CameraFeedReceiver::poll(std::chrono::milliseconds timeout) {
  bool accepted = false;
  if (auto datagram = socket_.receive(timeout)) accepted = process(*datagram);
  check_staleness();
  return accepted;
}

bool CameraFeedReceiver::process(std::span<const std::uint8_t> datagram) {
  const sim::SimTime now = clock_.now();
  std::lock_guard lock(mutex_);
  CameraFrame frame;
  bool legacy = false;
  try {
    const bool binary = has_binary_magic(datagram);
    const CameraKey* key = config_.key ? &*config_.key : nullptr;
    if (config_.format == FeedFormat::kBinary || (config_.format == FeedFormat::kAuto && binary)) {
      frame = decode_binary(datagram, key);
    } else if (key && (config_.format == FeedFormat::kLegacy || datagram.size() == kLegacySize)) {
      throw FrameError(FrameFault::kUnauthenticated,
                       "legacy camera datagram refused: the legacy format is unauthenticated, "
                       "and this receiver has a camera key");
    } else if (config_.format == FeedFormat::kLegacy || datagram.size() == kLegacySize) {
      frame = decode_legacy(datagram);
      legacy = true;
      frame.sequence = ++legacy_sequence_;
      frame.capture_time_ns = now.count();
    } else {
      throw FrameError(FrameFault::kGarbage,
                       "camera datagram of " + std::to_string(datagram.size()) +
                           " bytes is neither the legacy (23 bytes) nor the binary format");
    }
  } catch (const FrameError& e) {
    last_error_ = e.what();
    switch (e.fault()) {
      case FrameFault::kGarbage:
        ++stats_.garbage;
        break;
      case FrameFault::kWrongLength:
        ++stats_.wrong_length;
        break;
      case FrameFault::kBadVersion:
        ++stats_.bad_version;
        break;
      case FrameFault::kBadField:
        ++stats_.bad_field;
        break;
      case FrameFault::kUnauthenticated:
        ++stats_.unauthenticated;
        break;
      case FrameFault::kForged:
        ++stats_.forged;
        break;
    }
    return false;
  }
  // Serial-number order (RFC 1982), so the sequence may wrap around. Legacy frames carry no
  // sequence number: they are taken in arrival order.
  if (!legacy && last_sequence_ &&
      static_cast<std::int32_t>(frame.sequence - *last_sequence_) <= 0) {
    // With a key the frame is the camera's own: seen again, it is a replay.
    ++(config_.key ? stats_.replayed : stats_.out_of_order);
    last_error_ = "camera frame " + std::to_string(frame.sequence) + " is not after frame " +
                  std::to_string(*last_sequence_) + (config_.key ? " (a replay)" : "");
    return false;
  }
  const sim::SimTime capture(frame.capture_time_ns);
  // `capture < now - max_age`, not `now - capture > max_age`: a datagram's capture time may be
  // anything (the fuzz target sent −2^63), and the difference would overflow.
  if (capture < now - config_.max_age) {
    ++stats_.stale;
    return false;
  }
  if (!legacy) last_sequence_ = frame.sequence;
  for (const auto& r : frame.robots) {
    if (!r.detected()) continue;  // a missed detection keeps the previous fix, which ages
    fixes_[r.id] = Fix{r, frame.sequence, capture};
    reported_stale_[r.id] = false;
  }
  latest_frame_ = std::move(frame);
  ++stats_.accepted;
  return true;
}

void CameraFeedReceiver::check_staleness() {
  const sim::SimTime now = clock_.now();
  std::vector<std::uint16_t> went_stale;
  std::function<void(std::uint16_t)> listener;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, fix] : fixes_) {
      if (fix.capture_time < now - config_.max_age && !reported_stale_[id]) {
        reported_stale_[id] = true;
        went_stale.push_back(id);
      }
    }
    listener = stale_listener_;
  }
  if (listener) {
    for (std::uint16_t id : went_stale) listener(id);
  }
}

std::optional<Fix> CameraFeedReceiver::latest(std::uint16_t robot_id) const {
  std::lock_guard lock(mutex_);
  const auto it = fixes_.find(robot_id);
  if (it == fixes_.end()) return std::nullopt;
  return it->second;
}

std::optional<Fix> CameraFeedReceiver::fresh(std::uint16_t robot_id) const {
  std::optional<Fix> fix = latest(robot_id);
  if (fix && fix->capture_time < clock_.now() - config_.max_age) return std::nullopt;
  return fix;
}

std::optional<CameraFrame> CameraFeedReceiver::latest_frame() const {
  std::lock_guard lock(mutex_);
  return latest_frame_;
}

void CameraFeedReceiver::on_stale(std::function<void(std::uint16_t)> listener) {
  std::lock_guard lock(mutex_);
  stale_listener_ = std::move(listener);
}

FeedStatistics CameraFeedReceiver::statistics() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::string CameraFeedReceiver::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

}  // namespace coral::robots::camera
