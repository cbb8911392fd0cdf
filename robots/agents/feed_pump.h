#pragma once
/// \file
/// Delivers the camera feed to robot agents as events: one thread per process reads the feed's
/// UDP socket (camera::CameraFeedReceiver) and, after every datagram, tells each subscriber (a
/// robot agent posts itself an event). However many robot agents share the feed, it costs this
/// one thread; no agent reads a socket.
///
/// Virtual time: the camera says how many frames it has sent (`sent`); until the pump has taken
/// that many, it holds the platform clock, so virtual time never runs ahead of a datagram still
/// on its way. A frame that never comes (UDP may drop) releases the hold after `loss_timeout` of
/// real time and is counted lost.

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "platform/clock.h"
#include "robots/camera/feed_receiver.h"

namespace coral::robots::agents {

/// The feed's reader thread and its subscribers.
class FeedPump {
 public:
  /// `feed` and `clock` must outlive the pump.
  FeedPump(camera::CameraFeedReceiver& feed, platform::Clock& clock,
           std::chrono::milliseconds loss_timeout = std::chrono::milliseconds(1000));
  /// Stops the thread (and releases a hold it has).
  ~FeedPump();
  FeedPump(const FeedPump&) = delete;
  FeedPump& operator=(const FeedPump&) = delete;

  /// Calls `on_datagram` after every datagram the feed processed (on the pump's thread; keep it
  /// short: post an event). Subscribe before start().
  void subscribe(std::function<void()> on_datagram);
  /// Starts the reader thread.
  void start();
  /// Stops it; idempotent.
  void stop();
  /// The camera has sent `total` frames so far (virtual time waits for them).
  void sent(std::size_t total);
  /// Frames given up as lost (virtual time only).
  std::size_t lost() const { return lost_.load(); }

 private:
  void run();
  std::size_t frames_taken() const;
  void settle(bool timed_out);

  camera::CameraFeedReceiver& feed_;
  platform::Clock& clock_;
  std::chrono::milliseconds loss_timeout_;
  std::vector<std::function<void()>> subscribers_;
  std::mutex mutex_;
  std::size_t sent_ = 0;
  bool holding_ = false;
  std::chrono::steady_clock::time_point progress_;  // last frame taken while holding
  std::atomic<bool> stopping_{false};
  std::atomic<std::size_t> lost_{0};
  std::thread thread_;
};

}  // namespace coral::robots::agents
