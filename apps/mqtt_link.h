#pragma once
/// \file
/// A command's link to an MQTT broker (`coral platform main|join`, `coral robot`, `coral demo
/// --mqtt`): the broker arguments, the one builder of the link's options, and the link itself.

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "platform/platform.h"
#include "transport/mqtt/mqtt_container.h"

namespace coral::apps {

/// The broker of a command: --mqtt URL (checked by `broker_url_check()`), the credentials and
/// the platform's death timeout.
struct BrokerArgs {
  std::string url, user, password, ca_file, cert_file, key_file;
  double death_timeout = 2.0;  ///< seconds (`coral platform --death-timeout`)
};

/// Adds --user, --password and --ca-file, and with `client_certificate` --cert-file and
/// --key-file, filling `args`.
void add_broker_credentials(CLI::App& app, BrokerArgs& args, bool client_certificate);

/// The options of the link of the main container (AMS, DF and the platform's agents).
transport::mqtt::MqttOptions main_link_options(const BrokerArgs& broker);
/// The options of the link of the peripheral container `container`.
transport::mqtt::MqttOptions peripheral_link_options(const BrokerArgs& broker,
                                                     const std::string& container);

/// The link of `platform` (not started), with `on_event` taking its event lines (joins, deaths,
/// rejections). A bad name in `options` is a CLI::ValidationError naming `option`.
std::shared_ptr<transport::mqtt::MqttContainer> make_link(
    platform::Platform& platform, const transport::mqtt::MqttOptions& options,
    const std::string& option, std::function<void(const std::string&)> on_event = {});

}  // namespace coral::apps
