#pragma once
/// \file
/// The TLS options of the commands with an ACC (`coral platform main`, `coral robot --jade-df`,
/// `coral acl send`, `coral demo --broker-df`; issue 33, part 1): `--tls-cert FILE --tls-key
/// FILE` make the ACC https://HOST:PORT/acc and are the certificate the sender shows to HTTPS
/// peers; `--tls-ca FILE` and `--tls-friends FILE` say whom both trust (CAs, or a friend list of
/// certificates as JADE's HTTPS MTP has); `--tls-require-client` refuses clients without a
/// trusted certificate. A file that is missing or wrong exits with status 2, naming it.

#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "net/tls.h"
#include "transport/http_mtp/http_mtp.h"

namespace coral::apps {

struct TlsArgs {
  std::string cert, key, ca, friends;
  bool require_client = false;
  bool given() const {
    return !cert.empty() || !key.empty() || !ca.empty() || !friends.empty() || require_client;
  }
};

/// Refuses (exit status 2) a certificate without its key or a key without its certificate.
inline void check_certificate_pair(const TlsArgs& a) {
  if (a.cert.empty() != a.key.empty())
    throw CLI::ValidationError(a.cert.empty() ? "--tls-key" : "--tls-cert",
                               "--tls-cert and --tls-key go together: the certificate and its key");
}

/// --tls-cert and --tls-key alone (`coral web`: the dashboard's).
inline void add_certificate_options(CLI::App* app, TlsArgs& a, const char* what) {
  app->add_option("--tls-cert", a.cert, what)->check(CLI::ExistingFile);
  app->add_option("--tls-key", a.key, "the certificate's private key (PEM, unencrypted)")
      ->check(CLI::ExistingFile);
}

inline void add_tls_options(CLI::App* app, TlsArgs& a) {
  add_certificate_options(app, a,
                          "this platform's certificate (PEM): the ACC (and --web's dashboard) "
                          "serve HTTPS, and the sender shows it to HTTPS peers");
  app->add_option("--tls-ca", a.ca,
                  "CA certificates (PEM) a peer's certificate must be signed by (default for "
                  "the sender: the system's CAs)")
      ->check(CLI::ExistingFile);
  app->add_option("--tls-friends", a.friends,
                  "a friend list (PEM): peers whose certificate is one of these are trusted, as "
                  "JADE's FriendListAuthentication")
      ->check(CLI::ExistingFile);
  app->add_flag("--tls-require-client", a.require_client,
                "refuse HTTPS clients without a trusted certificate (needs --tls-ca or "
                "--tls-friends)");
}

/// Sets the ACC's and the sender's TLS of `options` from `a` (nothing when no --tls-* is given).
inline void apply_tls(const TlsArgs& a, transport::http_mtp::HttpMtpOptions& options) {
  if (!a.given()) return;
  check_certificate_pair(a);
  const char* option = a.cert.empty() ? "--tls-key" : "--tls-cert";
  try {
    if (a.require_client && a.cert.empty())
      throw core::Error("--tls-require-client guards an HTTPS ACC: give --tls-cert and --tls-key");
    transport::http_mtp::use_tls(options, {a.cert, a.key, a.ca, a.friends, a.require_client});
  } catch (const core::Error& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

}  // namespace coral::apps
