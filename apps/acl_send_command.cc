// coral acl send: one ACL message to any FIPA platform over the HTTP MTP, and its first reply
// (JADE's DummyAgent on the command line).
//   coral acl send --to NAME@PLATFORM,URL[,URL…] [--performative request] [--content TEXT]
//                  [--language L] [--ontology O] [--protocol P] [--conversation-id C]
//                  [--http HOST:PORT] [--timeout SECONDS] [--json]
// Prints the first reply (its ACL text, or one JSON line with --json). Exit status 0 when a
// reply came, 1 when none came in time or the reply is a `failure` (why on stderr), 2 on a bad
// argument.

#include <iostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "acl/acl_json.h"
#include "acl/string_codec.h"
#include "apps/command.h"
#include "apps/endpoint_options.h"
#include "apps/tls_option.h"
#include "core/error.h"
#include "transport/http_mtp/send_once.h"

namespace coral::apps {
namespace {

struct SendArgs {
  std::string to, performative = "request", content, language, ontology, protocol, conversation;
  std::string http = "127.0.0.1:0";
  double timeout = 10.0;
  bool json = false;
  TlsArgs tls;
};

acl::AgentId parse_receiver(const std::string& text) {
  try {
    return transport::http_mtp::parse_agent_address(text);
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--to", e.what());
  }
}

void run_send(const SendArgs& a) {
  acl::AclMessage message;
  const auto performative = acl::performative_from_string(a.performative);
  if (!performative)
    throw CLI::ValidationError("--performative",
                               "\"" + a.performative + "\" is not a FIPA communicative act");
  message.performative = *performative;
  message.receivers = {parse_receiver(a.to)};
  message.content = a.content;
  message.language = a.language;
  message.ontology = a.ontology;
  message.protocol = a.protocol;
  message.conversation_id = a.conversation;
  if (!(a.timeout > 0)) throw CLI::ValidationError("--timeout", "must be positive");
  transport::http_mtp::SendOnceOptions options;
  const auto endpoint = core::parse_host_port(a.http);  // checked by --http
  options.endpoint = {endpoint.host, endpoint.port};
  options.timeout = std::chrono::milliseconds(static_cast<long long>(a.timeout * 1000));
  apply_tls(a.tls, options.mtp);
  const auto result = transport::http_mtp::send_once(std::move(message), options);
  if (!result.reply)
    throw core::Error("no reply from " + a.to.substr(0, a.to.find(',')) + " within " +
                          fmt::format("{:g}", a.timeout) + " s",
                      "is the platform up at that URL, and does the agent answer this "
                      "performative (JADE's DF and AMS need --language fipa-sl0 --ontology "
                      "FIPA-Agent-Management)?");
  const acl::AclMessage& reply = *result.reply;
  if (a.json) {
    std::cout << acl::to_json(reply).dump() << std::endl;
  } else {
    std::cout << acl::serialize_message(reply) << std::endl;
  }
  if (reply.performative == acl::Performative::kFailure)
    throw core::Error("the reply is a failure: " + reply.content);
}

void setup_acl_send(CLI::App& root) {
  auto& acl = command_group(root, "acl",
                            "FIPA ACL messages: parse/normalize, benchmark the codec, send one");
  auto a = std::make_shared<SendArgs>();
  auto* send = acl.add_subcommand(
      "send", "Send one ACL message to a FIPA platform over HTTP and print the first reply");
  send->add_option("--to", a->to, "the receiver, NAME@PLATFORM,URL (more URLs after commas)")
      ->required();
  send->add_option("--performative", a->performative, "communicative act (default request)");
  send->add_option("--content", a->content, "the content");
  send->add_option("--language", a->language, "content language, e.g. fipa-sl0");
  send->add_option("--ontology", a->ontology, "ontology, e.g. FIPA-Agent-Management");
  send->add_option("--protocol", a->protocol, "interaction protocol, e.g. fipa-request");
  send->add_option("--conversation-id", a->conversation, "conversation id (default: made up)");
  send->add_option("--http", a->http,
                   "where this temporary platform's ACC listens for the reply (default "
                   "127.0.0.1:0, any free port)")
      ->check(host_port_check());
  send->add_option("--timeout", a->timeout, "seconds to wait for the reply (default 10)");
  send->add_flag("--json", a->json, "print the reply as one line of JSON");
  add_tls_options(send, a->tls);
  send->callback([a] { run_send(*a); });
}

}  // namespace

CORAL_REGISTER_COMMAND("acl send", setup_acl_send);

}  // namespace coral::apps
