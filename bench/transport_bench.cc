// Transport benchmark (issue 6): request→inform round trips and one-way throughput between two
// containers in separate MQTT connections through a private Mosquitto broker, and between two
// platforms over the FIPA HTTP MTP on loopback. Side by side in the same run, through the same
// broker: the same ping-pong written directly on Paho MQTT C++ (no coral: the floor of any
// Paho-based transport), and the throughput with batching off (batch_bytes = 0).
//   transport_bench [--round-trips N] [--messages M]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <mqtt/async_client.h>

#include "platform/behaviour.h"
#include "platform/platform.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/mqtt/mqtt_container.h"
#include "transport/mqtt/socket_options.h"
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
  void setup() override { add_behaviour(std::make_unique<Loop>(*this)); }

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

/// Runs round trips itself: sends a request, and on each reply records the time and sends the
/// next, so the measured path is agent → agent → agent with no outside thread.
class Pinger : public platform::Agent {
 public:
  Pinger(acl::AgentId to, int count) : to_(std::move(to)), count_(count) {}
  std::vector<double> us;
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  void wait() {
    std::unique_lock lock(mutex);
    if (!cv.wait_for(lock, std::chrono::seconds(120), [&] { return done; })) {
      std::fprintf(stderr, "pinger: only %zu of %d round trips\n", us.size(), count_);
      std::exit(1);
    }
  }

 protected:
  void setup() override {
    send_next();
    add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& self) {
      auto reply = receive();
      if (!reply) {
        self.block();
        return;
      }
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0_).count());
      if (static_cast<int>(us.size()) < count_) {
        send_next();
        return;
      }
      std::lock_guard lock(mutex);
      done = true;
      cv.notify_all();
      self.block();
    }));
  }

 private:
  void send_next() {
    acl::AclMessage request(acl::Performative::kRequest);
    request.receivers = {to_};
    request.content = "ping";
    request.protocol = "fipa-request";
    request.conversation_id = "c" + std::to_string(us.size());
    t0_ = Clock::now();
    send(std::move(request));
  }
  acl::AgentId to_;
  int count_;
  Clock::time_point t0_;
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

Stats after_warm_up(std::vector<double> us) {
  us.erase(us.begin(), us.begin() + static_cast<long>(us.size() / 11));
  return stats(std::move(us));
}

// The same ping-pong on Paho alone: client a publishes 200 bytes to t/b, b's callback publishes
// them back to t/a, a's callback records the time and publishes the next (QoS 1, MQTT v5,
// TCP_NODELAY as in MqttContainer).
::mqtt::connect_options paho_connect_options() {
  ::mqtt::connect_options connect;
  connect.set_mqtt_version(MQTTVERSION_5);
  // The containers' keep-alive (2 s). Paho C checks the keep-alives of all the clients of a
  // process on one timer, set from the keep-alive of the latest connect: the default 60 s here
  // would space the containers' pings 5 s apart, and the broker would drop them after 3 s.
  connect.set_keep_alive_interval(2);
  return connect;
}

// The echoing half of the Paho ping-pong: republishes what comes on `tag`/b to `tag`/a.
std::unique_ptr<::mqtt::async_client> paho_echo(const std::string& url, const std::string& tag) {
  auto b = std::make_unique<::mqtt::async_client>(url, "bench.echo." + tag,
                                                  ::mqtt::create_options(MQTTVERSION_5));
  auto* raw = b.get();
  b->set_message_callback([raw, tag](::mqtt::const_message_ptr m) {
    raw->publish(tag + "/a", m->get_payload(), 1, false);
  });
  b->connect(paho_connect_options())->wait();
  transport::mqtt::enable_tcp_nodelay(transport::mqtt::port_of(url));
  b->subscribe(tag + "/b", 1)->wait();
  return b;
}

