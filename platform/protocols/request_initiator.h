#pragma once
/// \file
/// Initiator of the FIPA Request protocol (SC00026, `fipa-request`), in the vocabulary of
/// JADE's AchieveREInitiator: it sends the request (each receiver gets its own reply-with,
/// all share one conversation-id), then dispatches agree / refuse / not-understood / inform /
/// failure to the handle_… callbacks, calls handle_all_responses once every receiver has
/// answered (or the reply-by deadline passed: handle_timeout first), and
/// handle_all_result_notifications when every accepted request has its result. cancel()
/// runs the cancel meta-protocol for the requests still open.

#include <functional>
#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "platform/behaviour.h"

namespace coral::platform {

/// Protocol names as they appear in :protocol.
inline constexpr const char* kFipaRequest = "fipa-request";

/// Sends a request and follows the conversation. Override the handlers, or set the
/// std::function members of `Handlers` and let the defaults call them.
class RequestInitiator : public Behaviour {
 public:
  /// Optional callbacks used by the default handle_… implementations.
  struct Handlers {
    std::function<void(const acl::AclMessage&)> agree, refuse, not_understood, inform, failure,
        out_of_sequence;
    std::function<void(const std::vector<acl::AclMessage>&)> all_responses,
        all_result_notifications;
    std::function<void()> timeout;
    std::function<void(const acl::AclMessage&)> cancel_result;
  };

  /// `request` names the receivers; its performative is set to request, its protocol to
  /// fipa-request; a missing conversation-id is generated. A reply-by is the deadline for the
  /// first answer of each receiver.
  explicit RequestInitiator(acl::AclMessage request, Handlers handlers = {});

  /// Sends `cancel` for every request that has no result yet; their inform/failure answers
  /// go to handle_cancel_result. Call it from the agent's thread (e.g. another behaviour).
  void cancel();
  /// The conversation-id used (set once the request is sent).
  const std::string& conversation_id() const { return request_.conversation_id; }

  void action() override;
  bool done() override { return finished_; }

 protected:
  virtual void handle_agree(const acl::AclMessage& m) { call(handlers_.agree, m); }
  virtual void handle_refuse(const acl::AclMessage& m) { call(handlers_.refuse, m); }
  virtual void handle_not_understood(const acl::AclMessage& m) {
    call(handlers_.not_understood, m);
  }
  virtual void handle_inform(const acl::AclMessage& m) { call(handlers_.inform, m); }
  virtual void handle_failure(const acl::AclMessage& m) { call(handlers_.failure, m); }
  /// A message of this conversation that fits no step of the protocol.
  virtual void handle_out_of_sequence(const acl::AclMessage& m) {
    call(handlers_.out_of_sequence, m);
  }
  /// Every first answer (agree, refuse, not-understood, or an inform/failure without agree).
  virtual void handle_all_responses(const std::vector<acl::AclMessage>& responses) {
    if (handlers_.all_responses) handlers_.all_responses(responses);
  }
  /// Every result (inform or failure).
  virtual void handle_all_result_notifications(const std::vector<acl::AclMessage>& results) {
    if (handlers_.all_result_notifications) handlers_.all_result_notifications(results);
  }
  /// The reply-by deadline passed before every receiver answered.
  virtual void handle_timeout() {
    if (handlers_.timeout) handlers_.timeout();
  }
  /// The inform or failure that answers a cancel.
  virtual void handle_cancel_result(const acl::AclMessage& m) { call(handlers_.cancel_result, m); }

 private:
  enum class Step { kWaitingResponse, kAgreed, kCancelling, kDone };
  struct Peer {
    acl::AgentId aid;
    std::string reply_with;
    Step step = Step::kWaitingResponse;
  };
  static void call(const std::function<void(const acl::AclMessage&)>& f, const acl::AclMessage& m) {
    if (f) f(m);
  }
  void send_requests();
  void handle_message(const acl::AclMessage& m);
  Peer* find_peer(const acl::AclMessage& m);
  void check_progress();

  acl::AclMessage request_;
  Handlers handlers_;
  std::vector<Peer> peers_;
  std::vector<acl::AclMessage> responses_, results_;
  bool sent_ = false, responses_reported_ = false, finished_ = false, cancel_pending_ = false;
  bool has_deadline_ = false;
  Clock::time_point deadline_;
};

}  // namespace coral::platform
