#include "transport/mqtt/tls_diagnosis.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509v3.h>

#include "core/endpoint.h"

namespace coral::transport::mqtt {

// Why a TLS connection to the broker fails, found by a handshake of our own with the same CA,
// client certificate and host-name check ("" when it succeeds: the refusal is not TLS's).
std::string tls_diagnosis(const TlsSettings& o) {
  const core::BrokerUrl broker = core::parse_broker_url(o.url);
  const std::string& host = broker.host;
  const std::string port = std::to_string(broker.port);
  addrinfo hints{}, *found = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
    return "cannot resolve " + host;
  int fd = ::socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  bool connected = fd >= 0 && ::connect(fd, found->ai_addr, found->ai_addrlen) == 0;
  ::freeaddrinfo(found);
  if (!connected) {
    if (fd >= 0) ::close(fd);
    return "";
  }
  std::string why;
  SSL_CTX* ctx = SSL_CTX_new(TLS_client_method());
  if (!o.ca_file.empty() ? SSL_CTX_load_verify_locations(ctx, o.ca_file.c_str(), nullptr) != 1
                         : SSL_CTX_set_default_verify_paths(ctx) != 1)
    why = "cannot read the CA certificates " + o.ca_file;
  if (why.empty() && !o.cert_file.empty() &&
      (SSL_CTX_use_certificate_chain_file(ctx, o.cert_file.c_str()) != 1 ||
       SSL_CTX_use_PrivateKey_file(ctx, (o.key_file.empty() ? o.cert_file : o.key_file).c_str(),
                                   SSL_FILETYPE_PEM) != 1))
    why = "cannot use the client certificate " + o.cert_file + " and its key";
  if (why.empty()) {
    SSL_CTX_set_verify(ctx, SSL_VERIFY_PEER, nullptr);
    SSL* ssl = SSL_new(ctx);
    SSL_set_fd(ssl, fd);
    in6_addr ip6;
    in_addr ip4;
    bool is_ip = ::inet_pton(AF_INET, host.c_str(), &ip4) == 1 ||
                 ::inet_pton(AF_INET6, host.c_str(), &ip6) == 1;
    if (is_ip)
      X509_VERIFY_PARAM_set1_ip_asc(SSL_get0_param(ssl), host.c_str());
    else {
      SSL_set1_host(ssl, host.c_str());
      SSL_set_tlsext_host_name(ssl, host.c_str());
    }
    if (SSL_connect(ssl) != 1) {
      long verify = SSL_get_verify_result(ssl);
      if (verify != X509_V_OK) {
        why = std::string("certificate verify failed: ") + X509_verify_cert_error_string(verify);
      } else {
        char text[256];
        ERR_error_string_n(ERR_get_error(), text, sizeof text);
        why = text;
      }
    } else {
      // The handshake passes; a broker that wants a client certificate says so only after it.
      char probe;
      if (SSL_read(ssl, &probe, 1) <= 0 && ERR_peek_error() != 0) {
        char text[256];
        ERR_error_string_n(ERR_get_error(), text, sizeof text);
        why = text;
      }
    }
    SSL_free(ssl);
  }
  SSL_CTX_free(ctx);
  ERR_clear_error();
  ::close(fd);
  return why;
}

}  // namespace coral::transport::mqtt
