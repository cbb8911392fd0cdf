// Kinematics, friction, walls, contact and determinism of the rolling-robot simulator.

#include <gtest/gtest.h>

#include <thread>

#include "core/error.h"
#include "robots/sim/clock.h"
#include "robots/sim/robot_simulator.h"

namespace coral::robots::sim {
namespace {

TEST(Geometry, ActionHeadingsAreTheThesis) {
  EXPECT_EQ(heading_for_action(0), 0);
  EXPECT_EQ(heading_for_action(1), 90);
  EXPECT_EQ(heading_for_action(2), 180);
  EXPECT_EQ(heading_for_action(3), 270);
  EXPECT_EQ(heading_direction(90), (Vec2{0, 1}));
  EXPECT_EQ(heading_direction(-90), (Vec2{0, -1}));
  EXPECT_EQ(heading_of({-1, 0}), 180);
  EXPECT_EQ(heading_of({0, -3}), 270);
  EXPECT_NEAR(heading_direction(45).x, std::sqrt(0.5), 1e-12);
}

TEST(Simulator, ThesisActionMovesFourUnitsInEachDirection) {
  RobotSimulator sim({}, {{200, 200}});
  EXPECT_GT(sim.speed_scale(), 1.0);
  EXPECT_LT(sim.speed_scale(), 10.0);
  for (int action = 0; action < 4; ++action) {
    const Vec2 before = sim.state(0).position;
    const SimTime t0 = sim.time();
    sim.roll(0, 20, heading_for_action(action), t0);
    sim.stop(0, t0 + milliseconds(50));
    sim.advance_to(t0 + milliseconds(500));
    const RobotState s = sim.state(0);
    EXPECT_EQ(s.velocity, (Vec2{0, 0})) << "friction stops the robot";
    const Vec2 moved = s.position - before;
    const Vec2 want = heading_direction(heading_for_action(action)) * 4.0;
    EXPECT_NEAR(moved.x, want.x, 0.05) << action;
    EXPECT_NEAR(moved.y, want.y, 0.05) << action;
  }
}

TEST(Simulator, AccelerationAndFrictionShapeTheMotion) {
  RobotSimulator sim({}, {{100, 100}});
  sim.roll(0, 100, 0, SimTime{0});
  sim.advance_to(milliseconds(5));
  const double early = sim.state(0).velocity.x;
  sim.advance_to(milliseconds(500));
  const double cruise = sim.state(0).velocity.x;
  EXPECT_LT(early, 0.2 * cruise) << "the robot accelerates, it does not jump to speed";
  EXPECT_NEAR(cruise, 100 * sim.speed_scale(), 1e-9);
  sim.stop(0, milliseconds(500));
  sim.advance_to(milliseconds(510));
  const double braking = sim.state(0).velocity.x;
  EXPECT_GT(braking, 0.0);
  EXPECT_LT(braking, cruise);
  sim.advance_to(milliseconds(2000));
  EXPECT_EQ(sim.state(0).velocity.x, 0.0);
}

TEST(Simulator, WallsKeepRobotsInside) {
  RobotSimulator sim({}, {{395, 10}});
  sim.roll(0, 255, 0, SimTime{0});
  sim.advance_to(milliseconds(1000));
  EXPECT_EQ(sim.state(0).position.x, 400.0);
  EXPECT_NEAR(sim.state(0).position.y, 10.0, 1e-9);
}

TEST(Simulator, RobotsCannotOverlapAndContactsAreReported) {
  RobotSimulator sim({}, {{100, 200}, {140, 200}});
  std::vector<Contact> heard;
  sim.on_contact([&](const Contact& c) { heard.push_back(c); });
  sim.roll(0, 50, 0, SimTime{0});
  sim.roll(1, 50, 180, SimTime{0});
  double closest = 1e9;
  for (int ms = 1; ms <= 1000; ++ms) {
    sim.advance_to(milliseconds(ms));
    closest = std::min(closest, (sim.state(1).position - sim.state(0).position).norm());
  }
  EXPECT_GE(closest, 10.0 - 1e-9);
  ASSERT_EQ(sim.contacts().size(), 1u) << "a lasting contact is one contact";
  ASSERT_EQ(heard.size(), 1u);
  const Contact c = heard[0];
  EXPECT_EQ(c.first, 0);
  EXPECT_EQ(c.second, 1);
  EXPECT_NEAR(c.point.x, 120.0, 0.5);
  EXPECT_GT(c.closing_speed, 0.0);
  EXPECT_LT(c.time, milliseconds(300));
  // Pushing on does not move the pair through each other.
  EXPECT_LT(sim.state(0).position.x, sim.state(1).position.x);
}

TEST(Simulator, RejectsBadInput) {
  EXPECT_THROW(RobotSimulator({}, {{100, 100}, {105, 100}}), core::Error);
  EXPECT_THROW(RobotSimulator({}, {{-1, 100}}), core::Error);
  RobotSimulator sim({}, {{100, 100}});
  EXPECT_THROW(sim.roll(1, 20, 0, SimTime{0}), core::Error);
  EXPECT_THROW(sim.roll(0, 300, 0, SimTime{0}), core::Error);
  SimulatorConfig c;
  c.friction = 0;
  EXPECT_THROW(RobotSimulator{c}, core::Error);
}

TEST(Simulator, SameCommandsSameTrajectory) {
  auto run = [] {
    RobotSimulator sim({}, {{100, 100}, {100, 300}});
    for (int k = 0; k < 200; ++k) {
      const SimTime t = milliseconds(60.0 * k);
      sim.roll(k % 2, 20 + k % 7, (k * 37) % 360, t);
      sim.stop(k % 2, t + milliseconds(50));
    }
    sim.advance_to(milliseconds(60.0 * 201));
    return std::make_pair(sim.state(0).position, sim.state(1).position);
  };
  EXPECT_EQ(run(), run());
}

TEST(Clock, VirtualClockSelfAdvancesOrWaitsForTheDriver) {
  VirtualClock clock;
  clock.sleep_for(milliseconds(60));
  EXPECT_EQ(clock.now(), milliseconds(60));
  clock.advance(milliseconds(-5));
  EXPECT_EQ(clock.now(), milliseconds(60));

  VirtualClock driven(false);
  std::thread sleeper([&] { driven.sleep_until(milliseconds(100)); });
  for (int i = 0; i < 10; ++i) driven.advance(milliseconds(10));
  sleeper.join();  // returns only because the clock reached 100 ms
  EXPECT_EQ(driven.now(), milliseconds(100));
}

TEST(Clock, ScaledSteadyClockRunsFaster) {
  ScaledSteadyClock clock(100.0);
  const auto real_start = std::chrono::steady_clock::now();
  clock.sleep_until(milliseconds(500));  // 5 ms of real time
  EXPECT_GE(clock.now(), milliseconds(500));
  EXPECT_LT(std::chrono::steady_clock::now() - real_start, std::chrono::milliseconds(400));
  EXPECT_THROW(ScaledSteadyClock(0.0), core::Error);
}

}  // namespace
}  // namespace coral::robots::sim
