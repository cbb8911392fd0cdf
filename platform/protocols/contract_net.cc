#include "platform/protocols/contract_net.h"

#include "acl/lexer.h"
#include "acl/sl_expression.h"
#include "platform/agent.h"
#include "platform/protocols/request_responder.h"

namespace coral::platform {

using acl::AclMessage;
using acl::MessageTemplate;
using acl::Performative;

ContractNetInitiator::ContractNetInitiator(AclMessage cfp, Handlers handlers)
    : cfp_(std::move(cfp)), handlers_(std::move(handlers)) {
  cfp_.performative = Performative::kCfp;
  cfp_.protocol = kFipaContractNet;
}

void ContractNetInitiator::send_cfps() {
  sent_ = true;
  Agent& me = agent();
  if (cfp_.conversation_id.empty()) cfp_.conversation_id = me.new_conversation_id();
  if (cfp_.reply_by) {
    has_deadline_ = true;
    auto when = cfp_.reply_by->to_time_point();
    deadline_ = now() + std::chrono::duration_cast<Clock::duration>(
                            when - std::chrono::system_clock::now());
  }
  size_t index = 0;
  for (const auto& receiver : cfp_.receivers) {
    answered_[receiver.name] = false;
    AclMessage m = cfp_;
    m.receivers = {receiver};
    m.reply_with = cfp_.conversation_id + "-P" + std::to_string(index++);
    by_reply_with_[m.reply_with] = receiver.name;
    me.send(std::move(m));
  }
}

void ContractNetInitiator::close_proposals() {
  proposals_closed_ = true;
  std::vector<AclMessage> acceptances;
  handle_all_responses(responses_, acceptances);
  // Every proposal gets an answer: those the handler left out are rejected.
  std::map<std::string, bool> answered_proposal;
  for (auto& a : acceptances) {
    a.conversation_id = cfp_.conversation_id;
    a.protocol = kFipaContractNet;
    for (const auto& r : a.receivers) {
      answered_proposal[r.name] = true;
      if (a.performative == Performative::kAcceptProposal) awaiting_result_[r.name] = true;
    }
    agent().send(a);
  }
  for (const auto& response : responses_) {
    if (response.performative != Performative::kPropose || !response.sender) continue;
    if (answered_proposal.count(response.sender->name)) continue;
    AclMessage reject = response.create_reply(Performative::kRejectProposal);
    agent().send(std::move(reject));
  }
  if (awaiting_result_.empty()) {
    finished_ = true;
    handle_all_result_notifications(results_);
  }
}

void ContractNetInitiator::action() {
  if (!sent_) send_cfps();
  auto tpl = MessageTemplate::match_conversation_id(cfp_.conversation_id) &&
             !MessageTemplate::match_performative(Performative::kCfp);
  while (!finished_) {
    auto m = agent().receive(tpl);
    if (!m) break;
    // Who answers: by in-reply-to (the AMS failure for an unknown receiver comes from the AMS),
    // else by sender.
    auto by_reply = by_reply_with_.find(m->in_reply_to);
    std::string from = by_reply != by_reply_with_.end() ? by_reply->second
                       : m->sender                      ? m->sender->name
                                                        : "";
    if (!proposals_closed_) {
      auto it = answered_.find(from);
      if (it == answered_.end() || it->second) continue;  // not ours, or a second answer
      if (m->performative == Performative::kPropose) {
        handle_propose(*m);
      } else if (m->performative == Performative::kRefuse) {
        handle_refuse(*m);
      } else if (m->performative == Performative::kNotUnderstood) {
        handle_not_understood(*m);
      } else if (m->performative == Performative::kFailure && m->sender &&
                 m->sender->local_name() == "ams") {
        handle_failure(*m);
      } else {
        continue;
      }
      it->second = true;
      responses_.push_back(*m);
    } else {
      auto it = awaiting_result_.find(from);
      if (it == awaiting_result_.end()) continue;
      if (m->performative == Performative::kInform) {
        handle_inform(*m);
      } else if (m->performative == Performative::kFailure) {
        handle_failure(*m);
      } else {
        continue;
      }
      awaiting_result_.erase(it);
      results_.push_back(*m);
      if (awaiting_result_.empty()) {
        finished_ = true;
        handle_all_result_notifications(results_);
      }
    }
  }
  if (finished_) return;
  if (!proposals_closed_) {
    bool all = true;
    for (const auto& [name, answered] : answered_) all &= answered;
    if (!all && has_deadline_ && now() >= deadline_) {
      handle_timeout();
      all = true;
    }
    if (all) {
      close_proposals();
      if (finished_) return;
    } else if (has_deadline_) {
      block_until(deadline_);
      return;
    }
  }
  block();
}

ContractNetResponder::ContractNetResponder(Handlers handlers) : handlers_(std::move(handlers)) {}

AclMessage ContractNetResponder::handle_cfp(const AclMessage& cfp) {
  if (handlers_.cfp) return handlers_.cfp(cfp);
  return cfp.create_reply(Performative::kRefuse);
}

AclMessage ContractNetResponder::handle_accept_proposal(const AclMessage& cfp,
                                                        const AclMessage& propose,
                                                        const AclMessage& accept) {
  if (handlers_.accept) return handlers_.accept(cfp, propose, accept);
  return accept.create_reply(Performative::kInform);
}

void ContractNetResponder::handle_reject_proposal(const AclMessage& cfp, const AclMessage& propose,
                                                  const AclMessage& reject) {
  if (handlers_.reject) handlers_.reject(cfp, propose, reject);
}

void ContractNetResponder::answer(const AclMessage& to, AclMessage reply) {
  if (reply.receivers.empty() && to.sender) reply.receivers = {*to.sender};
  reply.conversation_id = to.conversation_id;
  reply.in_reply_to = to.reply_with;
  reply.protocol = kFipaContractNet;
  agent().send(std::move(reply));
}

void ContractNetResponder::action() {
  auto tpl = MessageTemplate::match_protocol(kFipaContractNet) &&
             (MessageTemplate::match_performative(Performative::kCfp) ||
              MessageTemplate::match_performative(Performative::kAcceptProposal) ||
              MessageTemplate::match_performative(Performative::kRejectProposal));
  auto m = agent().receive(tpl);
  if (!m) {
    block();
    return;
  }
  std::string key = conversation_key(*m);
  if (m->performative == Performative::kCfp) {
    AclMessage reply;
    try {
      reply = handle_cfp(*m);
    } catch (const NotUnderstood& e) {
      reply = m->create_reply(Performative::kNotUnderstood);
      reply.content = acl::SlExpression::list(
                          {acl::SlExpression::word("error"), acl::SlExpression::string(e.what())})
                          .to_string();
    } catch (const acl::ParseError& e) {
      reply = m->create_reply(Performative::kNotUnderstood);
      reply.content = acl::SlExpression::list(
                          {acl::SlExpression::word("error"), acl::SlExpression::string(e.what())})
                          .to_string();
    }
    if (reply.performative == Performative::kPropose) {
      reply.reply_with = m->conversation_id + "-" + agent().local_name();
      open_[key] = Open{*m, reply};
    }
    answer(*m, std::move(reply));
    return;
  }
  auto it = open_.find(key);
  if (it == open_.end()) return;  // not (or no longer) ours
  Open open = std::move(it->second);
  open_.erase(it);
  if (m->performative == Performative::kAcceptProposal) {
    AclMessage result;
    try {
      result = handle_accept_proposal(open.cfp, open.propose, *m);
    } catch (const std::exception& e) {
      result = m->create_reply(Performative::kFailure);
      result.content = acl::SlExpression::list({acl::SlExpression::word("internal-error"),
                                                acl::SlExpression::string(e.what())})
                           .to_string();
    }
    answer(*m, std::move(result));
  } else {
    handle_reject_proposal(open.cfp, open.propose, *m);
  }
}

}  // namespace coral::platform
