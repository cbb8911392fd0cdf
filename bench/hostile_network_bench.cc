// Issue 19, measured side by side in one run: the ACC on net::HttpServer against the previous
// server (cpp-httplib, configured as HttpMtp::start was before this issue, answering through the
// same HttpMtp::handle_post) under slowloris, with idle connections and an oversize request; and
// the camera feed's receiver with and without the camera key (HMAC-SHA256).
//
//   hostile_network_bench [--round-trips N] [--baseline-round-trips N] [--skip-baseline]
//                         [--camera-only | --http-only] [--paced-seconds S]
//
// Slow connections are a real slowloris: a request line, then one more header byte every 500 ms
// on every connection, each one reopened when the server closes it. A round trip is a
// fipa-request from platform A to the ping agent of platform B and its inform back, both over
// the HTTP MTP; only B's ACC changes between the two columns.
#include <httplib.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/args.h"
#include "net/testing/raw_connection.h"
#include "platform/test_util.h"
#include "robots/camera/feed_receiver.h"
#include "robots/camera/frame_codec.h"
#include "robots/camera/udp.h"
#include "robots/sim/clock.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/ping_agent.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/mosquitto_broker.h"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace http_mtp = coral::transport::http_mtp;
namespace camera = coral::robots::camera;
using coral::net::testing::RawConnection;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

long status_field(const char* name) {  // VmRSS (kB) or Threads of this process
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(name, 0) == 0) return std::stol(line.substr(line.find(':') + 1));
  return -1;
}

// The ACC before issue 19: cpp-httplib with HttpMtp::start's settings, the same handler.
class OldAcc {
 public:
  OldAcc(http_mtp::HttpMtp& mtp, int port) {
    server_.set_keep_alive_max_count(1000000);
    server_.set_keep_alive_timeout(1);
    server_.set_tcp_nodelay(true);
    server_.set_payload_max_length(64 << 20);
    server_.Post(R"((?:[hH][tT][tT][pP]://[^/]*)?/acc)",
                 [&mtp](const httplib::Request& request, httplib::Response& response) {
                   auto r = mtp.handle_post(request.get_header_value("Content-Type"), request.body);
                   response.status = r.status;
                   response.set_content(r.message + "\r\n", "text/plain");
                 });
    server_.bind_to_port("127.0.0.1", port);
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::yield();
  }
  ~OldAcc() {
    server_.stop();
    thread_.join();
  }

 private:
  httplib::Server server_;
  std::thread thread_;
};

// Keeps `count` slowloris connections open to 127.0.0.1:port.
class Slowloris {
 public:
  Slowloris(int port, int count) : port_(port) {
    for (int i = 0; i < count; ++i) open_one();
    if (count > 0) thread_ = std::thread([this] { drip(); });
  }
  ~Slowloris() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::size_t reopened() const { return reopened_; }

 private:
  void open_one() {
    try {
      connections_.push_back(std::make_unique<RawConnection>(port_));
      connections_.back()->send("POST /acc HTTP/1.1\r\nHost: 127.0.0.1\r\nX-a: ");
    } catch (const std::exception&) {
    }
  }
  void drip() {
    while (!stop_) {
      const auto next = Clock::now() + 500ms;
      for (auto& c : connections_) {
        if (!c->send("a")) {
          try {
            c = std::make_unique<RawConnection>(port_);  // The server closed it: open another.
            c->send("POST /acc HTTP/1.1\r\nHost: 127.0.0.1\r\nX-a: ");
            ++reopened_;
          } catch (const std::exception&) {
          }
        }
      }
      while (!stop_ && Clock::now() < next) std::this_thread::sleep_for(20ms);  // the attack's pace
    }
  }
  int port_;
  std::vector<std::unique_ptr<RawConnection>> connections_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> reopened_{0};
};

struct Latencies {
  std::vector<double> ms;
  int timeouts = 0;
  double percentile(double p) const {
    if (ms.empty()) return -1;
    std::vector<double> s = ms;
    std::sort(s.begin(), s.end());
    return s[std::min(s.size() - 1, static_cast<std::size_t>(p * static_cast<double>(s.size())))];
  }
};

