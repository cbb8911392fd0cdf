#include "platform/protocols/request_responder.h"

#include "acl/lexer.h"
#include "acl/sl_expression.h"
#include "platform/agent.h"
#include "platform/protocols/request_initiator.h"

namespace coral::platform {

using acl::AclMessage;
using acl::MessageTemplate;
using acl::Performative;

std::string conversation_key(const AclMessage& m) {
  return (m.sender ? m.sender->name : std::string()) + " " + m.conversation_id;
}

namespace {

std::string reason_content(const std::string& why) {
  return acl::SlExpression::list({acl::SlExpression::word("error"), acl::SlExpression::string(why)})
      .to_string();
}

}  // namespace

RequestResponder::RequestResponder(Handlers handlers, std::optional<MessageTemplate> tpl)
    : handlers_(std::move(handlers)),
      template_(tpl ? *tpl : request_template()),
      cancel_template_(MessageTemplate::match_performative(Performative::kCancel) &&
                       MessageTemplate::match_protocol(kFipaRequest)) {}

MessageTemplate RequestResponder::request_template() {
  return MessageTemplate::match_performative(Performative::kRequest) &&
         MessageTemplate::match_protocol(kFipaRequest);
}

RequestResponder::Response RequestResponder::handle_request(const AclMessage& request) {
  if (handlers_.request) return handlers_.request(request);
  return std::nullopt;
}

std::optional<AclMessage> RequestResponder::prepare_result_notification(
    const AclMessage& request, const AclMessage* response) {
  if (handlers_.result) return handlers_.result(request, response);
  AclMessage done = request.create_reply(Performative::kInform);
  done.content =
      "((done " + (request.content.empty() ? std::string("(action)") : request.content) + "))";
  return done;
}

AclMessage RequestResponder::handle_cancel(const AclMessage& request, const AclMessage& cancel) {
  if (handlers_.cancel) return handlers_.cancel(request, cancel);
  AclMessage done = cancel.create_reply(Performative::kInform);
  done.content = "((done cancel))";
  return done;
}

void RequestResponder::reply(const AclMessage& request, AclMessage answer) {
  // Keep the conversation whatever the handler built.
  if (answer.receivers.empty())
    answer.receivers = request.reply_to.empty() && request.sender
                           ? std::vector<acl::AgentId>{*request.sender}
                           : request.reply_to;
  answer.conversation_id = request.conversation_id;
  answer.in_reply_to = request.reply_with;
  answer.protocol = request.protocol;
  agent().send(std::move(answer));
}

void RequestResponder::send_result(const AclMessage& request, AclMessage result) {
  pending_.erase(conversation_key(request));
  reply(request, std::move(result));
}

void RequestResponder::serve(const AclMessage& request) {
  Response response;
  try {
    response = handle_request(request);
    if (response && response->performative != Performative::kAgree) {
      // refuse, not-understood, or a direct inform/failure: the conversation ends here.
      reply(request, std::move(*response));
      return;
    }
    if (response) reply(request, *response);
    auto result = prepare_result_notification(request, response ? &*response : nullptr);
    if (result) {
      reply(request, std::move(*result));
    } else {
      pending_[conversation_key(request)] = request;
    }
  } catch (const NotUnderstood& e) {
    AclMessage nu = request.create_reply(Performative::kNotUnderstood);
    nu.content = reason_content(e.what());
    reply(request, std::move(nu));
  } catch (const acl::ParseError& e) {
    AclMessage nu = request.create_reply(Performative::kNotUnderstood);
    nu.content = reason_content(std::string("content: ") + e.what());
    reply(request, std::move(nu));
  } catch (const std::exception& e) {
    AclMessage failure = request.create_reply(Performative::kFailure);
    failure.content = acl::SlExpression::list({acl::SlExpression::word("internal-error"),
                                               acl::SlExpression::string(e.what())})
                          .to_string();
    reply(request, std::move(failure));
  }
}

void RequestResponder::action() {
  bool worked = false;
  while (auto cancel = agent().receive(cancel_template_)) {
    worked = true;
    auto it = pending_.find(conversation_key(*cancel));
    if (it == pending_.end()) {
      AclMessage failure = cancel->create_reply(Performative::kFailure);
      failure.content =
          reason_content("no pending request in conversation " + cancel->conversation_id);
      agent().send(std::move(failure));
      continue;
    }
    AclMessage request = std::move(it->second);
    pending_.erase(it);
    AclMessage answer = handle_cancel(request, *cancel);
    answer.in_reply_to = cancel->reply_with;
    answer.conversation_id = cancel->conversation_id;
    if (answer.receivers.empty() && cancel->sender) answer.receivers = {*cancel->sender};
    agent().send(std::move(answer));
  }
  if (auto request = agent().receive(template_)) {
    serve(*request);
    return;
  }
  if (!worked) block();
}

}  // namespace coral::platform
