#pragma once
/// \file
/// Who may send what to which agent of this platform (issue 33, part 3): the rules a platform
/// applies to every message that comes from another platform (the ACC of the HTTP MTP). A rules
/// file (JSON; `--permissions FILE`):
///
///     {"default": "deny",
///      "rules": [
///        {"name": "broker-drives-robots", "from": ["platform:coral-broker", "platform:jadeplat"],
///         "performatives": ["request", "cfp", "accept-proposal", "reject-proposal", "cancel"],
///         "to": ["robot*"], "effect": "allow"},
///        {"name": "anyone-asks-the-df", "from": ["*"], "performatives": ["*"], "to": ["df"]}],
///      "audit": {"file": "audit.jsonl", "to": ["robot*"]}}
///
/// A message for a local agent is checked against the rules in order; the first whose `from`,
/// `performatives` and `to` all match decides (`effect` allow, the default, or deny); none
/// matching: `default` (deny unless the file says allow). `from` patterns: `*`,
/// `platform:NAME` (the sender's platform, the part of its name after '@'), `agent:NAME@PLATFORM`
/// (the sender's full name), `subject:DN` (a client certificate's subject: never matches a
/// message that came without one). NAME, DN and `to` patterns may hold `*` wildcards. A message
/// that is not permitted is never delivered: the ACC answers `refuse` from the agent it was for,
/// `((unauthorised "…"))` naming the rule, and counts it. Every permitted message to an agent that
/// matches `audit.to` is appended to the audit file as one JSON line (time, sender, platform,
/// subject, performative, receiver, conversation-id, rule).
///
/// Ownership: a permitted message may still not change what another platform owns. The DF
/// refuses (rule `ownership`) a `register`, `modify` or `deregister` of a description whose agent
/// is not of the sender's platform, and the AMS every `modify`, `kill-agent`, `deregister` and
/// `create-agent` from another platform (the agents it manages are this platform's own).
///
/// Answers always come in: a message of an answering performative (agree, refuse, inform,
/// inform-if, inform-ref, failure, not-understood, propose, confirm, disconfirm) in a
/// conversation that the receiving agent opened with a message through this ACC's sender
/// (opened(); the newest 4096 conversations) is permitted by the rule `answer` — the rules speak
/// of who may start a conversation with whom.
///
/// Note: without TLS client certificates (issue 33, part 1) a sender's platform is what its
/// message says; these rules keep honest mistakes and casual hosts out, not a forger.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "acl/acl_message.h"
#include "core/recent_set.h"

namespace coral::platform {

struct PermissionRule {
  std::string name;
  std::vector<std::string> from, performatives, to;
  bool allow = true;
};

class Permissions {
 public:
  struct Decision {
    bool allowed = true;
    std::string rule;    ///< the deciding rule's name, or "default"
    std::string reason;  ///< for a refusal: who may not send what to whom, and the rule
  };

  /// Reads a rules file; throws core::Error naming the file and the field that is wrong.
  static Permissions read_file(const std::filesystem::path& path);
  /// The same from JSON text (`origin` names it in errors).
  static Permissions parse(const std::string& text, const std::string& origin);

  /// Checks `message` for the local agent `receiver` (its local name); `subject` is the sender's
  /// certificate subject, empty without one. Counts the decision; appends the audit line of a
  /// permitted message when `receiver` is audited. Thread-safe.
  Decision check(const acl::AclMessage& message, const std::string& receiver,
                 const std::string& subject = "");

  /// Notes a message sent to another platform: answers in its conversation may come back in.
  /// Thread-safe.
  void opened(const acl::AclMessage& message);

  std::uint64_t permitted() const { return permitted_.load(); }
  std::uint64_t refused() const { return refused_.load(); }
  const std::vector<PermissionRule>& rules() const { return rules_; }

  Permissions(Permissions&& other) noexcept;
  Permissions(const Permissions&) = delete;
  Permissions& operator=(const Permissions&) = delete;

 private:
  Permissions() = default;
  bool answers_own(const acl::AclMessage& message, const std::string& receiver);
  static std::string ownership(const acl::AclMessage& message, const std::string& receiver);
  void audit(const acl::AclMessage& message, const std::string& receiver,
             const std::string& subject, const std::string& rule);

  std::vector<PermissionRule> rules_;
  bool default_allow_ = false;
  std::filesystem::path audit_file_;
  std::vector<std::string> audit_to_;
  std::mutex audit_mutex_, opened_mutex_;
  core::RecentSet opened_{4096};  ///< "<local sender>\n<conversation-id>"
  std::ofstream audit_;
  std::atomic<std::uint64_t> permitted_{0}, refused_{0};
};

/// Whether `text` matches `pattern`, whose `*` stands for any run of characters.
bool glob_match(std::string_view pattern, std::string_view text);

/// The refusal the ACC sends for a message `decision` did not permit, from `receiver`'s AID.
acl::AclMessage refusal(const acl::AclMessage& message, const acl::AgentId& receiver,
                        const Permissions::Decision& decision);

}  // namespace coral::platform
