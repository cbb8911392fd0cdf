#include "platform/protocols/request_initiator.h"

#include "acl/message_template.h"
#include "acl/string_codec.h"
#include "platform/agent.h"

namespace coral::platform {

using acl::AclMessage;
using acl::Performative;

RequestInitiator::RequestInitiator(AclMessage request, Handlers handlers)
    : request_(std::move(request)), handlers_(std::move(handlers)) {
  request_.performative = Performative::kRequest;
  request_.protocol = kFipaRequest;
}

void RequestInitiator::send_requests() {
  sent_ = true;
  Agent& me = agent();
  if (request_.conversation_id.empty()) request_.conversation_id = me.new_conversation_id();
  if (request_.reply_by) {
    has_deadline_ = true;
    auto when = request_.reply_by->to_time_point();
    deadline_ = now() + std::chrono::duration_cast<Clock::duration>(
                            when - std::chrono::system_clock::now());
  }
  size_t index = 0;
  for (const auto& receiver : request_.receivers) {
    Peer peer{receiver, request_.conversation_id + "-R" + std::to_string(index++)};
    AclMessage m = request_;
    m.receivers = {receiver};
    m.reply_with = peer.reply_with;
    peers_.push_back(std::move(peer));
    me.send(std::move(m));
  }
  if (peers_.empty()) check_progress();
}

RequestInitiator::Peer* RequestInitiator::find_peer(const AclMessage& m) {
  for (auto& peer : peers_) {
    if (!m.in_reply_to.empty() && m.in_reply_to == peer.reply_with) return &peer;
  }
  // Some agents do not echo reply-with; fall back on the sender (or, for the AMS failure of an
  // unknown receiver, the receiver named in it is not parsed: take the first open peer).
  for (auto& peer : peers_) {
    if (m.sender && m.sender->name == peer.aid.name) return &peer;
  }
  return nullptr;
}

void RequestInitiator::handle_message(const AclMessage& m) {
  Peer* peer = find_peer(m);
  if (!peer || peer->step == Step::kDone) {
    handle_out_of_sequence(m);
    return;
  }
  switch (m.performative) {
    case Performative::kAgree:
      if (peer->step != Step::kWaitingResponse) {
        handle_out_of_sequence(m);
        return;
      }
      peer->step = Step::kAgreed;
      responses_.push_back(m);
      handle_agree(m);
      break;
    case Performative::kRefuse:
    case Performative::kNotUnderstood:
      if (peer->step == Step::kWaitingResponse) responses_.push_back(m);
      peer->step = Step::kDone;
      if (m.performative == Performative::kRefuse) {
        handle_refuse(m);
      } else {
        handle_not_understood(m);
      }
      break;
    case Performative::kInform:
    case Performative::kFailure:
      if (peer->step == Step::kCancelling) {
        peer->step = Step::kDone;
        handle_cancel_result(m);
        break;
      }
      if (peer->step == Step::kWaitingResponse) responses_.push_back(m);
      peer->step = Step::kDone;
      results_.push_back(m);
      if (m.performative == Performative::kInform) {
        handle_inform(m);
      } else {
        handle_failure(m);
      }
      break;
    default:
      handle_out_of_sequence(m);
  }
}

void RequestInitiator::check_progress() {
  if (!responses_reported_) {
    bool all_answered = true;
    for (const auto& peer : peers_) all_answered &= peer.step != Step::kWaitingResponse;
    bool expired = has_deadline_ && now() >= deadline_;
    if (!all_answered && expired) {
      handle_timeout();
      // Receivers that never answered are dropped from the conversation.
      for (auto& peer : peers_) {
        if (peer.step == Step::kWaitingResponse) peer.step = Step::kDone;
      }
      all_answered = true;
    }
    if (all_answered) {
      responses_reported_ = true;
      handle_all_responses(responses_);
    }
  }
  bool all_done = true;
  for (const auto& peer : peers_) all_done &= peer.step == Step::kDone;
  if (responses_reported_ && all_done) {
    finished_ = true;
    handle_all_result_notifications(results_);
  }
}

void RequestInitiator::cancel() {
  cancel_pending_ = true;
  restart();
}

void RequestInitiator::action() {
  if (!sent_) send_requests();
  if (cancel_pending_) {
    cancel_pending_ = false;
    for (auto& peer : peers_) {
      if (peer.step == Step::kDone || peer.step == Step::kCancelling) continue;
      AclMessage c(Performative::kCancel);
      c.receivers = {peer.aid};
      c.conversation_id = request_.conversation_id;
      c.protocol = request_.protocol;
      c.language = request_.language;
      c.ontology = request_.ontology;
      c.reply_with = peer.reply_with;
      c.content = request_.content;
      peer.step = Step::kCancelling;
      agent().send(std::move(c));
    }
  }
  auto tpl = acl::MessageTemplate::match_conversation_id(request_.conversation_id) &&
             !acl::MessageTemplate::match_performative(Performative::kRequest) &&
             !acl::MessageTemplate::match_performative(Performative::kCancel);
  while (!finished_) {
    auto m = agent().receive(tpl);
    if (!m) break;
    handle_message(*m);
    check_progress();
  }
  if (!finished_) check_progress();
  if (finished_ || cancel_pending_) return;  // A cancel asked for meanwhile runs next step.
  if (has_deadline_ && !responses_reported_) {
    block_until(deadline_);
  } else {
    block();
  }
}

}  // namespace coral::platform
