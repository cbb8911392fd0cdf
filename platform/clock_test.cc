// The platform clock: virtual (discrete-event) time, scaled real time, timers owned and
// cancelled, and the scheduler's report of a behaviour step that blocks.

#include <gtest/gtest.h>

#include <atomic>
#include <optional>

#include "core/error.h"
#include "platform/platform.h"
#include "platform/test_util.h"

namespace coral::platform {
namespace {

using namespace std::chrono_literals;
using testing::Counter;
using testing::LambdaAgent;

Clock::time_point at(Clock::duration d) { return Clock::time_point(d); }

TEST(VirtualClock, FiresTimersInDeadlineThenInsertionOrderAtTheirTime) {
  VirtualClock clock;
  std::vector<std::pair<int, Clock::duration>> fired;
  clock.hold();  // nothing moves while the timers are set
  int owner = 0;
  clock.call_at(at(3s), &owner, [&] { fired.push_back({3, clock.now().time_since_epoch()}); });
  clock.call_at(at(1s), &owner, [&] { fired.push_back({1, clock.now().time_since_epoch()}); });
  clock.call_at(at(1s), &owner, [&] { fired.push_back({2, clock.now().time_since_epoch()}); });
  EXPECT_EQ(clock.now(), at(0s));
  EXPECT_TRUE(fired.empty());
  clock.release();  // quiet: time jumps from timer to timer
  ASSERT_EQ(fired.size(), 3u);
  EXPECT_EQ(fired[0], std::make_pair(1, Clock::duration(1s)));
  EXPECT_EQ(fired[1], std::make_pair(2, Clock::duration(1s)));
  EXPECT_EQ(fired[2], std::make_pair(3, Clock::duration(3s)));
  EXPECT_EQ(clock.now(), at(3s));
  EXPECT_EQ(clock.advances(), 2u);
  EXPECT_EQ(clock.holds(), 0);
}

TEST(VirtualClock, StandsStillWhileHeldAndATimerSetWhenQuietFiresAtOnce) {
  VirtualClock clock;
  int owner = 0;
  int fired = 0;
  {
    ClockHold hold(clock);
    clock.call_at(at(5ms), &owner, [&] { ++fired; });
    EXPECT_EQ(fired, 0);
    EXPECT_EQ(clock.now(), at(0ms));
  }
  EXPECT_EQ(fired, 1);
  clock.call_at(at(7ms), &owner, [&] { ++fired; });  // nothing holds it: runs now, at 7 ms
  EXPECT_EQ(fired, 2);
  EXPECT_EQ(clock.now(), at(7ms));
}

TEST(Clock, CancelDropsTheOwnersTimersOnly) {
  VirtualClock clock;
  int a = 0, b = 0, fired_a = 0, fired_b = 0;
  clock.hold();
  clock.call_at(at(1s), &a, [&] { ++fired_a; });
  clock.call_at(at(2s), &b, [&] { ++fired_b; });
  clock.call_at(at(3s), &a, [&] { ++fired_a; });
  clock.cancel(&a);
  EXPECT_EQ(clock.pending_timers(), 1u);
  clock.release();
  EXPECT_EQ(fired_a, 0);
  EXPECT_EQ(fired_b, 1);
}

TEST(Clock, MakeClockChoosesBySpeedAndNamesABadOne) {
  EXPECT_TRUE(make_clock(0)->is_virtual());
  EXPECT_NE(dynamic_cast<SteadyClock*>(make_clock(1).get()), nullptr);
  auto scaled = make_clock(4);
  ASSERT_NE(dynamic_cast<ScaledClock*>(scaled.get()), nullptr);
  EXPECT_EQ(static_cast<ScaledClock&>(*scaled).speed(), 4.0);
  try {
    make_clock(-2);
    FAIL() << "a negative speed was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos) << e.what();
  }
}

TEST(ScaledClock, RunsItsTimersFasterThanRealTime) {
  ScaledClock clock(100.0);
  Counter fired;
  std::atomic<std::int64_t> seen{0};
  int owner = 0;
  const auto start = std::chrono::steady_clock::now();
  clock.call_at(clock.now() + 2s, &owner, [&] {
    seen = clock.now().time_since_epoch().count();
    fired.add();
  });
  ASSERT_TRUE(fired.wait_for(1, 10s));
  const auto real = std::chrono::steady_clock::now() - start;
  EXPECT_GE(seen.load(), std::chrono::nanoseconds(2s).count());
  EXPECT_LT(real, 1500ms) << "2 s at speed 100 should take about 20 ms of real time";
}

// Many hours of agent timers on the virtual clock take no real time, and each agent sees the
// clock at exactly its deadlines. (Without the DF, whose lease sweeper ticks every virtual
// second: 360 000 ticks in these 100 hours.)
TEST(VirtualPlatform, AgentsWaitVirtualHoursInstantly) {
  auto clock = std::make_shared<VirtualClock>();
  PlatformOptions options;
  options.clock = clock;
  options.management_agents = false;
  Platform platform(options);
  Counter done;
  std::vector<Clock::duration> woke_at;
  std::mutex mutex;
  platform.create_agent<LambdaAgent>("sleeper", [&](Agent& agent) {
    agent.add_behaviour(std::make_unique<LambdaCyclic>([&, wakes = 0](Behaviour& self) mutable {
      if (wakes > 0) {
        std::lock_guard lock(mutex);
        woke_at.push_back(self.now().time_since_epoch());
      }
      if (wakes++ == 100) {
        done.add();
        agent.remove_behaviour(&self);
        return;
      }
      self.block(1h);
    }));
  });
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(done.wait_for(1, 10s));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
  std::lock_guard lock(mutex);
  ASSERT_EQ(woke_at.size(), 100u);
  for (size_t i = 0; i < woke_at.size(); ++i)
    EXPECT_EQ(woke_at[i], Clock::duration(std::chrono::hours(i + 1))) << "wake " << i;
}

// Time stands still while any agent has work: a busy agent sees the same time on every step
// although another agent's timer is due in a second.
TEST(VirtualPlatform, TimeStandsStillWhileAnAgentIsBusy) {
  auto clock = std::make_shared<VirtualClock>();
  PlatformOptions options;
  options.clock = clock;
  // Held before the platform exists: once the AMS and the DF are idle, the DF's lease sweeper
  // would move virtual time on, a second a tick, before the two agents below are there.
  std::optional<ClockHold> starting(*clock);  // both agents start before time may move
  Platform platform(options);
  Counter woke, busy_done;
  std::atomic<std::int64_t> woke_time{-1};
  std::vector<Clock::time_point> busy_times;
  platform.create_agent<LambdaAgent>("timer", [&](Agent& agent) {
    agent.add_behaviour(std::make_unique<LambdaCyclic>([&, first = true](Behaviour& self) mutable {
      if (!first) {
        woke_time = self.now().time_since_epoch().count();
        woke.add();
        return self.block();
      }
      first = false;
      self.block(1s);
    }));
  });
  platform.create_agent<LambdaAgent>("busy", [&](Agent& agent) {
    agent.add_behaviour(std::make_unique<LambdaCyclic>([&, steps = 0](Behaviour& self) mutable {
      busy_times.push_back(self.now());
      if (++steps == 2000) {
        busy_done.add();
        agent.remove_behaviour(&self);
      }
    }));
  });
  starting.reset();
  ASSERT_TRUE(busy_done.wait_for(1, 10s));
  ASSERT_TRUE(woke.wait_for(1, 10s));
  ASSERT_EQ(busy_times.size(), 2000u);
  for (const auto& t : busy_times) EXPECT_EQ(t, at(0s));
  EXPECT_EQ(woke_time.load(), std::chrono::nanoseconds(1s).count());
}

TEST(VirtualPlatform, ATickerTicksOnTheVirtualSchedule) {
  auto clock = std::make_shared<VirtualClock>();
  PlatformOptions options;
  options.clock = clock;
  Platform platform(options);
  Counter done;
  std::vector<Clock::duration> ticks;
  struct Ticks : TickerBehaviour {
    Ticks(std::vector<Clock::duration>& out, Counter& done)
        : TickerBehaviour(std::chrono::milliseconds(33)), out(out), done(done) {}
    void on_tick() override {
      out.push_back(now().time_since_epoch());
      if (out.size() == 30) {
        stop();
        done.add();
      }
    }
    std::vector<Clock::duration>& out;
    Counter& done;
  };
  platform.create_agent<LambdaAgent>(
      "ticker", [&](Agent& agent) { agent.add_behaviour(std::make_unique<Ticks>(ticks, done)); });
  ASSERT_TRUE(done.wait_for(1, 10s));
  ASSERT_EQ(ticks.size(), 30u);
  for (size_t i = 0; i < ticks.size(); ++i)
    EXPECT_EQ(ticks[i], ticks[0] + std::chrono::milliseconds(33) * i);
}

TEST(Scheduler, ReportsABehaviourStepThatBlocksItsWorker) {
  // The bound is far above a quick step's time even under an emulator (the arm64 suite runs in
  // qemu) and the count is the hog's own: the platform's agents may be slow there too.
  PlatformOptions options;
  options.scheduler.slow_step = 50ms;
  Platform platform(options);
  Counter done;
  Agent* hog = nullptr;
  platform.create_agent<LambdaAgent>("hog", [&](Agent& agent) {
    hog = &agent;
    agent.add_behaviour(std::make_unique<LambdaOneShot>([&] {
      // Keeps its worker 300 ms (a busy loop, as a behaviour that sleeps would).
      const auto until = std::chrono::steady_clock::now() + 300ms;
      while (std::chrono::steady_clock::now() < until) {
      }
      done.add();
    }));
    agent.add_behaviour(std::make_unique<LambdaOneShot>([&] { done.add(); }));  // quick
  });
  ASSERT_TRUE(done.wait_for(2, 10s));
  EXPECT_TRUE(testing::eventually([&] { return hog->slow_steps() == 1; }));
  EXPECT_GE(platform.main_container().scheduler().slow_steps(), 1u);
}

TEST(Scheduler, StoppingDropsItsTimersFromASharedClock) {
  auto clock = std::make_shared<SteadyClock>();
  {
    PlatformOptions options;
    options.clock = clock;
    Platform platform(options);
    Counter blocked;
    platform.create_agent<LambdaAgent>("waiter", [&](Agent& agent) {
      agent.add_behaviour(std::make_unique<LambdaCyclic>([&](Behaviour& self) {
        self.block(1h);
        blocked.add();
      }));
    });
    ASSERT_TRUE(blocked.wait_for(1));
    EXPECT_GE(clock->pending_timers(), 1u);
  }
  EXPECT_EQ(clock->pending_timers(), 0u);
}

}  // namespace
}  // namespace coral::platform
