#include "robots/agents/showcase.h"

#include <spdlog/spdlog.h>

namespace coral::robots::agents {

Showcase::Showcase(policy::TeamPolicy landmarks, policy::TeamPolicy stations, MissionConfig config)
    : landmarks_(std::move(landmarks)), stations_(std::move(stations)), config_(std::move(config)) {
  check_mission(landmarks_, stations_, config_);  // throws now for a configuration of no use
  thread_ = std::thread([this] { loop(); });
}

Showcase::~Showcase() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    if (current_) current_->cancel();
  }
  thread_.join();
}

int Showcase::runs() const {
  std::lock_guard lock(mutex_);
  return runs_;
}

int Showcase::successes() const {
  std::lock_guard lock(mutex_);
  return successes_;
}

void Showcase::loop() {
  for (std::uint64_t run = 0;; ++run) {
    MissionConfig config = config_;
    config.seed = config_.seed + run;
    Mission mission(landmarks_, stations_, config);
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      current_ = &mission;
    }
    const MissionResult result = mission.run();
    std::lock_guard lock(mutex_);
    current_ = nullptr;
    ++runs_;
    successes_ += result.success;
    spdlog::info("showcase: mission {} {}: {}", run + 1, result.success ? "succeeded" : "failed",
                 result.outcome.detail);
    if (stopping_) return;
  }
}

}  // namespace coral::robots::agents
