#include "robots/agents/feed_pump.h"

#include <utility>

namespace coral::robots::agents {

FeedPump::FeedPump(camera::CameraFeedReceiver& feed, platform::Clock& clock,
                   std::chrono::milliseconds loss_timeout)
    : feed_(feed), clock_(clock), loss_timeout_(loss_timeout) {}

FeedPump::~FeedPump() { stop(); }

void FeedPump::subscribe(std::function<void()> on_datagram) {
  subscribers_.push_back(std::move(on_datagram));
}

void FeedPump::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
}

void FeedPump::stop() {
  stopping_.store(true);
  if (thread_.joinable()) thread_.join();
  bool release;
  {
    std::lock_guard lock(mutex_);
    release = std::exchange(holding_, false);
  }
  // Outside the lock: a release may move virtual time and run timers that call sent().
  if (release) clock_.release();
}

std::size_t FeedPump::frames_taken() const { return feed_.statistics().frames(); }

void FeedPump::sent(std::size_t total) {
  if (!clock_.is_virtual()) return;
  std::lock_guard lock(mutex_);
  sent_ = total;
  if (!holding_ && frames_taken() < sent_) {
    holding_ = true;
    progress_ = std::chrono::steady_clock::now();
    clock_.hold();
  }
}

void FeedPump::settle(bool timed_out) {
  bool release = false;
  {
    std::lock_guard lock(mutex_);
    if (!holding_) return;
    const std::size_t taken = frames_taken();
    const auto now = std::chrono::steady_clock::now();
    if (taken >= sent_) {
      release = true;
    } else if (timed_out && now - progress_ > loss_timeout_) {
      lost_ += sent_ - taken;
      release = true;
    }
    if (!timed_out) progress_ = now;
    if (release) holding_ = false;
  }
  if (release) clock_.release();
}

void FeedPump::run() {
  auto datagrams = [this] {
    const auto s = feed_.statistics();
    return s.frames() + s.malformed();
  };
  while (!stopping_.load()) {
    const std::size_t before = datagrams();
    feed_.poll(std::chrono::milliseconds(20));
    const bool got = datagrams() != before;
    if (got) {
      for (const auto& tell : subscribers_) tell();
    }
    settle(!got);
  }
}

}  // namespace coral::robots::agents
