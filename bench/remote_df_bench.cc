// DF round trips from a coral agent to any FIPA platform's DF over the HTTP MTP (JADE's df, or
// coral's): the coral side of tools/jade_thesis.py's directory figures, the twin of
// tools/jade/DfProbe.java on the JADE side. The agent registers itself (service type robot),
// times COUNT searches for that type, then COUNT deregister / register pairs, and deregisters.
// One JSON line on stdout:
//   {"count":N,"search_p50_us":..,"search_p99_us":..,"register_p50_us":..,"register_p99_us":..,
//    "deregister_p50_us":..,"deregister_p99_us":..,"found_self":true,"failed":F}
// Usage: remote_df_bench DF_NAME DF_URL [COUNT=200]
// One request at a time; a round trip runs from just before the request is sent to the moment
// its inform is taken from the agent's queue; any other answer, or none within 10 s, is failed.
#include <chrono>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include "bench/percentile.h"
#include "platform/behaviour.h"
#include "platform/df_client.h"
#include "platform/platform.h"
#include "transport/testing/http_platform.h"

namespace {

using namespace coral;
using Clock = std::chrono::steady_clock;

struct Outcome {
  std::vector<double> search_us, register_us, deregister_us;
  bool found_self = false;
  int failed = 0;
};

// The steps, in order: register, COUNT searches, COUNT (deregister, register), deregister.
class DfUser : public platform::Agent {
 public:
  DfUser(acl::AgentId df, std::string address, int count, std::promise<Outcome>& done)
      : df_(std::move(df)), address_(std::move(address)), count_(count), done_(done) {}

 protected:
  void setup() override {
    me_ = aid();
    me_.addresses = {address_};
    send_step();
    add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) {
      if (finished_) return b.block();
      while (auto m = receive(acl::MessageTemplate::match_conversation_id(conversation_))) {
        if (m->performative == acl::Performative::kAgree) continue;  // the result follows
        if (m->performative == acl::Performative::kInform) {
          record(*m);
        } else {
          ++outcome_.failed;
        }
        next();
        if (finished_) return;
      }
      if (Clock::now() - sent_at_ > std::chrono::seconds(10)) {
        ++outcome_.failed;
        next();
      }
      b.block(std::chrono::seconds(1));
    }));
  }

 private:
  int steps() const { return 1 + count_ + 2 * count_ + 1; }
  // 0 register; 1..count search; then deregister/register alternating; the last deregister.
  bool is_search(int s) const { return s >= 1 && s <= count_; }
  bool is_register(int s) const {
    return s == 0 || (s > count_ && s < steps() - 1 && (s - count_) % 2 == 0);
  }

  void record(const acl::AclMessage& inform) {
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - sent_at_).count();
    if (is_search(step_)) {
      outcome_.search_us.push_back(us);
      if (step_ == 1) {
        for (const auto& d : platform::df_search_result(inform))
          outcome_.found_self = outcome_.found_self || d.name.name == me_.name;
      }
    } else if (step_ != 0 && step_ != steps() - 1) {
      (is_register(step_) ? outcome_.register_us : outcome_.deregister_us).push_back(us);
    }
  }

  void next() {
    if (++step_ == steps()) {
      finished_ = true;
      done_.set_value(outcome_);
      return;
    }
    send_step();
  }

  void send_step() {
    acl::AclMessage request;
    if (is_search(step_)) {
      request = platform::df_search_request(df_, "robot");
    } else if (is_register(step_)) {
      platform::DfAgentDescription d;
      d.name = me_;
      platform::ServiceDescription service;
      service.name = local_name();
      service.type = "robot";
      d.services = {service};
      request = platform::df_register_request(df_, d);
    } else {
      request = platform::df_deregister_request(df_, me_);
    }
    request.sender = me_;
    conversation_ = "df" + std::to_string(step_);
    request.conversation_id = request.reply_with = conversation_;
    sent_at_ = Clock::now();
    send(std::move(request));
  }

  acl::AgentId df_, me_;
  std::string address_, conversation_;
  int count_, step_ = 0;
  std::promise<Outcome>& done_;
  Outcome outcome_;
  bool finished_ = false;
  Clock::time_point sent_at_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DF_NAME DF_URL [COUNT]\n", argv[0]);
    return 64;
  }
  const int count = argc > 3 ? std::stoi(argv[3]) : 200;
  transport::testing::HttpPlatform bench("coralbench");  // its ACC on 127.0.0.1, a free port
  std::promise<Outcome> done;
  auto future = done.get_future();
  bench.platform.create_agent<DfUser>("dfuser", acl::AgentId(argv[1], {argv[2]}),
                                      bench.endpoint.url(), count, done);
  const Outcome o = future.get();
  std::printf(
      "{\"count\":%d,\"search_p50_us\":%.0f,\"search_p99_us\":%.0f,\"register_p50_us\":%.0f,"
      "\"register_p99_us\":%.0f,\"deregister_p50_us\":%.0f,\"deregister_p99_us\":%.0f,"
      "\"found_self\":%s,\"failed\":%d}\n",
      count, bench::nearest_rank(o.search_us, 0.5), bench::nearest_rank(o.search_us, 0.99),
      bench::nearest_rank(o.register_us, 0.5), bench::nearest_rank(o.register_us, 0.99),
      bench::nearest_rank(o.deregister_us, 0.5), bench::nearest_rank(o.deregister_us, 0.99),
      o.found_self ? "true" : "false", o.failed);
  bench.platform.kill_agent("dfuser");
  return o.failed == 0 && o.found_self ? 0 : 1;
}
