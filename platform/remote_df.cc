#include "platform/remote_df.h"

#include <algorithm>

#include "acl/message_template.h"
#include "acl/sl_expression.h"
#include "platform/agent.h"
#include "platform/df_client.h"

namespace coral::platform {

namespace {
/// Between the agent's name and a sequence number in the conversation ids of the requests.
constexpr const char* kConversationInfix = "-remote-df-";
}  // namespace

RemoteDfRegistration::RemoteDfRegistration(RemoteDfOptions options,
                                           std::function<void(const std::string&)> on_event,
                                           std::function<void()> on_finished)
    : options_(std::move(options)),
      on_event_(std::move(on_event)),
      on_finished_(std::move(on_finished)) {}

int RemoteDfRegistration::on_end() {
  if (on_finished_) on_finished_();
  return 0;
}

void RemoteDfRegistration::event(const std::string& line) {
  if (line == last_event_) return;  // a DF that keeps failing the same way is said once
  last_event_ = line;
  if (on_event_) on_event_(line);
}

void RemoteDfRegistration::send(Pending what) {
  acl::AclMessage request;
  switch (what) {
    case Pending::kRegister:
      request = df_register_request(options_.df, options_.description);
      break;
    case Pending::kModify:
      request = df_modify_request(options_.df, options_.description);
      break;
    case Pending::kSearch: {
      DfAgentDescription tpl;  // by name alone: a DF matches an AID template on its name
      tpl.name = acl::AgentId(name().name);
      SearchConstraints constraints;
      constraints.max_results = 1;
      request = df_search_request(options_.df, tpl, constraints);
      break;
    }
    case Pending::kDeregister:
      request = df_deregister_request(options_.df, acl::AgentId(name().name));
      break;
    case Pending::kNone:
      return;
  }
  // The agent's full name: the remote DF's own registrations in this platform (a federation both
  // ways) send requests named alike from their side.
  conversation_ = agent().aid().name + kConversationInfix + std::to_string(++sequence_);
  request.conversation_id = conversation_;
  request.reply_with = conversation_;
  pending_ = what;
  deadline_ = now() + options_.answer_timeout;
  ++requests_;
  agent().send(std::move(request));
}

void RemoteDfRegistration::accepted() {
  pending_ = Pending::kNone;
  next_ = now() + options_.check_every;
  if (!registered_.exchange(true)) {
    ++registrations_;
    event("registered with " + options_.df.name);
  }
}

void RemoteDfRegistration::retry_later(const std::string& why) {
  event(why);
  pending_ = Pending::kNone;
  next_ = now() + options_.check_every;
}

void RemoteDfRegistration::handle_search(const acl::AclMessage& reply) {
  std::vector<DfAgentDescription> found;
  try {
    found = df_search_result(reply);
  } catch (const std::exception& e) {
    // Told to the DF as FIPA asks of a message one cannot read: not-understood, with the reason.
    acl::AclMessage answer = reply.create_reply(acl::Performative::kNotUnderstood);
    answer.content = "(" +
                     acl::SlExpression::string(std::string("unreadable search result: ") + e.what())
                         .to_string() +
                     ")";
    agent().send(std::move(answer));
    return retry_later(options_.df.name + " answered a search unreadably: " + e.what());
  }
  const bool present = std::any_of(found.begin(), found.end(),
                                   [&](const auto& d) { return d.name.name == name().name; });
  if (present) return accepted();
  if (registered_.exchange(false))
    event(options_.df.name + " no longer holds " + name().name +
          " (its platform restarted?): registering again");
  send(Pending::kRegister);
}

void RemoteDfRegistration::handle(const acl::AclMessage& reply) {
  using acl::Performative;
  if (reply.performative == Performative::kAgree) {
    deadline_ = now() + options_.answer_timeout;  // the result follows
    return;
  }
  const Pending what = pending_;
  if (!reply.sender || reply.sender->name != options_.df.name) {
    // This platform's failure to deliver the request (the DF's platform is down or unknown).
    if (what == Pending::kDeregister) {
      event(options_.df.name + " cannot be reached to deregister: " + reply.content);
      finished_ = true;
      return;
    }
    reachable_ = false;
    return retry_later(options_.df.name + " cannot be reached: " + reply.content);
  }
  if (!reachable_) {
    reachable_ = true;
    event(options_.df.name + " answers again");
  }
  if (what == Pending::kDeregister) {
    registered_ = false;
    pending_ = Pending::kNone;
    event(reply.performative == Performative::kInform
              ? "deregistered from " + options_.df.name
              : options_.df.name + " refused the deregistration: " + reply.content);
    finished_ = true;
    return;
  }
  const bool inform = reply.performative == Performative::kInform;
  if (what == Pending::kSearch) {
    if (inform) return handle_search(reply);
  } else if (inform) {
    return accepted();
  } else if (what == Pending::kRegister && reply.performative == Performative::kFailure &&
             reply.content.find("already-registered") != std::string::npos) {
    return send(Pending::kModify);  // a registration of an earlier run under this name
  }
  retry_later(options_.df.name + " answered " + std::string(acl::to_string(reply.performative)) +
              ": " + reply.content);
}

acl::MessageTemplate RemoteDfRegistration::answers_for(const acl::AgentId& agent) {
  const std::string prefix = agent.name + kConversationInfix;
  return acl::MessageTemplate::match_custom(
      [prefix](const acl::AclMessage& m) { return m.conversation_id.starts_with(prefix); },
      "remote-df-answers");
}

void RemoteDfRegistration::deregister() {
  withdrawing_ = true;
  send(Pending::kDeregister);
  restart();
}

void RemoteDfRegistration::action() {
  if (options_.description.name.name.empty()) options_.description.name = agent().aid();
  if (finished_.load()) return;
  while (pending_ != Pending::kNone) {
    auto reply = agent().receive(acl::MessageTemplate::match_conversation_id(conversation_));
    if (!reply) break;
    handle(*reply);
    if (finished_.load()) return;
  }
  const auto t = now();
  if (pending_ != Pending::kNone && t >= deadline_) {
    if (pending_ == Pending::kDeregister) {
      event(options_.df.name + " did not answer the deregistration");
      finished_ = true;
      return;
    }
    if (reachable_) event(options_.df.name + " does not answer");
    reachable_ = false;
    pending_ = Pending::kNone;
    next_ = t;  // look again at once, then every check_every
  }
  if (pending_ == Pending::kNone && !withdrawing_ && t >= next_) {
    send(registered_.load() || !reachable_ ? Pending::kSearch : Pending::kRegister);
    next_ = t + options_.check_every;
  }
  block_until(pending_ != Pending::kNone ? std::min(deadline_, next_) : next_);
}

}  // namespace coral::platform
