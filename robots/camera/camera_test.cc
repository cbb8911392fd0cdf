// Camera feed: both datagram formats, malformed input, real UDP broadcast on loopback, the
// receiver's ordering/staleness rules, the camera key (HMAC-SHA256 frames; forged, unsigned and
// replayed datagrams refused and counted), and the simulated camera's noise with a seed.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "robots/camera/feed_receiver.h"
#include "robots/camera/frame_codec.h"
#include "robots/camera/simulated_camera.h"
#include "robots/camera/udp.h"

namespace coral::robots::camera {
namespace {

using sim::milliseconds;
using namespace std::chrono_literals;

CameraFrame two_robots(std::uint32_t sequence, sim::SimTime t) {
  CameraFrame f;
  f.sequence = sequence;
  f.capture_time_ns = t.count();
  f.robots = {{0, DetectionStatus::kDetected, 100.25, 300.5, 90.0, 1.5},
              {7, DetectionStatus::kNotDetected, 0, 0, 0, 0}};
  return f;
}

TEST(FrameCodec, LegacyDatagramLayout) {
  CameraFrame f;
  f.robots = {{1, DetectionStatus::kDetected, 7.4, 399.6, 0, 0},
              {0, DetectionStatus::kDetected, 100, 300, 0, 0}};
  const Bytes d = encode_legacy(f);
  ASSERT_EQ(d.size(), 23u);
  EXPECT_EQ(std::string(d.begin(), d.end()), "G:0100,0300 R:0007,0400");
  EXPECT_EQ(std::string(d.begin() + 2, d.begin() + 11), "0100,0300");   // green first, offset 2
  EXPECT_EQ(std::string(d.begin() + 14, d.begin() + 23), "0007,0400");  // offset 14
  const CameraFrame back = decode_legacy(d);
  EXPECT_EQ(back.robots[0].x, 100);
  EXPECT_EQ(back.robots[1].y, 400);
  f.robots.pop_back();
  const Bytes missing = encode_legacy(f);
  EXPECT_EQ(std::string(missing.begin(), missing.end()), "G:eeee,eeee R:0007,0400");
  EXPECT_FALSE(decode_legacy(missing).robots[0].detected());
}

TEST(FrameCodec, BinaryRoundTripAndLayout) {
  const CameraFrame f = two_robots(0xDEADBEEF, milliseconds(1234));
  const Bytes d = encode_binary(f);
  ASSERT_EQ(d.size(), 20u + 2 * 20u);
  EXPECT_EQ(std::string(d.begin(), d.begin() + 4), "CRCM");
  EXPECT_EQ(d[4], 1);
  EXPECT_EQ(d[8], 0xDE);  // big-endian sequence
  EXPECT_EQ(decode_binary(d), f);
}

TEST(FrameCodec, MalformedDatagramsAreRejectedByKind) {
  auto fault_of = [](const Bytes& d, bool legacy) {
    try {
      legacy ? decode_legacy(d) : decode_binary(d);
    } catch (const FrameError& e) {
      return e.fault();
    }
    ADD_FAILURE() << "accepted";
    return FrameFault::kGarbage;
  };
  Bytes good = encode_binary(two_robots(1, milliseconds(0)));
  Bytes v2 = good;
  v2[4] = 2;
  Bytes short_by_one(good.begin(), good.end() - 1);
  Bytes bad_status = good;
  bad_status[20 + 2] = 9;
  EXPECT_EQ(fault_of(v2, false), FrameFault::kBadVersion);
  EXPECT_EQ(fault_of(short_by_one, false), FrameFault::kWrongLength);
  EXPECT_EQ(fault_of(Bytes{'C', 'R', 'C', 'M', 1}, false), FrameFault::kWrongLength);
  EXPECT_EQ(fault_of(Bytes{'x', 'y', 'z', 'w', 1}, false), FrameFault::kGarbage);
  EXPECT_EQ(fault_of(bad_status, false), FrameFault::kBadField);
  const std::string bad_legacy = "G:01a0,0300 R:0007,0400";
  EXPECT_EQ(fault_of(Bytes(bad_legacy.begin(), bad_legacy.end()), true), FrameFault::kBadField);
  EXPECT_EQ(fault_of(Bytes(22, '0'), true), FrameFault::kWrongLength);
}

TEST(Udp, BroadcastReachesEveryLocalReceiver) {
  UdpReceiver first(0);
  UdpReceiver second(first.port());  // same port, thanks to SO_REUSEADDR/SO_REUSEPORT
  UdpSender sender(kLocalBroadcast, first.port());
  const Bytes d = {1, 2, 3};
  sender.send(d);
  EXPECT_EQ(first.receive(2000ms), d);
  EXPECT_EQ(second.receive(2000ms), d);
  EXPECT_FALSE(first.receive(0ms).has_value());
  EXPECT_THROW(UdpSender("not-an-address", 1), core::Error);
}

TEST(FeedReceiver, DropsOutOfOrderStaleAndCountsMalformed) {
  sim::VirtualClock clock;
  FeedReceiverConfig config;
  config.port = 0;
  config.max_age = milliseconds(200);
  CameraFeedReceiver receiver(clock, config);
  UdpSender sender(kLocalBroadcast, receiver.port());
  std::vector<std::uint16_t> stale_robots;
  receiver.on_stale([&](std::uint16_t id) { stale_robots.push_back(id); });
  auto send_and_poll = [&](const Bytes& d) {
    sender.send(d);
    return receiver.poll(2000ms);
  };
  clock.advance(milliseconds(1000));
  EXPECT_TRUE(send_and_poll(encode_binary(two_robots(5, clock.now()))));
  EXPECT_FALSE(send_and_poll(encode_binary(two_robots(4, clock.now()))));  // out of order
  EXPECT_FALSE(send_and_poll(encode_binary(two_robots(5, clock.now()))));  // repeated
  EXPECT_FALSE(
      send_and_poll(encode_binary(two_robots(6, clock.now() - milliseconds(300)))));  // stale
  const std::string garbage = "hello camera";
  EXPECT_FALSE(send_and_poll(Bytes(garbage.begin(), garbage.end())));
  Bytes v9 = encode_binary(two_robots(7, clock.now()));
  v9[4] = 9;
  EXPECT_FALSE(send_and_poll(v9));
  EXPECT_FALSE(send_and_poll(Bytes{'C', 'R', 'C', 'M', 1, 0, 0, 3}));
  EXPECT_TRUE(send_and_poll(encode_binary(two_robots(8, clock.now()))));
  const FeedStatistics s = receiver.statistics();
  EXPECT_EQ(s.accepted, 2u);
  EXPECT_EQ(s.out_of_order, 2u);
  EXPECT_EQ(s.stale, 1u);
  EXPECT_EQ(s.garbage, 1u);
  EXPECT_EQ(s.bad_version, 1u);
  EXPECT_EQ(s.wrong_length, 1u);
  EXPECT_NE(receiver.last_error().find("shorter than the 20-byte header"), std::string::npos);
  ASSERT_TRUE(receiver.fresh(0).has_value());
  EXPECT_EQ(receiver.fresh(0)->sequence, 8u);
  EXPECT_FALSE(receiver.latest(7).has_value()) << "robot 7 was never detected";
  // No more frames: the fix ages past the limit, the listener hears it once.
  clock.advance(milliseconds(201));
  receiver.poll(0ms);
  receiver.poll(0ms);
  EXPECT_EQ(stale_robots, std::vector<std::uint16_t>{0});
  EXPECT_FALSE(receiver.fresh(0).has_value());
  EXPECT_TRUE(receiver.latest(0).has_value());
  // A legacy datagram is accepted too (stamped on arrival).
  EXPECT_TRUE(send_and_poll(encode_legacy(two_robots(0, clock.now()))));
  EXPECT_TRUE(receiver.fresh(0).has_value());
}

// ---- issue 19: a camera key ----

const CameraKey& test_key() {
  static const CameraKey key("the lab's shared camera key, 42 bytes long");
  return key;
}

TEST(CameraKey, SignsVerifiesAndNamesABadFile) {
  const Bytes signed_frame = encode_binary(two_robots(3, milliseconds(5)), &test_key());
  ASSERT_EQ(signed_frame.size(), 20u + 2 * 20u + kTagSize);
  EXPECT_EQ(signed_frame[5], kFlagAuthenticated);
  EXPECT_EQ(decode_binary(signed_frame, &test_key()), two_robots(3, milliseconds(5)));
  EXPECT_EQ(decode_binary(signed_frame), two_robots(3, milliseconds(5)));  // read without a key
  auto fault_of = [](const Bytes& d, const CameraKey* key) {
    try {
      decode_binary(d, key);
    } catch (const FrameError& e) {
      return e.fault();
    }
    ADD_FAILURE() << "accepted";
    return FrameFault::kGarbage;
  };
  Bytes tampered = signed_frame;
  tampered[20 + 5] ^= 0x01;  // robot 0's x
  EXPECT_EQ(fault_of(tampered, &test_key()), FrameFault::kForged);
  Bytes bad_tag = signed_frame;
  bad_tag[20 + 2 * 20 + 3] ^= 0x80;  // a byte of the tag
  EXPECT_EQ(fault_of(bad_tag, &test_key()), FrameFault::kForged);
  const CameraKey other("another key, also long enough");
  EXPECT_EQ(fault_of(encode_binary(two_robots(3, milliseconds(5)), &other), &test_key()),
            FrameFault::kForged);
  EXPECT_EQ(fault_of(encode_binary(two_robots(3, milliseconds(5))), &test_key()),
            FrameFault::kUnauthenticated);
  Bytes stripped(signed_frame.begin(), signed_frame.end() - kTagSize);
  EXPECT_EQ(fault_of(stripped, &test_key()), FrameFault::kWrongLength);
  stripped[5] = 0;  // the flag cleared as well: unauthenticated
  EXPECT_EQ(fault_of(stripped, &test_key()), FrameFault::kUnauthenticated);
  Bytes unknown_flag = signed_frame;
  unknown_flag[5] = 0x81;
  EXPECT_EQ(fault_of(unknown_flag, nullptr), FrameFault::kBadField);

  EXPECT_THROW(CameraKey("short"), core::Error);
  const auto dir =
      std::filesystem::temp_directory_path() / ("coral-key-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "ok.key") << "  the lab's shared camera key, 42 bytes long\n";
    std::ofstream(dir / "short.key") << "tiny\n";
  }
  const CameraKey loaded = CameraKey::load(dir / "ok.key");  // white space is not the key's
  EXPECT_EQ(decode_binary(encode_binary(two_robots(1, milliseconds(0)), &loaded), &test_key()),
            two_robots(1, milliseconds(0)));
  try {
    CameraKey::load(dir / "short.key");
    ADD_FAILURE() << "a 4-byte key was taken";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.key"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
  }
  try {
    CameraKey::load(dir / "missing.key");
    ADD_FAILURE() << "a missing file was taken";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.key"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(FeedReceiver, WithAKeyIgnoresAndCountsForgedUnauthenticatedAndReplayedFrames) {
  sim::VirtualClock clock;
  FeedReceiverConfig config;
  config.port = 0;
  config.max_age = milliseconds(200);
  config.key = test_key();
  CameraFeedReceiver receiver(clock, config);
  UdpSender sender(kLocalBroadcast, receiver.port());
  std::vector<std::uint16_t> stale_robots;
  receiver.on_stale([&](std::uint16_t id) { stale_robots.push_back(id); });
  auto send_and_poll = [&](const Bytes& d) {
    sender.send(d);
    return receiver.poll(2000ms);
  };
  clock.advance(milliseconds(1000));
  const Bytes genuine = encode_binary(two_robots(5, clock.now()), &test_key());
  EXPECT_TRUE(send_and_poll(genuine));
  EXPECT_FALSE(send_and_poll(genuine));  // replayed as it was
  EXPECT_FALSE(send_and_poll(encode_binary(two_robots(4, clock.now()), &test_key())));  // older
  const CameraKey attacker("the attacker's guess at the key");
  // The attacker's frames: a far later sequence number, unsigned, signed with the wrong key,
  // legacy; none may renew a fix (nor block the camera's next frame by its sequence).
  EXPECT_FALSE(send_and_poll(encode_binary(two_robots(1000, clock.now()))));
  EXPECT_FALSE(send_and_poll(encode_binary(two_robots(1001, clock.now()), &attacker)));
  EXPECT_FALSE(send_and_poll(encode_legacy(two_robots(0, clock.now()))));
  EXPECT_TRUE(send_and_poll(encode_binary(two_robots(6, clock.now()), &test_key())));
  FeedStatistics s = receiver.statistics();
  EXPECT_EQ(s.accepted, 2u);
  EXPECT_EQ(s.replayed, 2u);
  EXPECT_EQ(s.unauthenticated, 2u);
  EXPECT_EQ(s.forged, 1u);
  EXPECT_EQ(s.out_of_order, 0u);
  // Under a flood of forged frames the fix ages: the robot agent is told to stop.
  for (int i = 0; i < 10; ++i) {
    clock.advance(milliseconds(30));
    Bytes forged =
        encode_binary(two_robots(static_cast<std::uint32_t>(7 + i), clock.now()), &test_key());
    forged[20 + 9] ^= 0x10;  // robot 0's y, moved after signing
    EXPECT_FALSE(send_and_poll(forged));
  }
  EXPECT_EQ(receiver.statistics().forged, 11u);
  EXPECT_EQ(stale_robots, std::vector<std::uint16_t>{0});
  EXPECT_FALSE(receiver.fresh(0).has_value());
  EXPECT_NE(receiver.last_error().find("does not verify"), std::string::npos);
}

TEST(FeedReceiver, AnExtremeCaptureTimeIsStaleNotAnOverflow) {  // found by camera_frame_fuzz
  sim::VirtualClock clock;
  FeedReceiverConfig config;
  config.port = 0;
  CameraFeedReceiver receiver(clock, config);
  clock.advance(milliseconds(1000));
  CameraFrame f = two_robots(1, sim::SimTime(0));
  f.capture_time_ns = INT64_MIN;
  EXPECT_FALSE(receiver.process(encode_binary(f)));
  EXPECT_EQ(receiver.statistics().stale, 1u);
}

TEST(SimulatedCamera, ZeroNoiseIsExact) {
  sim::RobotSimulator simulator({}, {{100, 100}, {100, 300}});
  SimulatedCamera camera(simulator);
  const std::vector<CameraFrame> frames = camera.run_until(milliseconds(1000));
  ASSERT_EQ(frames.size(), 31u);  // frames at 0, 33.3, …, 1000 ms
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].sequence, i + 1);
  EXPECT_EQ(frames.back().robots[1].x, 100.0);
  EXPECT_EQ(frames.back().robots[1].y, 300.0);
  EXPECT_TRUE(frames.back().robots[0].detected());
}

TEST(SimulatedCamera, NoiseStatisticsAndDeterminism) {
  auto run = [](std::uint64_t seed) {
    sim::RobotSimulator simulator({}, {{100, 100}, {300, 300}});
    SimulatedCameraConfig c;
    c.seed = seed;
    c.noise.position_stddev = 2.0;
    c.noise.latency = milliseconds(40);
    c.noise.latency_jitter = milliseconds(10);
    c.noise.drop_probability = 0.1;
    c.noise.burst_start = 0.01;
    c.noise.burst_end = 0.2;
    c.noise.miss_probability = 0.05;
    SimulatedCamera camera(simulator, c);
    auto frames = camera.run_until(milliseconds(100000));  // 3000 frames
    return std::make_tuple(frames, camera.captured(), camera.dropped());
  };
  const auto [frames, captured, dropped] = run(42);
  EXPECT_EQ(captured, 3001u);
  // Drops: 10 % independent plus bursts (stationary share 0.01/(0.01+0.2) ≈ 4.8 %).
  const double drop_rate = static_cast<double>(dropped) / captured;
  EXPECT_GT(drop_rate, 0.11);
  EXPECT_LT(drop_rate, 0.18);
  double sum = 0, sum2 = 0;
  int n = 0, missed = 0, late_overtaken = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const RobotObservation& r = frames[i].robots[0];
    if (i > 0 && frames[i].sequence < frames[i - 1].sequence) ++late_overtaken;
    if (!r.detected()) {
      ++missed;
      continue;
    }
    sum += r.x - 100.0;
    sum2 += (r.x - 100.0) * (r.x - 100.0);
    ++n;
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.15);
  EXPECT_NEAR(stddev, 2.0, 0.12);
  EXPECT_NEAR(static_cast<double>(missed) / frames.size(), 0.05, 0.015);
  EXPECT_GT(late_overtaken, 0)
      << "jitter larger than a third of the frame interval reorders frames";
  EXPECT_EQ(std::get<0>(run(42)), frames);
  EXPECT_NE(std::get<0>(run(43)), frames);
}

