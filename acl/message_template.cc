#include "acl/message_template.h"

#include <utility>

namespace coral::acl {

struct MessageTemplate::Node {
  enum Kind {
    kAll,
    kPerformative,
    kSender,
    kConversationId,
    kInReplyTo,
    kReplyWith,
    kProtocol,
    kOntology,
    kLanguage,
    kCustom,
    kAnd,
    kOr,
    kNot
  };
  Kind kind = kAll;
  Performative performative = Performative::kInform;
  std::string text;
  std::function<bool(const AclMessage&)> predicate;
  std::shared_ptr<const Node> left, right;
};

namespace {

using Node = MessageTemplate::Node;

std::shared_ptr<const Node> text_node(Node::Kind kind, std::string text) {
  auto node = std::make_shared<Node>();
  node->kind = kind;
  node->text = std::move(text);
  return node;
}

bool matches(const Node& node, const AclMessage& m) {
  switch (node.kind) {
    case Node::kAll:
      return true;
    case Node::kPerformative:
      return m.performative == node.performative;
    case Node::kSender:
      return m.sender && m.sender->name == node.text;
    case Node::kConversationId:
      return m.conversation_id == node.text;
    case Node::kInReplyTo:
      return m.in_reply_to == node.text;
    case Node::kReplyWith:
      return m.reply_with == node.text;
    case Node::kProtocol:
      return m.protocol == node.text;
    case Node::kOntology:
      return m.ontology == node.text;
    case Node::kLanguage:
      return m.language == node.text;
    case Node::kCustom:
      return node.predicate(m);
    case Node::kAnd:
      return matches(*node.left, m) && matches(*node.right, m);
    case Node::kOr:
      return matches(*node.left, m) || matches(*node.right, m);
    case Node::kNot:
      return !matches(*node.left, m);
  }
  return false;
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string describe(const Node& node) {
  switch (node.kind) {
    case Node::kAll:
      return "(any)";
    case Node::kPerformative:
      return "(performative " + std::string(acl::to_string(node.performative)) + ")";
    case Node::kSender:
      return "(sender " + quoted(node.text) + ")";
    case Node::kConversationId:
      return "(conversation-id " + quoted(node.text) + ")";
    case Node::kInReplyTo:
      return "(in-reply-to " + quoted(node.text) + ")";
    case Node::kReplyWith:
      return "(reply-with " + quoted(node.text) + ")";
    case Node::kProtocol:
      return "(protocol " + quoted(node.text) + ")";
    case Node::kOntology:
      return "(ontology " + quoted(node.text) + ")";
    case Node::kLanguage:
      return "(language " + quoted(node.text) + ")";
    case Node::kCustom:
      return "(" + node.text + ")";
    case Node::kAnd:
      return "(and " + describe(*node.left) + " " + describe(*node.right) + ")";
    case Node::kOr:
      return "(or " + describe(*node.left) + " " + describe(*node.right) + ")";
    case Node::kNot:
      return "(not " + describe(*node.left) + ")";
  }
  return "?";
}

}  // namespace

MessageTemplate::MessageTemplate() : node_(std::make_shared<Node>()) {}

MessageTemplate MessageTemplate::match_performative(Performative performative) {
  auto node = std::make_shared<Node>();
  node->kind = Node::kPerformative;
  node->performative = performative;
  return MessageTemplate(std::move(node));
}

MessageTemplate MessageTemplate::match_sender(const AgentId& sender) {
  return MessageTemplate(text_node(Node::kSender, sender.name));
}
MessageTemplate MessageTemplate::match_conversation_id(std::string id) {
  return MessageTemplate(text_node(Node::kConversationId, std::move(id)));
}
MessageTemplate MessageTemplate::match_in_reply_to(std::string in_reply_to) {
  return MessageTemplate(text_node(Node::kInReplyTo, std::move(in_reply_to)));
}
MessageTemplate MessageTemplate::match_reply_with(std::string reply_with) {
  return MessageTemplate(text_node(Node::kReplyWith, std::move(reply_with)));
}
MessageTemplate MessageTemplate::match_protocol(std::string protocol) {
  return MessageTemplate(text_node(Node::kProtocol, std::move(protocol)));
}
MessageTemplate MessageTemplate::match_ontology(std::string ontology) {
  return MessageTemplate(text_node(Node::kOntology, std::move(ontology)));
}
MessageTemplate MessageTemplate::match_language(std::string language) {
  return MessageTemplate(text_node(Node::kLanguage, std::move(language)));
}

MessageTemplate MessageTemplate::match_custom(std::function<bool(const AclMessage&)> predicate,
                                              std::string description) {
  auto node = std::make_shared<Node>();
  node->kind = Node::kCustom;
  node->predicate = std::move(predicate);
  node->text = std::move(description);
  return MessageTemplate(std::move(node));
}

MessageTemplate MessageTemplate::all_of(const MessageTemplate& a, const MessageTemplate& b) {
  auto node = std::make_shared<Node>();
  node->kind = Node::kAnd;
  node->left = a.node_;
  node->right = b.node_;
  return MessageTemplate(std::move(node));
}

MessageTemplate MessageTemplate::any_of(const MessageTemplate& a, const MessageTemplate& b) {
  auto node = std::make_shared<Node>();
  node->kind = Node::kOr;
  node->left = a.node_;
  node->right = b.node_;
  return MessageTemplate(std::move(node));
}

MessageTemplate MessageTemplate::negation(const MessageTemplate& a) {
  auto node = std::make_shared<Node>();
  node->kind = Node::kNot;
  node->left = a.node_;
  return MessageTemplate(std::move(node));
}

bool MessageTemplate::match(const AclMessage& message) const { return matches(*node_, message); }

std::string MessageTemplate::to_string() const { return describe(*node_); }

}  // namespace coral::acl
