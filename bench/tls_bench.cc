// TLS on the ACC and the dashboard (issue 33), measured side by side in one run:
//   round_trip  request→inform coral → coral over HTTPS (client certificates required both ways)
//               and over plain HTTP, interleaved rounds: p50/p99 µs and round trips/s;
//   handshake   one request on a new connection against one on a kept-alive connection, HTTPS
//               and HTTP (net::HttpServer answering at once): p50 µs;
//   flood       request→inform round trips to an HTTPS ACC with nothing else, beside 1 000
//               stalled handshakes (a ClientHello's first bytes, then nothing), and beside 1 000
//               full handshakes in parallel (a client thread keeping 1 000 going, each closed and
//               replaced once done; it shows no certificate, so the server does each handshake's
//               work and then refuses it): p50/p99 µs, and the handshakes the server did meanwhile;
//               beside the plain ACC under 1 000 half-open requests (the limits of today);
//   events      the dashboard's event stream, plain and over TLS: arena frames of 16 robots
//               published as fast as one thread can, events/s a client reads.
// One JSON line per figure. Usage: tls_bench [COUNT=2000] [ROUNDS=5] [--skip-flood]

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/args.h"
#include "bench/http_round_trips.h"
#include "bench/percentile.h"
#include "net/http_server.h"
#include "net/testing/handshake_flood.h"
#include "net/testing/raw_connection.h"
#include "net/testing/test_pki.h"
#include "net/testing/tls_connection.h"
#include "transport/testing/http_platform.h"
#include "web/dashboard.h"

