// Request→inform round trips from a coral agent to any FIPA platform's ping agent over the HTTP
// MTP (JADE's PingAgent, or coral's): the coral side of tools/jade_interop.sh, the twin of
// tools/jade/Pinger.java on the JADE side. One JSON line on stdout, the same fields as Pinger:
//   {"count":N,"p50_us":..,"p99_us":..,"msgs_per_s":..,"failed":F}
// Usage: http_ping_bench TARGET_NAME TARGET_URL [COUNT=1000] [INFLIGHT=1] [WARMUP=0]
// (CORAL_TLS_CERT, CORAL_TLS_KEY, CORAL_TLS_CA, CORAL_TLS_FRIENDS: over HTTPS, see main)
// (no warm-up by default, as Pinger.java in a fresh JVM has none)
// The agent keeps at most INFLIGHT requests outstanding (a timed behaviour, no thread blocked);
// each request's round trip runs from just before it is sent to the moment its reply is taken
// from the agent's queue; a reply other than inform, or none within 10 s, counts as failed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <map>
#include <string>
#include <vector>

#include "bench/percentile.h"
#include "platform/behaviour.h"
#include "platform/platform.h"
#include "transport/http_mtp/http_mtp.h"

namespace {

using namespace coral;
using Clock = std::chrono::steady_clock;

struct Outcome {
  std::vector<double> round_trips_us;
  int failed = 0;
  double seconds = 0;
};

class Pinger : public platform::Agent {
 public:
  Pinger(acl::AgentId target, std::string address, int count, int inflight,
         std::promise<Outcome>& done)
      : target_(std::move(target)),
        address_(std::move(address)),
        count_(count),
        inflight_(inflight),
        done_(done) {}

 protected:
  void setup() override {
    add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) {
      if (finished_) return b.block();
      while (auto m = receive()) {
        auto it = pending_.find(m->conversation_id);
        if (it == pending_.end()) continue;
        if (m->performative == acl::Performative::kInform) {
          outcome_.round_trips_us.push_back(
              std::chrono::duration<double, std::micro>(Clock::now() - it->second).count());
        } else {
          ++outcome_.failed;
        }
        pending_.erase(it);
      }
      const auto now = Clock::now();
      for (auto it = pending_.begin(); it != pending_.end();) {
        if (now - it->second > std::chrono::seconds(10)) {
          ++outcome_.failed;
          it = pending_.erase(it);
        } else {
          ++it;
        }
      }
      while (sent_ < count_ && static_cast<int>(pending_.size()) < inflight_) send_one();
      if (sent_ == count_ && pending_.empty()) {
        finished_ = true;
        outcome_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
        done_.set_value(outcome_);
        return;
      }
      b.block(std::chrono::seconds(1));  // A message wakes it; the timer checks deadlines.
    }));
  }

 private:
  void send_one() {
    if (sent_ == 0) start_ = Clock::now();
    acl::AclMessage request(acl::Performative::kRequest);
    acl::AgentId me = aid();
    me.addresses = {address_};
    request.sender = me;
    request.receivers = {target_};
    request.content = "ping";
    request.conversation_id = "p" + std::to_string(sent_);
    request.reply_with = request.conversation_id;
    pending_[request.conversation_id] = Clock::now();
    send(std::move(request));
    ++sent_;
  }

  acl::AgentId target_;
  std::string address_;
  int count_, inflight_;
  std::promise<Outcome>& done_;
  std::map<std::string, Clock::time_point> pending_;
  Outcome outcome_;
  int sent_ = 0;
  bool finished_ = false;
  Clock::time_point start_;
};

Outcome run(platform::Platform& platform, const std::string& address, const acl::AgentId& target,
            const std::string& name, int count, int inflight) {
  std::promise<Outcome> done;
  auto future = done.get_future();
  platform.create_agent<Pinger>(name, target, address, count, inflight, done);
  Outcome outcome = future.get();
  platform.kill_agent(name);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TARGET_NAME TARGET_URL [COUNT] [INFLIGHT] [WARMUP]\n", argv[0]);
    return 64;
  }
  const int count = argc > 3 ? std::stoi(argv[3]) : 1000;
  const int inflight = argc > 4 ? std::stoi(argv[4]) : 1;
  const int warmup = argc > 5 ? std::stoi(argv[5]) : 0;
  platform::PlatformOptions po;
  po.name = "coralbench";
  po.scheduler.threads = 1;
  platform::Platform platform(po);
  // HTTPS (tools/jade_https.py): CORAL_TLS_CERT and CORAL_TLS_KEY make the bench's ACC HTTPS and
  // are what its sender shows; CORAL_TLS_CA / CORAL_TLS_FRIENDS whom both trust.
  transport::http_mtp::HttpMtpOptions mtp_options;
  auto env = [](const char* name) { return std::getenv(name) ? std::getenv(name) : ""; };
  net::TlsFiles files{env("CORAL_TLS_CERT"), env("CORAL_TLS_KEY"), env("CORAL_TLS_CA"),
                      env("CORAL_TLS_FRIENDS"), false};
  files.require_peer = true;
  if (!files.certificate.empty()) transport::http_mtp::use_tls(mtp_options, files);
  transport::http_mtp::HttpMtp mtp(platform, {"127.0.0.1", 0}, mtp_options);
  mtp.start();
  platform.add_transport(mtp.transport());
  const acl::AgentId target(argv[1], {argv[2]});
  if (warmup > 0) run(platform, mtp.address(), target, "warmup", warmup, inflight);
  const Outcome o = run(platform, mtp.address(), target, "pinger", count, inflight);
  std::printf("{\"count\":%d,\"p50_us\":%.0f,\"p99_us\":%.0f,\"msgs_per_s\":%.0f,\"failed\":%d}\n",
              count, bench::nearest_rank(o.round_trips_us, 0.50),
              bench::nearest_rank(o.round_trips_us, 0.99),
              static_cast<double>(o.round_trips_us.size()) / o.seconds, o.failed);
  mtp.stop();
  return o.failed == 0 ? 0 : 1;
}