// A child process, forked before this process uses Paho (Paho's threads do not survive a
// fork): runs `body` once, says so on a pipe, and lives until the parent closes the other one.
struct Child {
  pid_t pid = -1;
  int release = -1;
  template <class F>
  explicit Child(F body) {
    int ready[2], hold[2];
    if (::pipe(ready) != 0 || ::pipe(hold) != 0) std::exit(1);
    pid = ::fork();
    if (pid == 0) {
      ::close(ready[0]);
      ::close(hold[1]);
      {
        auto keep = body();
        char byte = 1;
        if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
        while (::read(hold[0], &byte, 1) > 0) {
        }
      }
      ::_exit(0);
    }
    ::close(ready[1]);
    ::close(hold[0]);
    release = hold[1];
    ready_fd = ready[0];
  }
  void wait_ready() {
    char byte;
    if (::read(ready_fd, &byte, 1) != 1) {
      std::fprintf(stderr, "a child process of the benchmark failed\n");
      std::exit(1);
    }
    ::close(ready_fd);
  }
  ~Child() {
    ::close(release);
    int status;
    ::waitpid(pid, &status, 0);
  }
  int ready_fd = -1;
};

// The same ping-pong on Paho alone: client a publishes 200 bytes to `tag`/b, the echo (here, or in
// another process) publishes them back to `tag`/a, a's callback records the time and publishes the
// next (QoS 1, MQTT v5, TCP_NODELAY as in MqttContainer).
Stats paho_ping_pong(const std::string& url, int n, const std::string& tag, bool echo_here) {
  ::mqtt::create_options create(MQTTVERSION_5);
  ::mqtt::async_client a(url, "bench.a." + tag, create);
  std::unique_ptr<::mqtt::async_client> b;
  if (echo_here) b = paho_echo(url, tag);
  ::mqtt::connect_options connect = paho_connect_options();
  std::string payload(200, 'x');
  std::vector<double> us;
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  Clock::time_point t0;
  a.set_message_callback([&](::mqtt::const_message_ptr) {
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (static_cast<int>(us.size()) < n + n / 10) {
      t0 = Clock::now();
      a.publish(tag + "/b", payload, 1, false);
      return;
    }
    std::lock_guard lock(mutex);
    done = true;
    cv.notify_all();
  });
  a.connect(connect)->wait();
  transport::mqtt::enable_tcp_nodelay(transport::mqtt::port_of(url));
  a.subscribe(tag + "/a", 1)->wait();
  t0 = Clock::now();
  a.publish(tag + "/b", payload, 1, false);
  {
    std::unique_lock lock(mutex);
    if (!cv.wait_for(lock, std::chrono::seconds(120), [&] { return done; })) std::exit(1);
  }
  a.disconnect()->wait();
  if (b) b->disconnect()->wait();
  return after_warm_up(us);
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
    if (i >= n / 10)
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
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

Site mqtt_site(const std::string& url, const std::string& container, bool main,
               std::size_t batch_bytes = transport::mqtt::MqttOptions{}.batch_bytes) {
  platform::PlatformOptions po;
  po.name = "P";
  po.management_agents = main;
  po.scheduler.threads = 1;
  // No polling before a worker sleeps: an MQTT reply takes 100+ us, far longer than the 50 us
  // default spin, which only takes the CPU from Paho's threads and Mosquitto (3 platforms on 2
  // cores here: 205 -> 108 us p50 round trip). SPIN_US=50 measures the default.
  po.scheduler.spin = std::chrono::microseconds(0);
  if (const char* spin = std::getenv("SPIN_US"))
    po.scheduler.spin = std::chrono::microseconds(std::atoi(spin));
  Site s{std::make_unique<platform::Platform>(po), nullptr};
  transport::mqtt::MqttOptions mo;
  mo.url = url;
  mo.container = container;
  mo.main = main;
  mo.batch_bytes = batch_bytes;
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
    // Before any Paho client here: a container (p1, with a ping agent) and a Paho echo client,
    // each in a process of its own, as deployed.
    Child remote_container([&] {
      auto site = std::make_shared<Site>(mqtt_site(broker.url(), "p1", false));
      site->platform->create_agent<transport::PingAgent>("pingp");
      site->link->start();
      return site;
    });
    Child remote_echo(
        [&] { return std::shared_ptr<::mqtt::async_client>(paho_echo(broker.url(), "bench/x")); });
    Site main = mqtt_site(broker.url(), "Main-Container", true);
    main.link->start();
    Site c1 = mqtt_site(broker.url(), "c1", false);
    c1.platform->create_agent<transport::PingAgent>("ping1");
    auto sink1 = c1.platform->create_agent<Sink>("sink1");
    c1.link->start();
    Site c2 = mqtt_site(broker.url(), "c2", false);
    auto sink2 = c2.platform->create_agent<Sink>("sink2");
    c2.link->start();
    Site c3 = mqtt_site(broker.url(), "c3", false, 0);
    auto sink3 = c3.platform->create_agent<Sink>("sink3");
    c3.link->start();
    Site c4 = mqtt_site(broker.url(), "c4", false, 0);
    auto sink4 = c4.platform->create_agent<Sink>("sink4");
    c4.link->start();

    // Round trips, coral and Paho alone interleaved in two rounds each.
    std::vector<double> coral_p50, paho_p50;
    Stats coral_rt{}, paho_rt{};
    for (int round = 0; round < 2; ++round) {
      auto pinger = c2.platform->create_agent<Pinger>("pinger" + std::to_string(round),
                                                      acl::AgentId("ping1@P"), n + n / 10);
      pinger->wait();
      coral_rt = after_warm_up(pinger->us);
      paho_rt = paho_ping_pong(broker.url(), n, "bench/in", true);
      coral_p50.push_back(coral_rt.p50);
      paho_p50.push_back(paho_rt.p50);
      std::printf(
          "mqtt round trip c2->c1 agent to agent (request->inform, %d): p50 %.1f us  p99 %.1f us  "
          "mean %.1f us\n",
          n, coral_rt.p50, coral_rt.p99, coral_rt.mean);
      std::printf(
          "paho alone ping-pong (same broker, QoS 1, %d):              p50 %.1f us  p99 %.1f us  "
          "mean %.1f us\n",
          n, paho_rt.p50, paho_rt.p99, paho_rt.mean);
    }
    std::printf("mqtt round trip p50, coral / paho alone: %.2f and %.2f\n",
                coral_p50[0] / paho_p50[0], coral_p50[1] / paho_p50[1]);
    // Across processes: c2 here to the ping agent of container p1 in another process, and Paho
    // alone to an echo client in another process.
    remote_container.wait_ready();
    remote_echo.wait_ready();
    for (int round = 0; round < 2; ++round) {
      auto pinger = c2.platform->create_agent<Pinger>("xpinger" + std::to_string(round),
                                                      acl::AgentId("pingp@P"), n + n / 10);
      pinger->wait();
      Stats x = after_warm_up(pinger->us);
      Stats px = paho_ping_pong(broker.url(), n, "bench/x", false);
      std::printf(
          "mqtt round trip c2->p1, p1 in another process (%d):           p50 %.1f us  p99 %.1f us  "
          "mean %.1f us\n",
          n, x.p50, x.p99, x.mean);
      std::printf(
          "paho alone ping-pong, echo in another process (%d):          p50 %.1f us  p99 %.1f us  "
          "mean %.1f us\n",
          n, px.p50, px.p99, px.mean);
      std::printf("across processes p50, coral / paho alone: %.2f\n", x.p50 / px.p50);
    }
    // The old measurement (a thread outside the platform sends, and waits on the reply).
    Stats rt = round_trips(*c2.platform, *sink2, acl::AgentId("ping1@P"), n / 2);
    std::printf(
        "mqtt round trip from a thread outside the platform (%d): p50 %.1f us  p99 %.1f us\n",
        n / 2, rt.p50, rt.p99);

    auto frames0 = c2.link->sent_frames(), payloads0 = c2.link->sent_payloads();
    double mps = throughput(*c2.platform, sink2->aid(), *sink1, messages);
    double per =
        double(c2.link->sent_frames() - frames0) / double(c2.link->sent_payloads() - payloads0);
    double unbatched = throughput(*c4.platform, sink4->aid(), *sink3, messages / 5);
    std::printf(
        "mqtt one-way throughput c2->c1 (%d informs, batched): %.0f messages/s, %.1f frames per "
        "publish\n",
        messages, mps, per);
    std::printf("mqtt one-way throughput c4->c3 (%d informs, batch_bytes 0): %.0f messages/s\n",
                messages / 5, unbatched);
    std::printf("mqtt throughput, batched / unbatched: %.1f\n", mps / unbatched);
    c4.link->stop();
    c3.link->stop();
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
    std::printf(
        "http round trip A->B (request->inform, %d): p50 %.1f us  p99 %.1f us  mean %.1f us\n", hn,
        rt.p50, rt.p99, rt.mean);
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