// Platform A (client) and platform B (ping agent), B's ACC new or old.
struct Pair {
  coral::platform::testing::Inbox inbox;  // first: outlives the platform whose agent fills it
  coral::transport::testing::HttpPlatform a{"A"};
  coral::platform::Platform b;
  http_mtp::HttpMtp b_mtp;
  std::unique_ptr<OldAcc> old_acc;
  int b_port;
  std::shared_ptr<coral::platform::testing::LambdaAgent> client;

  static coral::platform::PlatformOptions options(int port) {
    coral::platform::PlatformOptions o;
    o.name = "B";
    o.addresses = {"http://127.0.0.1:" + std::to_string(port) + "/acc"};
    o.scheduler.threads = 1;
    return o;
  }
  Pair(bool old, int port) : b(options(port)), b_mtp(b, {"127.0.0.1", port}), b_port(port) {
    if (old)
      old_acc = std::make_unique<OldAcc>(b_mtp, port);
    else
      b_mtp.start();
    b.add_transport(b_mtp.transport());
    b.create_agent<coral::transport::PingAgent>("ping");
    client = a.platform.create_agent<coral::platform::testing::LambdaAgent>(
        "client", coral::platform::testing::collect_into(inbox));
  }
  ~Pair() { b_mtp.stop(); }

  Latencies round_trips(int n, std::chrono::milliseconds limit) {
    Latencies out;
    for (int i = 0; i < n; ++i) {
      coral::acl::AclMessage request(coral::acl::Performative::kRequest);
      request.sender = client->aid();
      request.receivers = {
          coral::acl::AgentId("ping@B", {"http://127.0.0.1:" + std::to_string(b_port) + "/acc"})};
      request.content = "ping";
      const std::size_t before = inbox.messages().size();
      const auto start = Clock::now();
      a.platform.send(request);
      if (inbox.wait_for(before + 1, limit))
        out.ms.push_back(ms(Clock::now() - start));
      else
        ++out.timeouts;
    }
    return out;
  }
};

std::string latency_text(const Latencies& l) {
  char text[160];
  if (l.ms.empty())
    std::snprintf(text, sizeof text, "no answer (%d of %d timed out)", l.timeouts, l.timeouts);
  else
    std::snprintf(text, sizeof text, "p50 %8.2f ms  p99 %8.2f ms  (%zu answered, %d timed out)",
                  l.percentile(0.5), l.percentile(0.99), l.ms.size(), l.timeouts);
  return text;
}

void http_part(int round_trips, int baseline_round_trips, bool baseline) {
  std::printf("== HTTP ACC under abuse (request→inform round trips, A → ping@B → A)\n");
  for (int slow : {0, 50, 500}) {
    for (bool old : {false, true}) {
      if (old && !baseline) continue;
      const int port = coral::transport::testing::free_port();
      Pair pair(old, port);
      pair.round_trips(3, 10s);  // warm: connections open, code paths hot
      Slowloris attack(port, slow);
      const int n = old ? baseline_round_trips : round_trips;
      Latencies l = pair.round_trips(n, 12s);
      std::printf(
          "%-15s %3d slow connections: %s; slow ones reopened after the server closed "
          "them: %zu\n",
          old ? "cpp-httplib" : "net::HttpServer", slow, latency_text(l).c_str(),
          attack.reopened());
      std::fflush(stdout);
    }
  }

  std::printf("\n== 1000 idle connections (this process: both platforms and the clients)\n");
  for (bool old : {false, true}) {
    if (old && !baseline) continue;
    const int port = coral::transport::testing::free_port();
    Pair pair(old, port);
    pair.round_trips(3, 10s);
    const long rss0 = status_field("VmRSS"), threads0 = status_field("Threads");
    std::vector<RawConnection> idle;
    for (int i = 0; i < 1000; ++i) idle.emplace_back(port);
    Latencies l = pair.round_trips(20, 12s);  // with the 1000 open
    const long rss1 = status_field("VmRSS"), threads1 = status_field("Threads");
    std::printf("%-15s RSS %+6ld kB (%ld → %ld), threads %ld → %ld; round trips meanwhile: %s\n",
                old ? "cpp-httplib" : "net::HttpServer", rss1 - rss0, rss0, rss1, threads0,
                threads1, latency_text(l).c_str());
  }

  std::printf("\n== Oversize request (Content-Length: 99999999999): time to the refusal\n");
  for (bool old : {false, true}) {
    if (old && !baseline) continue;
    const int port = coral::transport::testing::free_port();
    Pair pair(old, port);
    std::vector<double> times;
    int statuses[2] = {0, 0};
    const int tries = old ? 3 : 50;
    for (int i = 0; i < tries; ++i) {
      RawConnection c(port);
      const auto start = Clock::now();
      c.send(
          "POST /acc HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: multipart/mixed\r\n"
          "Content-Length: 99999999999\r\n\r\n");
      auto response = c.read_response(12s);
      times.push_back(ms(Clock::now() - start));
      statuses[i == 0 ? 0 : 1] = response ? coral::net::testing::status_of(*response) : 0;
    }
    std::sort(times.begin(), times.end());
    std::printf("%-15s median %9.3f ms, max %9.3f ms over %d; status %d%s\n",
                old ? "cpp-httplib" : "net::HttpServer", times[times.size() / 2], times.back(),
                tries, statuses[1] ? statuses[1] : statuses[0],
                statuses[0] == 0 ? " (no answer within 12 s)" : "");
  }
}

