#include "robots/agents/platform_time.h"

#include <thread>

namespace coral::robots::agents {

void PlatformSimClock::sleep_until(sim::SimTime t) {
  if (now() >= t) return;
  if (const auto* scaled = dynamic_cast<const platform::ScaledClock*>(&clock_))
    std::this_thread::sleep_until(scaled->real_time(platform::Clock::time_point(t)));
}

}  // namespace coral::robots::agents
