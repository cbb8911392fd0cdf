#pragma once
/// \file
/// FIPA Contract Net (SC00029, `fipa-contract-net`), in the vocabulary of JADE's
/// ContractNetInitiator / ContractNetResponder: cfp → propose / refuse (until the reply-by
/// deadline) → accept-proposal / reject-proposal → inform / failure.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "acl/message_template.h"
#include "platform/behaviour.h"

namespace coral::platform {

/// Protocol name as it appears in :protocol.
inline constexpr const char* kFipaContractNet = "fipa-contract-net";

/// Calls for proposals, picks among them, and follows the accepted ones to their results.
class ContractNetInitiator : public Behaviour {
 public:
  /// Callbacks used by the default handle_… implementations.
  struct Handlers {
    std::function<void(const acl::AclMessage&)> propose, refuse, not_understood, inform, failure;
    /// Gets every response; fills `acceptances` with accept-proposal / reject-proposal replies.
    std::function<void(const std::vector<acl::AclMessage>&, std::vector<acl::AclMessage>&)>
        all_responses;
    std::function<void(const std::vector<acl::AclMessage>&)> all_result_notifications;
    std::function<void()> timeout;
  };

  /// `cfp` names the receivers; its reply-by (if any) is the deadline for proposals.
  explicit ContractNetInitiator(acl::AclMessage cfp, Handlers handlers = {});
  /// The conversation-id used (set once the cfp is sent).
  const std::string& conversation_id() const { return cfp_.conversation_id; }

  void action() override;
  bool done() override { return finished_; }

 protected:
  virtual void handle_propose(const acl::AclMessage& m) { call(handlers_.propose, m); }
  virtual void handle_refuse(const acl::AclMessage& m) { call(handlers_.refuse, m); }
  virtual void handle_not_understood(const acl::AclMessage& m) {
    call(handlers_.not_understood, m);
  }
  virtual void handle_inform(const acl::AclMessage& m) { call(handlers_.inform, m); }
  virtual void handle_failure(const acl::AclMessage& m) { call(handlers_.failure, m); }
  /// The deadline for proposals passed before every receiver answered.
  virtual void handle_timeout() {
    if (handlers_.timeout) handlers_.timeout();
  }
  /// Every response; push accept-proposal / reject-proposal replies (create_reply of the
  /// proposals) into `acceptances`. Proposals left out are rejected automatically.
  virtual void handle_all_responses(const std::vector<acl::AclMessage>& responses,
                                    std::vector<acl::AclMessage>& acceptances) {
    if (handlers_.all_responses) handlers_.all_responses(responses, acceptances);
  }
  /// The results of the accepted proposals.
  virtual void handle_all_result_notifications(const std::vector<acl::AclMessage>& results) {
    if (handlers_.all_result_notifications) handlers_.all_result_notifications(results);
  }

 private:
  static void call(const std::function<void(const acl::AclMessage&)>& f, const acl::AclMessage& m) {
    if (f) f(m);
  }
  void send_cfps();
  void close_proposals();

  acl::AclMessage cfp_;
  Handlers handlers_;
  std::map<std::string, bool> answered_;              // receiver name → answered
  std::map<std::string, std::string> by_reply_with_;  // reply-with of each cfp → receiver name
  std::vector<acl::AclMessage> responses_, results_;
  std::map<std::string, bool> awaiting_result_;
  bool sent_ = false, proposals_closed_ = false, finished_ = false, has_deadline_ = false;
  Clock::time_point deadline_;
};

/// Answers calls for proposals; a cyclic behaviour.
class ContractNetResponder : public CyclicBehaviour {
 public:
  /// Callbacks used by the default handle_… implementations.
  struct Handlers {
    /// propose or refuse (throw NotUnderstood for a content you cannot read).
    std::function<acl::AclMessage(const acl::AclMessage& cfp)> cfp;
    /// inform or failure.
    std::function<acl::AclMessage(const acl::AclMessage& cfp, const acl::AclMessage& propose,
                                  const acl::AclMessage& accept)>
        accept;
    std::function<void(const acl::AclMessage& cfp, const acl::AclMessage& propose,
                       const acl::AclMessage& reject)>
        reject;
  };
  explicit ContractNetResponder(Handlers handlers = {});

  void action() override;

 protected:
  virtual acl::AclMessage handle_cfp(const acl::AclMessage& cfp);
  virtual acl::AclMessage handle_accept_proposal(const acl::AclMessage& cfp,
                                                 const acl::AclMessage& propose,
                                                 const acl::AclMessage& accept);
  virtual void handle_reject_proposal(const acl::AclMessage& cfp, const acl::AclMessage& propose,
                                      const acl::AclMessage& reject);

 private:
  void answer(const acl::AclMessage& to, acl::AclMessage reply);
  Handlers handlers_;
  struct Open {
    acl::AclMessage cfp, propose;
  };
  std::map<std::string, Open> open_;  // "<initiator> <conversation-id>"
};

}  // namespace coral::platform
