#pragma once
/// \file
/// The endpoint arguments of the command line — HOST:PORT (`--web`, `--http`, `--sphero-udp`),
/// MQTT broker URLs (`--mqtt`) and remote agents' addresses (`--jade-df`, …) — checked by CLI11 as
/// it parses, with the parsers of core/endpoint.h and the HTTP MTP: a bad one exits with status 2
/// and the option's name. The command then reads the value with the same parser, which cannot fail
/// on a checked text.

#include <string>

#include <CLI/CLI.hpp>

#include "core/endpoint.h"
#include "core/error.h"
#include "transport/http_mtp/http_mtp.h"

namespace coral::apps {

/// A CLI11 check that accepts a text when `parse(text)` throws no `core::Error` (whose message
/// it reports).
template <class Parse>
CLI::Validator parser_check(Parse parse) {
  return CLI::Validator(
      [parse](std::string& text) -> std::string {
        try {
          parse(text);
        } catch (const core::Error& e) {
          return e.what();
        }
        return "";
      },
      "");
}

/// Accepts what `core::parse_host_port(text, min_port)` accepts.
inline CLI::Validator host_port_check(int min_port = 0) {
  return parser_check(
      [min_port](const std::string& text) { core::parse_host_port(text, min_port); });
}

/// Accepts what `core::parse_broker_url` accepts.
inline CLI::Validator broker_url_check() {
  return parser_check([](const std::string& text) { core::parse_broker_url(text); });
}

/// Accepts what `transport::http_mtp::parse_agent_address` accepts: NAME@PLATFORM,ACC-URL
/// (`--jade-df`, `--broker-df`, `--federate`).
inline CLI::Validator agent_address_check() {
  return parser_check(
      [](const std::string& text) { transport::http_mtp::parse_agent_address(text); });
}

}  // namespace coral::apps
