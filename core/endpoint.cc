#include "core/endpoint.h"

#include <charconv>

#include "core/error.h"

namespace coral::core {
namespace {

/// The port `digits` (only decimal digits, `min_port`..65535), or -1.
int port_of(std::string_view digits, int min_port) {
  int port = -1;
  if (digits.empty() || digits.size() > 5) return -1;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
  if (ec != std::errc() || end != digits.data() + digits.size()) return -1;
  return port >= min_port && port <= 65535 ? port : -1;
}

}  // namespace

std::string HostPort::to_string() const { return host + ":" + std::to_string(port); }

bool is_loopback(std::string_view host) {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

HostPort parse_host_port(std::string_view text, int min_port) {
  const auto colon = text.rfind(':');
  const int port = colon == std::string_view::npos ? -1 : port_of(text.substr(colon + 1), min_port);
  if (colon == 0 || port < 0) {
    throw Error("expected HOST:PORT, not \"" + std::string(text) + "\"",
                "PORT " + std::to_string(min_port) + " to 65535" +
                    (min_port == 0 ? ", 0 = any free port" : "") + "; e.g. 127.0.0.1:8080");
  }
  return {std::string(text.substr(0, colon)), port};
}

std::string BrokerUrl::url() const {
  return (tls ? "ssl://" : "tcp://") + host + ":" + std::to_string(port);
}

BrokerUrl parse_broker_url(std::string_view text) {
  const auto bad = [&](const std::string& why) {
    return Error("\"" + std::string(text) + "\" is not an MQTT broker URL: " + why,
                 "use tcp://HOST:PORT or ssl://HOST:PORT, or mqtt:// and mqtts://; e.g. "
                 "tcp://127.0.0.1:1883");
  };
  BrokerUrl url;
  std::string_view rest = text;
  bool known = false;
  for (const auto& [scheme, tls] : {std::pair<std::string_view, bool>{"tcp://", false},
                                    {"mqtt://", false},
                                    {"ssl://", true},
                                    {"mqtts://", true}}) {
    if (rest.substr(0, scheme.size()) == scheme) {
      rest.remove_prefix(scheme.size());
      url.tls = tls;
      known = true;
      break;
    }
  }
  if (!known) throw bad("it starts with no tcp://, ssl://, mqtt:// or mqtts://");
  if (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  if (rest.find('/') != std::string_view::npos) throw bad("a broker URL has no path");
  const auto colon = rest.rfind(':');
  url.host = std::string(rest.substr(0, colon));
  if (url.host.empty()) throw bad("it names no host");
  if (colon == std::string_view::npos) {
    url.port = url.tls ? 8883 : 1883;
  } else {
    url.port = port_of(rest.substr(colon + 1), 1);
    if (url.port < 0) throw bad("the port is not a number from 1 to 65535");
  }
  return url;
}

}  // namespace coral::core
