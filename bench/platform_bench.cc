// Agent platform benchmarks (issue 5):
//   * request -> inform round trip between agent pairs in one container: p50/p99 latency and
//     throughput with 1, 10 and 1000 pairs;
//   * memory and CPU of 10 000 idle agents (each blocked in a receive behaviour).
// Usage: platform_bench [seconds-per-run] [threads]   Prints a readable table and JSON lines.

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "platform/platform.h"

namespace {

using namespace coral;
using platform::Agent;
using platform::Behaviour;
using Clock = std::chrono::steady_clock;

// Shared results of one run.
struct Run {
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::vector<double> latencies_us;  // all round trips
  std::atomic<long> round_trips{0};
};

class Ponger : public Agent {
 protected:
  void setup() override {
    add_behaviour(std::make_unique<platform::LambdaCyclic>([this](Behaviour& self) {
      while (auto m = receive()) {
        acl::AclMessage reply = m->create_reply(acl::Performative::kInform);
        reply.content = m->content;
        send(std::move(reply));
      }
      self.block();
    }));
  }
};

class Pinger : public Agent {
 public:
  Pinger(Run& run, acl::AgentId peer) : run_(run), peer_(std::move(peer)) {}

 protected:
  void setup() override {
    latencies_.reserve(1 << 16);
    add_behaviour(std::make_unique<platform::LambdaCyclic>([this](Behaviour& self) {
      if (!started_) {
        started_ = true;
        ping();
      }
      while (auto m = receive()) {
        auto now = Clock::now();
        latencies_.push_back(std::chrono::duration<double, std::micro>(now - sent_).count());
        run_.round_trips.fetch_add(1, std::memory_order_relaxed);
        if (run_.stop.load(std::memory_order_relaxed)) {
          std::lock_guard lock(run_.mutex);
          run_.latencies_us.insert(run_.latencies_us.end(), latencies_.begin(), latencies_.end());
          latencies_.clear();
          stopped_ = true;
        } else {
          ping();
        }
      }
      self.block();
    }));
  }

 private:
  void ping() {
    acl::AclMessage request(acl::Performative::kRequest);
    request.receivers = {peer_};
    request.protocol = "fipa-request";
    request.conversation_id = "bench";
    request.content = "(ping)";
    sent_ = Clock::now();
    send(std::move(request));
  }
  Run& run_;
  acl::AgentId peer_;
  Clock::time_point sent_;
  std::vector<double> latencies_;
  bool started_ = false, stopped_ = false;
};

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

void round_trip(int pairs, double seconds, size_t threads) {
  platform::PlatformOptions options;
  options.name = "bench";
  options.scheduler.threads = threads;
  Run run;
  {
    platform::Platform p(options);
    for (int i = 0; i < pairs; ++i) p.create_agent<Ponger>("pong" + std::to_string(i));
    auto start = Clock::now();
    for (int i = 0; i < pairs; ++i)
      p.create_agent<Pinger>("ping" + std::to_string(i), run,
                             p.make_aid("pong" + std::to_string(i)));
    // Warm up a little, then count.
    while (Clock::now() - start < std::chrono::milliseconds(200)) {
    }
    long before = run.round_trips.load();
    auto t0 = Clock::now();
    while (Clock::now() - t0 < std::chrono::duration<double>(seconds)) {
      struct timespec ts {
        0, 10'000'000
      };
      nanosleep(&ts, nullptr);
    }
    long counted = run.round_trips.load() - before;
    double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    run.stop = true;
    // Wait until every pinger has reported (each gets one more reply at most).
    for (int spin = 0; spin < 500; ++spin) {
      {
        std::lock_guard lock(run.mutex);
        if (!run.latencies_us.empty() && spin > 5) break;
      }
      struct timespec ts {
        0, 2'000'000
      };
      nanosleep(&ts, nullptr);
    }
    std::vector<double> lat;
    {
      std::lock_guard lock(run.mutex);
      lat = run.latencies_us;
    }
    double p50 = percentile(lat, 0.50), p99 = percentile(lat, 0.99);
    std::printf(
        "%5d pairs  %zu threads  p50 %7.2f us  p99 %8.2f us  %10.0f round trips/s  (%zu samples)\n",
        pairs, threads, p50, p99, counted / elapsed, lat.size());
    std::printf(
        "{\"bench\": \"round_trip\", \"pairs\": %d, \"threads\": %zu, \"p50_us\": %.3f, "
        "\"p99_us\": %.3f, "
        "\"round_trips_per_s\": %.0f}\n",
        pairs, threads, p50, p99, counted / elapsed);
    std::fflush(stdout);
  }
}

long rss_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return 0;
}

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_utime.tv_usec / 1e6 + usage.ru_stime.tv_sec +
         usage.ru_stime.tv_usec / 1e6;
}

void idle_agents(int count, double seconds, size_t threads) {
  platform::PlatformOptions options;
  options.name = "idle";
  options.scheduler.threads = threads;
  platform::Platform p(options);
  long before = rss_kib();
  std::vector<std::shared_ptr<Agent>> agents;
  agents.reserve(count);
  for (int i = 0; i < count; ++i)
    agents.push_back(p.create_agent<Ponger>("idle" + std::to_string(i)));
  for (auto& a : agents)
    a->wait_for_state(platform::AgentState::kWaiting, std::chrono::seconds(10));
  long after = rss_kib();
  double cpu0 = cpu_seconds();
  auto t0 = Clock::now();
  struct timespec ts {
    static_cast<time_t>(seconds), static_cast<long>((seconds - static_cast<long>(seconds)) * 1e9)
  };
  nanosleep(&ts, nullptr);
  double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  double cpu = (cpu_seconds() - cpu0) / wall * 100.0;
  double mb = (after - before) / 1024.0;
  std::printf("%d idle agents: %.1f MB resident (%.0f bytes/agent), CPU %.2f %% over %.1f s\n",
              count, mb, (after - before) * 1024.0 / count, cpu, wall);
  std::printf(
      "{\"bench\": \"idle_agents\", \"agents\": %d, \"rss_mb\": %.2f, \"bytes_per_agent\": %.0f, "
      "\"cpu_percent\": %.3f}\n",
      count, mb, (after - before) * 1024.0 / count, cpu);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = argc > 1 ? std::atof(argv[1]) : 2.0;
  size_t threads = argc > 2 ? static_cast<size_t>(std::atoi(argv[2])) : 0;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (int pairs : {1, 10, 1000}) round_trip(pairs, seconds, threads);
  idle_agents(10000, seconds, threads);
  return 0;
}
