#pragma once
/// \file
/// For tests and benchmarks: a platform reachable over the HTTP MTP on 127.0.0.1 and a free port,
/// with its transport started and plugged in.

#include <string>

#include "platform/behaviour.h"
#include "platform/platform.h"
#include "transport/http_mtp/http_mtp.h"
#include "transport/testing/mosquitto_broker.h"

namespace coral::transport::testing {

struct HttpPlatform {
  http_mtp::Endpoint endpoint;
  platform::Platform platform;
  http_mtp::HttpMtp mtp;  ///< declared after the platform: stopped before it goes

  /// The platform `name` with one scheduler thread, its ACC at endpoint.url() (on `port`; 0: a
  /// free one) with `mtp_options` (https:// with `mtp_options.server.tls`).
  explicit HttpPlatform(const std::string& name, int port = 0,
                        http_mtp::HttpMtpOptions mtp_options = {})
      : endpoint{"127.0.0.1", port ? port : free_port(), mtp_options.server.tls != nullptr},
        platform(options(name, endpoint)),
        mtp(platform, endpoint, std::move(mtp_options)) {
    mtp.start();
    platform.add_transport(mtp.transport());
  }

 private:
  static platform::PlatformOptions options(const std::string& name,
                                           const http_mtp::Endpoint& endpoint) {
    platform::PlatformOptions o;
    o.name = name;
    o.addresses = {endpoint.url()};
    o.scheduler.threads = 1;
    return o;
  }
};

/// robot0 on `at`: answers every message with an inform.
inline void add_echo_robot(HttpPlatform& at) {
  struct Echo : platform::Agent {
    void setup() override {
      add_behaviour(std::make_unique<platform::LambdaCyclic>([this](platform::Behaviour& b) {
        auto m = receive();
        if (!m) return b.block();
        send(m->create_reply(acl::Performative::kInform));
      }));
    }
  };
  at.platform.create_agent<Echo>("robot0");
}

}  // namespace coral::transport::testing