namespace {

using namespace coral;
using namespace std::chrono_literals;
using bench::median;
using Clock = std::chrono::steady_clock;
using transport::testing::HttpPlatform;

const net::testing::TestPki& pki() {
  static net::testing::TestPki instance;
  return instance;
}

transport::http_mtp::HttpMtpOptions tls_as(const std::string& name) {
  transport::http_mtp::HttpMtpOptions options;
  transport::http_mtp::use_tls(options,
                               {pki().crt(name), pki().key(name), pki().crt("ca"), {}, true});
  return options;
}

std::shared_ptr<net::TlsContext> client_context() {
  net::TlsFiles files;
  files.ca = pki().crt("ca");
  return net::TlsContext::client(files);
}

long rss_kb() {  // this process's resident set (both ends of every connection are in it)
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

void round_trip_part(int count, int rounds) {
  HttpPlatform plain_robots("R1"), plain_broker("B1");
  HttpPlatform tls_robots("R2", 0, tls_as("server")), tls_broker("B2", 0, tls_as("client"));
  transport::testing::add_echo_robot(plain_robots);
  transport::testing::add_echo_robot(tls_robots);
  bench::round_trips(plain_broker, plain_robots, 20);  // warm: connections open
  bench::round_trips(tls_broker, tls_robots, 20);
  std::vector<double> all_plain, all_tls;
  double plain_s = 0, tls_s = 0;
  for (int r = 0; r < rounds; ++r) {  // interleaved: the machine's noise falls on both alike
    auto t0 = Clock::now();
    auto p = bench::round_trips(plain_broker, plain_robots, count);
    plain_s += std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    auto t = bench::round_trips(tls_broker, tls_robots, count);
    tls_s += std::chrono::duration<double>(Clock::now() - t0).count();
    all_plain.insert(all_plain.end(), p.begin(), p.end());
    all_tls.insert(all_tls.end(), t.begin(), t.end());
  }
  std::printf(
      "{\"figure\":\"round_trip\",\"count\":%d,\"rounds\":%d,\"http_p50_us\":%.1f,"
      "\"http_p99_us\":%.1f,\"http_per_s\":%.0f,\"https_p50_us\":%.1f,\"https_p99_us\":%.1f,"
      "\"https_per_s\":%.0f,\"p50_ratio\":%.3f}\n",
      count, rounds, bench::nearest_rank(all_plain, 0.5), bench::nearest_rank(all_plain, 0.99),
      static_cast<double>(all_plain.size()) / plain_s, bench::nearest_rank(all_tls, 0.5),
      bench::nearest_rank(all_tls, 0.99), static_cast<double>(all_tls.size()) / tls_s,
      bench::nearest_rank(all_tls, 0.5) / bench::nearest_rank(all_plain, 0.5));
  std::fflush(stdout);
}

// ---- handshake cost ----

const std::string kGet = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";

double request_us(int port, bool tls, bool fresh, int count) {
  std::vector<double> us;
  std::unique_ptr<net::testing::TlsConnection> tls_kept;
  std::unique_ptr<net::testing::RawConnection> raw_kept;
  const auto client = client_context();
  for (int i = 0; i < count; ++i) {
    const auto t0 = Clock::now();
    if (tls) {
      if (fresh || !tls_kept) {
        tls_kept = std::make_unique<net::testing::TlsConnection>(port, client);
        if (!tls_kept->handshake()) return -1;
      }
      if (!tls_kept->send(kGet) || !tls_kept->read_response()) return -1;
    } else {
      if (fresh || !raw_kept) raw_kept = std::make_unique<net::testing::RawConnection>(port);
      if (!raw_kept->send(kGet) || !raw_kept->read_response(5s)) return -1;
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  return median(us);
}

void handshake_part(int count) {
  auto ok = [](const net::HttpRequest&) { return net::HttpResponse::text(200, "ok"); };
  net::HttpServerOptions tls_options;
  tls_options.tls =
      net::TlsContext::server({pki().crt("server"), pki().key("server"), {}, {}, false});
  net::HttpServer plain(ok), tls(ok, tls_options);
  plain.start("127.0.0.1", 0);
  tls.start("127.0.0.1", 0);
  const int n = std::max(50, count / 10);
  request_us(tls.port(), true, true, 10);  // warm
  const double https_new = request_us(tls.port(), true, true, n);
  const double https_kept = request_us(tls.port(), true, false, n);
  const double http_new = request_us(plain.port(), false, true, n);
  const double http_kept = request_us(plain.port(), false, false, n);
  std::printf(
      "{\"figure\":\"handshake\",\"requests\":%d,\"https_new_us\":%.1f,\"https_kept_alive_us\":%."
      "1f,"
      "\"http_new_us\":%.1f,\"http_kept_alive_us\":%.1f,\"handshake_cost_us\":%.1f}\n",
      n, https_new, https_kept, http_new, http_kept, https_new - https_kept);
  std::fflush(stdout);
}

// ---- the flood ----

void flood_part(int count) {
  auto options = tls_as("server");
  options.server.max_connections = 4096;
  HttpPlatform robots("R", 0, options), broker("B", 0, tls_as("client"));
  transport::testing::add_echo_robot(robots);
  bench::round_trips(broker, robots, 20);
  auto report = [&](const char* beside, const std::vector<double>& us, std::uint64_t shakes,
                    double seconds) {
    std::printf(
        "{\"figure\":\"flood\",\"beside\":\"%s\",\"round_trips\":%zu,\"p50_us\":%.1f,"
        "\"p99_us\":%.1f,\"seconds\":%.2f,\"server_handshakes_per_s\":%.0f}\n",
        beside, us.size(), bench::nearest_rank(us, 0.5), bench::nearest_rank(us, 0.99), seconds,
        static_cast<double>(shakes) / seconds);
    std::fflush(stdout);
  };
  // The server's TLS work: handshakes completed and failed (the flood shows no certificate, so
  // the server does a whole handshake's work and then refuses it).
  auto shaken = [&] {
    const auto st = robots.mtp.server_statistics();
    return st.handshakes + st.tls_failed;
  };
  auto measure = [&](const char* beside) {
    bench::round_trips(broker, robots, 50);  // the attack set up and running first
    const auto before = shaken();
    const auto t0 = Clock::now();
    auto us = bench::round_trips(broker, robots, count);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    report(beside, us, shaken() - before, s);
  };
  {  // The plain ACC beside 1 000 half-open requests: the limits of today, for comparison.
    HttpPlatform plain_robots("P"), plain_broker("Q");
    transport::testing::add_echo_robot(plain_robots);
    bench::round_trips(plain_broker, plain_robots, 20);
    const long rss = rss_kb();
    std::vector<net::testing::RawConnection> slow;
    for (int i = 0; i < 1000; ++i) {
      slow.emplace_back(plain_robots.endpoint.port);
      slow.back().send("POST /acc HTTP/1.1\r\nHost: x\r\nX-a: ");
    }
    bench::round_trips(plain_broker, plain_robots, 50);
    const auto t0 = Clock::now();
    const auto us = bench::round_trips(plain_broker, plain_robots, count);
    report("plain HTTP ACC, 1000 half-open requests", us, 0,
           std::chrono::duration<double>(Clock::now() - t0).count());
    std::printf(
        "{\"figure\":\"memory\",\"beside\":\"plain HTTP ACC, 1000 half-open requests\","
        "\"rss_added_kb_per_connection\":%.2f}\n",
        static_cast<double>(rss_kb() - rss) / 1000);
  }
  measure("nothing");
  {
    const long rss = rss_kb();
    std::vector<net::testing::RawConnection> stalled;
    for (int i = 0; i < 1000; ++i) {
      stalled.emplace_back(robots.endpoint.port);
      stalled.back().send(std::string("\x16\x03\x01\x02\x00", 5));
    }
    measure("1000 stalled handshakes");
    std::printf(
        "{\"figure\":\"memory\",\"beside\":\"1000 stalled handshakes\","
        "\"rss_added_kb_per_connection\":%.2f}\n",
        static_cast<double>(rss_kb() - rss) / 1000);
  }
  {
    const auto before = shaken();
    net::testing::HandshakeFlood flood(robots.endpoint.port, 1000, client_context());
    const auto until = Clock::now() + 5s;  // the flood at full pace before measuring
    while (shaken() < before + 1000 && Clock::now() < until) std::this_thread::sleep_for(10ms);
    measure("1000 handshakes in parallel");
  }
}

// ---- the dashboard's events ----

double events_per_s(bool tls) {
  web::DashboardOptions options;
  if (tls)
    options.server.tls =
        net::TlsContext::server({pki().crt("server"), pki().key("server"), {}, {}, false});
  web::Dashboard dashboard("127.0.0.1", 0, options);
  web::ArenaSnapshot frame;
  for (int i = 0; i < 16; ++i) {
    web::ArenaRobot robot;
    robot.id = "robot" + std::to_string(i);
    robot.x = 10.0 * i;
    robot.y = 5.0;
    frame.robots.push_back(robot);
  }
  std::unique_ptr<net::testing::TlsConnection> secure;
  std::unique_ptr<net::testing::RawConnection> raw;
  const std::string get = "GET /events HTTP/1.1\r\nHost: x\r\n\r\n";
  if (tls) {
    secure = std::make_unique<net::testing::TlsConnection>(dashboard.port(), client_context());
    if (!secure->handshake() || !secure->send(get)) return -1;
  } else {
    raw = std::make_unique<net::testing::RawConnection>(dashboard.port());
    if (!raw->send(get)) return -1;
  }
  std::atomic<bool> stop{false};
  std::thread producer([&] {
    for (int i = 0; !stop; ++i) {
      frame.robots[0].x = i;
      dashboard.publish_arena(frame);
    }
  });
  std::size_t events = 0;
  const auto t0 = Clock::now();
  const auto until = t0 + 3s;
  std::string carry;
  while (Clock::now() < until) {
    char buffer[65536];
    std::size_t got = 0;
    if (tls) {
      auto r = secure->session().read(buffer, sizeof buffer);
      if (r.status != net::TlsSession::Status::kDone) break;
      got = r.bytes;
    } else {
      auto some = raw->read_some(1s);
      if (!some) break;
      got = std::min(some->size(), sizeof buffer);
      std::memcpy(buffer, some->data(), got);
    }
    carry.append(buffer, got);
    for (std::size_t at = carry.find("event: arena"); at != std::string::npos;
         at = carry.find("event: arena", at + 1))
      ++events;
    carry.erase(0, carry.size() > 16 ? carry.size() - 16 : 0);  // a name split across reads
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  stop = true;
  producer.join();
  dashboard.stop();
  return static_cast<double>(events) / s;
}

void events_part() {
  const double plain = events_per_s(false), tls = events_per_s(true);
  std::printf(
      "{\"figure\":\"events\",\"robots\":16,\"http_events_per_s\":%.0f,"
      "\"https_events_per_s\":%.0f,\"ratio\":%.3f}\n",
      plain, tls, tls / plain);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int count = 2000, rounds = 5;
  bool flood = true;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--skip-flood") {
      flood = false;
    } else if (positional == 0 && bench::whole_number(argv[i], 1, 1000000, count)) {
      ++positional;
    } else if (positional == 1 && bench::whole_number(argv[i], 1, 1000, rounds)) {
      ++positional;
    } else {
      std::fprintf(stderr, "usage: tls_bench [COUNT=2000] [ROUNDS=5] [--skip-flood]\n");
      return 2;
    }
  }
  round_trip_part(count, rounds);
  handshake_part(count);
  if (flood) flood_part(std::max(200, count / 5));
  events_part();
  return 0;
}
