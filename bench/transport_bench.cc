// Transport benchmark (issue 6): request→inform round trips and one-way throughput between two
// containers in separate MQTT connections through a private Mosquitto broker, and between two
// platforms over the FIPA HTTP MTP on loopback.
//   transport_bench [--round-trips N] [--messages M]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "platform/behaviour.h"
#include "platform/platform.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/mqtt/mqtt_container.h"
#include "transport/ping_agent.h"
#include "transport/testing/http_platform.h"
#include "transport/testing/mosquitto_broker.h"

using namespace coral;
using Clock = std::chrono::steady_clock;

namespace {

/// Counts what it receives and wakes a waiting thread.
class Sink : public platform::Agent {
 public:
  std::atomic<long> received{0};
  std::mutex mutex;
  std::condition_variable cv;
  bool wait_for(long n, std::chrono::seconds timeout) {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, timeout, [&] { return received.load() >= n; });
  }

 protected:
  void setup() override {
    add_behaviour(std::make_unique<Loop>(*this));
  }

 private:
  struct Loop : platform::CyclicBehaviour {
    explicit Loop(Sink& s) : sink(s) {}
    void action() override {
      bool any = false;
      while (sink.receive()) {
        any = true;
        sink.received.fetch_add(1);
      }
      if (any) {
        std::lock_guard lock(sink.mutex);
        sink.cv.notify_all();
      }
      block();
    }
    Sink& sink;
  };
};

struct Stats {
  double p50, p99, mean;
};

Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double v : us) sum += v;
  return {us[us.size() / 2], us[us.size() * 99 / 100], sum / us.size()};
}

Stats round_trips(platform::Platform& from, Sink& sink, const acl::AgentId& to, int n) {
  std::vector<double> us;
  acl::AclMessage request(acl::Performative::kRequest);
  request.sender = sink.aid();
  request.receivers = {to};
  request.content = "ping";
  request.protocol = "fipa-request";
  for (int i = 0; i < n + n / 10; ++i) {
    long before = sink.received.load();
    request.conversation_id = "c" + std::to_string(i);
    auto t0 = Clock::now();
    from.send(request);
    if (!sink.wait_for(before + 1, std::chrono::seconds(10))) {
      std::fprintf(stderr, "round trip %d timed out\n", i);
      std::exit(1);
    }
    if (i >= n / 10) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  return stats(us);
}

double throughput(platform::Platform& from, const acl::AgentId& sender, Sink& sink, int n) {
  acl::AclMessage inform(acl::Performative::kInform);
  inform.sender = sender;
  inform.receivers = {sink.aid()};
  inform.content = "(position 120 340)";
  long before = sink.received.load();
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) from.send(inform);
  if (!sink.wait_for(before + n, std::chrono::seconds(120))) {
    std::fprintf(stderr, "throughput: only %ld of %d arrived\n", sink.received.load() - before, n);
    std::exit(1);
  }
  return n / std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Site {
  std::unique_ptr<platform::Platform> platform;
  std::shared_ptr<transport::mqtt::MqttContainer> link;
};

Site mqtt_site(const std::string& url, const std::string& container, bool main) {
  platform::PlatformOptions po;
  po.name = "P";
  po.management_agents = main;
  po.scheduler.threads = 1;
  // No polling before a worker sleeps: an MQTT reply takes 100+ us, far longer than the 50 us
  // default spin, which only takes the CPU from Paho's threads and Mosquitto (3 platforms on 2
  // cores here: 205 -> 108 us p50 round trip). SPIN_US=50 measures the default.
  po.scheduler.spin = std::chrono::microseconds(0);
  if (const char* spin = std::getenv("SPIN_US")) po.scheduler.spin = std::chrono::microseconds(std::atoi(spin));
  Site s{std::make_unique<platform::Platform>(po), nullptr};
  transport::mqtt::MqttOptions mo;
  mo.url = url;
  mo.container = container;
  mo.main = main;
  s.link = std::make_shared<transport::mqtt::MqttContainer>(*s.platform, mo);
  if (!main) s.platform->add_transport(s.link);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 5000, messages = 100000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--round-trips")) n = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--messages")) messages = std::atoi(argv[i + 1]);
  }
  {
    transport::testing::MosquittoBroker broker;
    Site main = mqtt_site(broker.url(), "Main-Container", true);
    main.link->start();
    Site c1 = mqtt_site(broker.url(), "c1", false);
    c1.platform->create_agent<transport::PingAgent>("ping1");
    auto sink1 = c1.platform->create_agent<Sink>("sink1");
    c1.link->start();
    Site c2 = mqtt_site(broker.url(), "c2", false);
    auto sink2 = c2.platform->create_agent<Sink>("sink2");
    c2.link->start();
    Stats rt = round_trips(*c2.platform, *sink2, acl::AgentId("ping1@P"), n);
    std::printf("mqtt round trip c2->c1 (request->inform, %d): p50 %.1f us  p99 %.1f us  mean %.1f us\n",
                n, rt.p50, rt.p99, rt.mean);
    double mps = throughput(*c2.platform, sink2->aid(), *sink1, messages);
    std::printf("mqtt one-way throughput c2->c1 (%d informs): %.0f messages/s\n", messages, mps);
    c2.link->stop();
    c1.link->stop();
    main.link->stop();
  }
  {
    transport::testing::HttpPlatform http_a("A"), http_b("B");
    platform::Platform& a = http_a.platform;
    platform::Platform& b = http_b.platform;
    const auto& eb = http_b.endpoint;
    b.create_agent<transport::PingAgent>("ping");
    auto sink_b = b.create_agent<Sink>("sink");
    auto sink_a = a.create_agent<Sink>("sink");
    int hn = std::max(n / 5, 100);
    Stats rt = round_trips(a, *sink_a, acl::AgentId("ping@B", {eb.url()}), hn);
    std::printf("http round trip A->B (request->inform, %d): p50 %.1f us  p99 %.1f us  mean %.1f us\n",
                hn, rt.p50, rt.p99, rt.mean);
    acl::AclMessage inform(acl::Performative::kInform);
    int hm = messages / 5;
    inform.sender = sink_a->aid();
    inform.receivers = {acl::AgentId("sink@B", {eb.url()})};
    inform.content = "(position 120 340)";
    auto t0 = Clock::now();
    for (int i = 0; i < hm; ++i) a.send(inform);
    if (!sink_b->wait_for(hm, std::chrono::seconds(120))) return 1;
    std::printf("http one-way throughput A->B (%d informs): %.0f messages/s\n", hm,
                hm / std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return 0;
}
