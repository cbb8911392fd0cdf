#pragma once
/// \file
/// For the benchmarks: request→inform round trips over the HTTP MTP between two testing
/// platforms (transport/testing/http_platform.h), one at a time, each timed from just before the
/// request is sent to its answer taken from the agent's queue.

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "platform/behaviour.h"
#include "transport/testing/http_platform.h"

namespace coral::bench {

// Round trips from an agent of `from` to the echo agent robot0 of `to`: microseconds each.
inline std::vector<double> round_trips(transport::testing::HttpPlatform& from,
                                       transport::testing::HttpPlatform& to, int count) {
  std::promise<std::vector<double>> done;
  struct Pinger : platform::Agent {
    acl::AgentId target;
    int count;
    std::promise<std::vector<double>>& done;
    std::vector<double> us;
    std::chrono::steady_clock::time_point sent;
    Pinger(acl::AgentId t, int c, std::promise<std::vector<double>>& d)
        : target(std::move(t)), count(c), done(d) {}
    void send_one() {
      acl::AclMessage m(acl::Performative::kRequest);
      m.receivers = {target};
      m.conversation_id = "p" + std::to_string(us.size());
      sent = std::chrono::steady_clock::now();
      send(std::move(m));
    }
    void setup() override {
      send_one();
      add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) {
        auto m = receive();
        if (!m) return b.block();
        us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sent)
                .count());
        if (static_cast<int>(us.size()) == count) return done.set_value(us);
        send_one();
      }));
    }
  };
  static int n = 0;  // (benchmarks run one round at a time)
  const std::string name = "pinger" + std::to_string(++n);
  from.platform.create_agent<Pinger>(
      name, acl::AgentId("robot0@" + to.platform.name(), {to.endpoint.url()}), count, done);
  auto us = done.get_future().get();
  from.platform.kill_agent(name);
  return us;
}

}  // namespace coral::bench
