#pragma once
/// \file
/// Responder of the FIPA Request protocol (SC00026), in the vocabulary of JADE's
/// AchieveREResponder: for each `request` (protocol fipa-request) it calls handle_request,
/// whose answer may be agree (then prepare_result_notification gives the inform/failure),
/// refuse or not-understood (the conversation ends), or nothing (the result follows at once).
/// A content the handler cannot read (it throws NotUnderstood or acl::ParseError) is answered
/// with not-understood naming the fault; any other exception with failure. A result may also be
/// sent later with send_result() — a `cancel` in the meantime calls handle_cancel.

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "core/error.h"
#include "platform/behaviour.h"

namespace coral::platform {

/// "<sender> <conversation-id>": what tells one conversation of an initiator from another.
std::string conversation_key(const acl::AclMessage& message);

/// Thrown by a handler to answer not-understood with this reason.
class NotUnderstood : public core::Error {
 public:
  using core::Error::Error;
};

/// Serves fipa-request conversations; a cyclic behaviour.
class RequestResponder : public CyclicBehaviour {
 public:
  /// Answer of handle_request: an agree, refuse or not-understood reply; nullopt = no agree.
  using Response = std::optional<acl::AclMessage>;
  /// Callbacks used by the default handle_… implementations.
  struct Handlers {
    std::function<Response(const acl::AclMessage&)> request;
    std::function<std::optional<acl::AclMessage>(const acl::AclMessage&, const acl::AclMessage*)>
        result;
    std::function<acl::AclMessage(const acl::AclMessage&, const acl::AclMessage&)> cancel;
  };

  /// Serves requests matching `tpl` (by default every fipa-request request).
  explicit RequestResponder(Handlers handlers = {},
                            std::optional<acl::MessageTemplate> tpl = std::nullopt);

  /// The template for requests of this protocol.
  static acl::MessageTemplate request_template();
  /// Sends a result (inform or failure) for a request answered earlier without one.
  void send_result(const acl::AclMessage& request, acl::AclMessage result);

  void action() override;

 protected:
  /// First answer to a request: agree, refuse, not-understood, or nullopt to go straight to
  /// the result. Throw NotUnderstood for a content you cannot read.
  virtual Response handle_request(const acl::AclMessage& request);
  /// The result (inform or failure) after `response` (null when there was no agree);
  /// nullopt means it will be sent later with send_result().
  virtual std::optional<acl::AclMessage> prepare_result_notification(
      const acl::AclMessage& request, const acl::AclMessage* response);
  /// Answer to a cancel of a pending request (default: inform done).
  virtual acl::AclMessage handle_cancel(const acl::AclMessage& request,
                                        const acl::AclMessage& cancel);

 private:
  void serve(const acl::AclMessage& request);
  void reply(const acl::AclMessage& request, acl::AclMessage answer);

  Handlers handlers_;
  acl::MessageTemplate template_;
  acl::MessageTemplate cancel_template_;
  // Requests awaiting a later result, by "<sender> <conversation-id>".
  std::map<std::string, acl::AclMessage> pending_;
};

}  // namespace coral::platform
