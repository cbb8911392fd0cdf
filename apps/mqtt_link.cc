#include "apps/mqtt_link.h"

#include "core/error.h"

namespace coral::apps {
namespace {

transport::mqtt::MqttOptions link_options(const BrokerArgs& broker, bool main,
                                          const std::string& container) {
  transport::mqtt::MqttOptions o;
  o.url = broker.url;
  o.main = main;
  if (!main) o.container = container;
  o.user = broker.user;
  o.password = broker.password;
  o.ca_file = broker.ca_file;
  o.cert_file = broker.cert_file;
  o.key_file = broker.key_file;
  o.death_timeout = std::chrono::milliseconds(static_cast<long>(broker.death_timeout * 1000));
  return o;
}

}  // namespace

void add_broker_credentials(CLI::App& app, BrokerArgs& args, bool client_certificate) {
  app.add_option("--user", args.user, "broker user name");
  app.add_option("--password", args.password, "broker password");
  app.add_option("--ca-file", args.ca_file, "TLS: CA certificates (PEM) to trust (ssl:// URL)")
      ->check(CLI::ExistingFile);
  if (!client_certificate) return;
  app.add_option("--cert-file", args.cert_file, "TLS: client certificate (PEM)")
      ->check(CLI::ExistingFile);
  app.add_option("--key-file", args.key_file, "TLS: client private key (PEM)")
      ->check(CLI::ExistingFile);
}

transport::mqtt::MqttOptions main_link_options(const BrokerArgs& broker) {
  return link_options(broker, true, "");
}

transport::mqtt::MqttOptions peripheral_link_options(const BrokerArgs& broker,
                                                     const std::string& container) {
  return link_options(broker, false, container);
}

std::shared_ptr<transport::mqtt::MqttContainer> make_link(
    platform::Platform& platform, const transport::mqtt::MqttOptions& options,
    const std::string& option, std::function<void(const std::string&)> on_event) {
  std::shared_ptr<transport::mqtt::MqttContainer> link;
  try {
    link = std::make_shared<transport::mqtt::MqttContainer>(platform, options);
  } catch (const core::Error& e) {
    throw CLI::ValidationError(option, e.what());
  }
  if (on_event) link->set_event_handler(std::move(on_event));
  return link;
}

}  // namespace coral::apps
