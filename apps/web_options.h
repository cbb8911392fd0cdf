#pragma once
/// \file
/// The dashboard's options of the commands with `--web` (`coral web`, `coral demo`, `coral
/// platform main`; issue 33, part 4): `--web-token FILE` puts it behind a login (web/login.h),
/// and the command's `--tls-cert`/`--tls-key` serve it over HTTPS (no client certificates: a
/// browser logs in with the token). A token file that is missing or too short exits with status
/// 2, naming it.

#include <string>

#include <CLI/CLI.hpp>

#include "apps/tls_option.h"
#include "core/error.h"
#include "web/dashboard.h"
#include "web/login.h"

namespace coral::apps {

inline void add_web_token_option(CLI::App* app, std::string& file) {
  app->add_option("--web-token", file,
                  "the dashboard asks for the token on this file's first line (never on the "
                  "command line): the page, its event stream and every API route")
      ->check(CLI::ExistingFile);
}

/// The dashboard's options of `token_file` (empty: open) and `tls`'s certificate (none: HTTP).
inline web::DashboardOptions dashboard_options(const TlsArgs& tls, const std::string& token_file) {
  web::DashboardOptions options;
  try {
    if (!token_file.empty()) options.token = web::Login::read_token_file(token_file);
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--web-token", e.what());
  }
  check_certificate_pair(tls);
  if (!tls.cert.empty()) {
    try {
      options.server.tls = net::TlsContext::server({tls.cert, tls.key, {}, {}, false});
    } catch (const core::Error& e) {
      throw CLI::ValidationError("--tls-cert", e.what());
    }
  }
  return options;
}

}  // namespace coral::apps