TEST(SimulatedCamera, IdentitiesSwapOnlyWhenClose) {
  sim::RobotSimulator simulator({}, {{100, 100}, {111, 100}, {300, 300}});
  SimulatedCameraConfig c;
  c.seed = 3;
  c.noise.swap_distance = 15.0;
  c.noise.swap_probability = 0.3;
  SimulatedCamera camera(simulator, c);
  int swaps = 0;
  for (const CameraFrame& f : camera.run_until(milliseconds(10000))) {
    if (f.robots[0].id == 1) ++swaps;
    EXPECT_EQ(f.robots[2].id, 2) << "the far robot keeps its identity";
  }
  EXPECT_GT(swaps, 60);
  EXPECT_LT(swaps, 120);  // 0.3 of 301 frames
}

TEST(CameraBroadcaster, SimulatedCameraOverUdp) {
  sim::VirtualClock clock;
  sim::RobotSimulator simulator({}, {{100, 100}, {100, 300}});
  SimulatedCamera camera(simulator);
  FeedReceiverConfig config;
  config.port = 0;
  CameraFeedReceiver a(clock, config);
  config.port = a.port();
  CameraFeedReceiver b(clock, config);
  CameraBroadcaster broadcaster(camera, kLocalBroadcast, a.port());
  clock.advance(milliseconds(100));
  EXPECT_EQ(broadcaster.run_until(clock.now()), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(a.poll(2000ms));
    EXPECT_TRUE(b.poll(2000ms));
  }
  ASSERT_TRUE(b.fresh(1).has_value());
  EXPECT_EQ(b.fresh(1)->observation.y, 300.0);
  EXPECT_EQ(a.statistics().accepted, 4u);
}

}  // namespace
}  // namespace coral::robots::camera
