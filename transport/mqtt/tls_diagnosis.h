#pragma once
/// \file
/// Why a TLS connection to a broker fails. Paho reports only "TCP/TLS connect failure"; this
/// makes a handshake of its own with the same CA, client certificate and host-name check, and
/// names what OpenSSL refused (an unknown CA, a wrong host name, an unreadable key, a broker that
/// wants a client certificate). Used once a connection has failed, never on the message path.

#include <string>

namespace coral::transport::mqtt {

/// What the diagnosis needs: the broker URL (ssl://host[:port], core/endpoint.h) and the
/// PEM files of the connection.
struct TlsSettings {
  std::string url;
  std::string ca_file;    ///< empty: the system's CA certificates
  std::string cert_file;  ///< client certificate, empty for none
  std::string key_file;   ///< its key (empty: in cert_file)
};

/// The reason the TLS handshake with the broker fails, or "" when it succeeds (or the broker
/// cannot be reached at all: then the refusal is not TLS's).
std::string tls_diagnosis(const TlsSettings& settings);

}  // namespace coral::transport::mqtt