// ---- the camera ----

camera::CameraFrame frame_of(std::uint32_t sequence, std::int64_t t, int robots) {
  camera::CameraFrame f;
  f.sequence = sequence;
  f.capture_time_ns = t;
  for (int i = 0; i < robots; ++i)
    f.robots.push_back({static_cast<std::uint16_t>(i), camera::DetectionStatus::kDetected, 10.0 + i,
                        20.0 + i, 1.0 * i, 0.5});
  return f;
}

void camera_part(int paced_seconds) {
  std::printf("\n== Camera feed, 100 robots a frame (one %zu-byte datagram; %zu signed)\n",
              camera::encode_binary(frame_of(1, 0, 100)).size(),
              camera::encode_binary(frame_of(1, 0, 100), nullptr).size() + camera::kTagSize);
  const camera::CameraKey key("the lab's shared camera key, for the benchmark");
  const int n = 60000;
  // Pre-encoded datagrams (the camera's cost is not the receiver's).
  auto datagrams = [&](const camera::CameraKey* k) {
    std::vector<camera::Bytes> out;
    for (int i = 0; i < n; ++i) out.push_back(camera::encode_binary(frame_of(i + 1, 0, 100), k));
    return out;
  };
  const auto plain = datagrams(nullptr), signed_ = datagrams(&key);
  double per_datagram_us[2] = {0, 0}, hmac_us = 0;
  {  // the HMAC alone
    const auto start = Clock::now();
    for (const auto& d : signed_)
      if (!key.verify(std::span(d).first(d.size() - camera::kTagSize),
                      std::span(d).last(camera::kTagSize)))
        std::abort();
    hmac_us = ms(Clock::now() - start) * 1000.0 / n;
  }
  // The receiver's processing alone (no socket): decode, order, authenticate, keep the fixes.
  double process_us[2] = {0, 0};
  for (int with_key = 0; with_key < 2; ++with_key) {
    coral::robots::sim::VirtualClock clock;
    camera::FeedReceiverConfig config;
    config.port = 0;
    config.max_age = coral::robots::sim::milliseconds(1e9);
    if (with_key) config.key = key;
    camera::CameraFeedReceiver receiver(clock, config);
    const auto& all = with_key ? signed_ : plain;
    const auto start = Clock::now();
    for (const auto& d : all)
      if (!receiver.process(d)) std::abort();
    process_us[with_key] = ms(Clock::now() - start) * 1000.0 / n;
    std::printf("%-22s %8.0f datagrams/s processed (%.2f µs each: decode, order, %skeep fixes)\n",
                with_key ? "with --camera-key" : "without a key (v1)", 1e6 / process_us[with_key],
                process_us[with_key], with_key ? "verify the HMAC, " : "");
  }
  // The receiver over real UDP on loopback: a sender thread and the receiver's poll loop.
  for (int with_key = 0; with_key < 2; ++with_key) {
    coral::robots::sim::VirtualClock clock;
    camera::FeedReceiverConfig config;
    config.port = 0;
    config.max_age = coral::robots::sim::milliseconds(1e9);
    if (with_key) config.key = key;
    camera::CameraFeedReceiver receiver(clock, config);
    const auto& sent = with_key ? signed_ : plain;
    // The sender sends bursts the socket buffer holds, each once the receiver took the last.
    std::atomic<std::size_t> taken{0};
    std::atomic<bool> done{false};
    std::thread sender([&] {
      camera::UdpSender out("127.0.0.1", receiver.port());
      for (std::size_t i = 0; i < sent.size(); ++i) {
        out.send(sent[i]);
        if (i % 50 == 49) {  // up to 5 ms for the receiver to catch up (a lost datagram is lost)
          const auto burst = Clock::now();
          while (!done && taken.load() + 5 < i && Clock::now() - burst < 5ms)
            std::this_thread::yield();
        }
      }
    });
    timespec cpu0{}, cpu1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
    const auto start = Clock::now();
    std::size_t seen = 0;
    while (seen < static_cast<std::size_t>(n) && Clock::now() - start < 60s) {
      if (!receiver.poll(200ms) && seen > 0 && taken.load() == seen && done) break;
      const auto s = receiver.statistics();
      seen = s.frames() + s.malformed() + s.inauthentic();
      taken = seen;
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
    const double elapsed = ms(Clock::now() - start);
    const double cpu_ms = (cpu1.tv_sec - cpu0.tv_sec) * 1e3 + (cpu1.tv_nsec - cpu0.tv_nsec) / 1e6;
    done = true;
    sender.join();
    const auto s = receiver.statistics();
    per_datagram_us[with_key] = cpu_ms * 1000.0 / static_cast<double>(s.accepted);
    std::printf(
        "%-22s %8.0f datagrams per CPU-second of the receiver (%.2f µs each; %8.0f/s "
        "wall); %zu of %d taken, %zu refused\n",
        with_key ? "with --camera-key" : "without a key (v1)",
        static_cast<double>(s.accepted) / (cpu_ms / 1000.0), per_datagram_us[with_key],
        static_cast<double>(s.accepted) / (elapsed / 1000.0), s.accepted, n,
        s.inauthentic() + s.malformed());
  }
  // At the target's rate: 100 robots × 60 Hz. Two receivers side by side (without and with the
  // key), each in its own thread polling as the robot process's FeedPump does (20 ms timeouts),
  // one sender pacing the same frames to both every 1/60 s; each receiver thread's CPU is read
  // from its own clock. Here every datagram wakes its receiver from sleep, as on a robot.
  double paced_us[2] = {0, 0};
  {
    const int paced = std::min(paced_seconds * 60, n);  // the pre-encoded frames
    coral::robots::sim::VirtualClock clock;
    std::vector<std::unique_ptr<camera::CameraFeedReceiver>> receivers;
    for (int with_key = 0; with_key < 2; ++with_key) {
      camera::FeedReceiverConfig config;
      config.port = 0;
      config.max_age = coral::robots::sim::milliseconds(1e9);
      if (with_key) config.key = key;
      receivers.push_back(std::make_unique<camera::CameraFeedReceiver>(clock, config));
    }
    std::atomic<bool> done{false};
    double cpu_ms[2] = {0, 0};
    std::size_t accepted[2] = {0, 0};
    std::vector<std::thread> threads;
    for (int with_key = 0; with_key < 2; ++with_key)
      threads.emplace_back([&, with_key] {
        auto& receiver = *receivers[with_key];
        timespec cpu0{}, cpu1{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
        while (!done.load()) receiver.poll(20ms);
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
        cpu_ms[with_key] = (cpu1.tv_sec - cpu0.tv_sec) * 1e3 + (cpu1.tv_nsec - cpu0.tv_nsec) / 1e6;
        accepted[with_key] = receiver.statistics().accepted;
      });
    {
      camera::UdpSender to_plain("127.0.0.1", receivers[0]->port());
      camera::UdpSender to_keyed("127.0.0.1", receivers[1]->port());
      auto next = Clock::now();
      for (int i = 0; i < paced; ++i) {
        next += std::chrono::microseconds(16667);
        std::this_thread::sleep_until(next);
        // Alternate which receiver is sent to first, so neither always wakes second.
        if (i % 2) {
          to_plain.send(plain[i]);
          to_keyed.send(signed_[i]);
        } else {
          to_keyed.send(signed_[i]);
          to_plain.send(plain[i]);
        }
      }
      std::this_thread::sleep_for(100ms);  // the last datagrams' processing, then stop
    }
    done = true;
    for (auto& t : threads) t.join();
    for (int with_key = 0; with_key < 2; ++with_key) {
      paced_us[with_key] = cpu_ms[with_key] * 1000.0 / static_cast<double>(accepted[with_key]);
      std::printf(
          "%-22s at 60 Hz for %d s: %zu of %d taken, the receiver thread's CPU %.2f ms "
          "(%.2f µs a datagram, %.3f %% of one core)\n",
          with_key ? "with --camera-key" : "without a key (v1)", paced_seconds, accepted[with_key],
          paced, cpu_ms[with_key], paced_us[with_key], cpu_ms[with_key] / (10.0 * paced_seconds));
    }
    std::printf(
        "at 100 robots × 60 Hz: the key's extra CPU %.2f µs a datagram = %.1f %% of the keyed "
        "receiver's time; HMAC alone %.2f µs = %.1f %%\n",
        paced_us[1] - paced_us[0], 100.0 * (paced_us[1] - paced_us[0]) / paced_us[1], hmac_us,
        100.0 * hmac_us / paced_us[1]);
  }
  const double share = hmac_us / per_datagram_us[1];
  std::printf(
      "keyed/unkeyed processing %.2f; the key's extra cost %.2f µs = %.1f %% of the keyed "
      "receiver's CPU a datagram over UDP\n",
      process_us[1] / process_us[0], process_us[1] - process_us[0],
      100.0 * (process_us[1] - process_us[0]) / per_datagram_us[1]);
  std::printf(
      "HMAC-SHA256 verify alone: %.2f µs a datagram = %.1f %% of the keyed receiver's "
      "%.2f µs of CPU (unkeyed %.2f µs; ratio keyed/unkeyed %.2f)\n",
      hmac_us, 100.0 * share, per_datagram_us[1], per_datagram_us[0],
      per_datagram_us[1] / per_datagram_us[0]);
  std::printf(
      "at 100 robots × 60 Hz (60 such datagrams a second to every receiver): HMAC %.3f "
      "ms of CPU a second, %.4f %% of one core\n",
      hmac_us * 60 / 1000.0, hmac_us * 60 / 1e4);
}

}  // namespace

int main(int argc, char** argv) {
  int round_trips = 200, baseline_round_trips = 5;
  int paced_seconds = 20;
  bool baseline = true, http = true, cam = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // The number after `a` (a whole number from 1), or the argument is refused.
    auto number = [&](int& out) {
      return i + 1 < argc && coral::bench::whole_number(argv[++i], 1, 1000000, out);
    };
    bool ok = true;
    if (a == "--round-trips")
      ok = number(round_trips);
    else if (a == "--baseline-round-trips")
      ok = number(baseline_round_trips);
    else if (a == "--paced-seconds")
      ok = number(paced_seconds);
    else if (a == "--skip-baseline")
      baseline = false;
    else if (a == "--camera-only")
      http = false;
    else if (a == "--http-only")
      cam = false;
    else
      ok = false;
    if (!ok) {
      std::fprintf(stderr,
                   "hostile_network_bench: unknown argument %s, or no whole number from 1 after "
                   "it\n",
                   a.c_str());
      return 2;
    }
  }
  rlimit files{};
  getrlimit(RLIMIT_NOFILE, &files);
  files.rlim_cur = files.rlim_max;  // 500 slow + 1000 idle connections, both ends in this process
  setrlimit(RLIMIT_NOFILE, &files);
  spdlog::set_level(spdlog::level::err);
  if (http) http_part(round_trips, baseline_round_trips, baseline);
  if (cam) camera_part(paced_seconds);
  return 0;
}
