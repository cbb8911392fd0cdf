// The cost of the ACC's permission check (platform/permissions.h, issue 33 part 3), side by side
// in one run: Permissions::check per message with 1, 10 and 100 rules (the message matching the
// last rule, the worst case), and request→inform round trips over the HTTP MTP to a platform
// with and without a permissions file (interleaved rounds, median of each).
// One JSON line per figure. Usage: permissions_bench [COUNT=2000] [ROUNDS=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include "bench/http_round_trips.h"
#include "bench/percentile.h"
#include "platform/permissions.h"
#include "transport/testing/http_platform.h"

namespace {

using namespace coral;
using bench::median;
using bench::round_trips;
using Clock = std::chrono::steady_clock;

std::string rules(int n) {
  std::string r = R"({"default": "deny", "rules": [)";
  for (int i = 0; i + 1 < n; ++i)
    r += R"({"name": "r)" + std::to_string(i) + R"(", "from": ["platform:other)" +
         std::to_string(i) + R"("], "performatives": ["request"], "to": ["robot*"]},)";
  return r +
         R"({"name": "broker", "from": ["platform:B"], "performatives": ["request"], "to": ["robot*"]}]})";
}

double check_ns(int n, int count) {
  auto p = platform::Permissions::parse(rules(n), "bench");
  acl::AclMessage m(acl::Performative::kRequest);
  m.sender = acl::AgentId("broker@B");
  m.conversation_id = "c";
  const auto t0 = Clock::now();
  int allowed = 0;
  for (int i = 0; i < count; ++i) allowed += p.check(m, "robot7").allowed;
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / count;
  if (allowed != count) std::fprintf(stderr, "not every check allowed\n");
  return ns;
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::stoi(argv[1]) : 2000;
  const int rounds = argc > 2 ? std::stoi(argv[2]) : 5;
  for (int n : {1, 10, 100}) {
    std::vector<double> ns;
    for (int r = 0; r < rounds; ++r) ns.push_back(check_ns(n, 200000));
    std::printf("{\"figure\":\"check\",\"rules\":%d,\"ns_per_message\":%.0f}\n", n, median(ns));
  }
  transport::http_mtp::HttpMtpOptions guarded;
  guarded.permissions =
      std::make_shared<platform::Permissions>(platform::Permissions::parse(rules(10), "bench"));
  transport::testing::HttpPlatform open_robots("R1"), guarded_robots("R2", 0, guarded), broker("B");
  transport::testing::add_echo_robot(open_robots);
  transport::testing::add_echo_robot(guarded_robots);
  std::vector<double> open_p50, guarded_p50;
  for (int r = 0; r < rounds; ++r) {  // interleaved: the machine's noise falls on both alike
    open_p50.push_back(median(round_trips(broker, open_robots, count)));
    guarded_p50.push_back(median(round_trips(broker, guarded_robots, count)));
  }
  std::printf(
      "{\"figure\":\"round_trip\",\"count\":%d,\"rounds\":%d,\"open_p50_us\":%.1f,"
      "\"guarded_p50_us\":%.1f,\"ratio\":%.3f}\n",
      count, rounds, median(open_p50), median(guarded_p50), median(guarded_p50) / median(open_p50));
  return 0;
}
