#pragma once
/// \file
/// MessageTemplate: a predicate over ACL messages built from field matches combined with
/// and / or / not, as JADE's MessageTemplate.MatchPerformative(…), and(…), or(…), not(…).

#include <functional>
#include <memory>
#include <string>

#include "acl/acl_message.h"

namespace coral::acl {

/// An immutable, cheaply copyable message predicate. The default template matches everything.
class MessageTemplate {
 public:
  /// Matches every message.
  MessageTemplate();

  /// Messages with this performative.
  static MessageTemplate match_performative(Performative performative);
  /// Messages whose sender is this agent (compared by name).
  static MessageTemplate match_sender(const AgentId& sender);
  /// Messages with this conversation-id.
  static MessageTemplate match_conversation_id(std::string conversation_id);
  /// Messages with this in-reply-to.
  static MessageTemplate match_in_reply_to(std::string in_reply_to);
  /// Messages with this reply-with.
  static MessageTemplate match_reply_with(std::string reply_with);
  /// Messages with this protocol.
  static MessageTemplate match_protocol(std::string protocol);
  /// Messages with this ontology.
  static MessageTemplate match_ontology(std::string ontology);
  /// Messages with this content language.
  static MessageTemplate match_language(std::string language);
  /// Messages for which `predicate` holds; `description` is shown by to_string().
  static MessageTemplate match_custom(std::function<bool(const AclMessage&)> predicate,
                                      std::string description = "custom");

  /// Both templates match.
  static MessageTemplate all_of(const MessageTemplate& a, const MessageTemplate& b);
  /// Either template matches.
  static MessageTemplate any_of(const MessageTemplate& a, const MessageTemplate& b);
  /// The template does not match.
  static MessageTemplate negation(const MessageTemplate& a);

  /// True when `message` satisfies this template.
  bool match(const AclMessage& message) const;
  /// A readable form, e.g. `(and (performative inform) (conversation-id "c1"))`.
  std::string to_string() const;

  struct Node;

 private:
  explicit MessageTemplate(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;
};

/// `a && b`: both match.
inline MessageTemplate operator&&(const MessageTemplate& a, const MessageTemplate& b) {
  return MessageTemplate::all_of(a, b);
}
/// `a || b`: either matches.
inline MessageTemplate operator||(const MessageTemplate& a, const MessageTemplate& b) {
  return MessageTemplate::any_of(a, b);
}
/// `!a`: a does not match.
inline MessageTemplate operator!(const MessageTemplate& a) { return MessageTemplate::negation(a); }

}  // namespace coral::acl
