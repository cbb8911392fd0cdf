#pragma once
/// \file
/// Network endpoints as people type them: `HOST:PORT` (`--web`, `--http`, `--sphero-udp`, …) and
/// MQTT broker URLs (`--mqtt tcp://HOST:PORT`). One parser for each, so that every command
/// accepts and rejects the same texts with the same words.

#include <string>
#include <string_view>

namespace coral::core {

/// A host and a port, as in "127.0.0.1:8080".
struct HostPort {
  std::string host;
  int port = 0;
  /// "HOST:PORT".
  std::string to_string() const;
};

/// Splits "HOST:PORT" at its last colon: HOST non-empty, PORT decimal digits from `min_port` to
/// 65535 (0 = any free port, where the caller binds). Throws `Error` naming the text and what a
/// valid one looks like.
HostPort parse_host_port(std::string_view text, int min_port = 0);

/// Whether `host` names this machine only: localhost, ::1 or 127.x.x.x (what listens there
/// cannot be reached from the network).
bool is_loopback(std::string_view host);

/// An MQTT broker's address.
struct BrokerUrl {
  bool tls = false;  ///< ssl:// (or mqtts://) rather than tcp:// (or mqtt://)
  std::string host;
  int port = 0;  ///< the URL's, or 1883 (tcp) / 8883 (TLS) when it names none
  /// The URL in the form the MQTT client takes: tcp://HOST:PORT or ssl://HOST:PORT.
  std::string url() const;
};

/// Reads tcp://HOST[:PORT], ssl://HOST[:PORT], mqtt://… or mqtts://… (a trailing "/" is allowed);
/// throws `Error` naming the text and the accepted forms.
BrokerUrl parse_broker_url(std::string_view text);

}  // namespace coral::core
