#include "acl/sl_expression.h"

#include <utility>

#include "acl/text.h"

namespace coral::acl {
namespace {

// Reads one expression starting at the lexer's position, with an explicit stack.
SlExpression read_one(Lexer& lexer, const ParseLimits& limits) {
  std::vector<SlExpression> stack;
  std::vector<size_t> open_offsets;
  for (;;) {
    Token token = lexer.next();
    SlExpression value;
    switch (token.kind) {
      case Token::kEnd:
        if (open_offsets.empty())
          lexer.fail(token.offset, "expected an expression, found end of input");
        lexer.fail(open_offsets.back(), "unbalanced parentheses: '(' never closed");
      case Token::kOpen:
        if (stack.size() >= limits.max_depth) {
          lexer.fail(token.offset, "expressions nested deeper than " +
                                       std::to_string(limits.max_depth) + " levels");
        }
        stack.emplace_back();
        open_offsets.push_back(token.offset);
        continue;
      case Token::kClose:
        if (stack.empty()) lexer.fail(token.offset, "unbalanced parentheses: unexpected ')'");
        value = std::move(stack.back());
        stack.pop_back();
        open_offsets.pop_back();
        break;
      case Token::kAtom:
        value = SlExpression::word(std::string(token.text));
        break;
      case Token::kString:
      case Token::kByteString:
        value = SlExpression::string(token_value(token));
        break;
    }
    if (stack.empty()) return value;
    stack.back().items.push_back(std::move(value));
  }
}

}  // namespace

SlExpression SlExpression::word(std::string text) {
  SlExpression e;
  e.kind = kWord;
  e.text = std::move(text);
  return e;
}

SlExpression SlExpression::string(std::string text) {
  SlExpression e;
  e.kind = kString;
  e.text = std::move(text);
  return e;
}

SlExpression SlExpression::list(std::vector<SlExpression> items) {
  SlExpression e;
  e.items = std::move(items);
  return e;
}

SlExpression SlExpression::list(std::initializer_list<SlExpression> items) {
  return list(std::vector<SlExpression>(items));
}

std::string SlExpression::head() const {
  if (kind != kList || items.empty() || items[0].kind != kWord) return {};
  std::string h = items[0].text;
  for (char& c : h) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return h;
}

const SlExpression* SlExpression::slot(std::string_view name) const {
  if (kind != kList) return nullptr;
  for (size_t i = 1; i + 1 < items.size(); ++i) {
    const auto& item = items[i];
    if (item.kind == kWord && item.text.size() == name.size() + 1 && item.text[0] == ':' &&
        equals_ignore_case(std::string_view(item.text).substr(1), name)) {
      return &items[i + 1];
    }
  }
  return nullptr;
}

void SlExpression::add_slot(std::string_view name, SlExpression value) {
  items.push_back(word(":" + std::string(name)));
  items.push_back(std::move(value));
}

void SlExpression::append_to(std::string& out) const {
  switch (kind) {
    case kWord:
      // Words read from input may be numbers or dates; write them as they came.
      if (!text.empty() && text.find_first_of("() \t\r\n\"") == std::string::npos) {
        out += text;
      } else {
        append_string(out, text);
      }
      return;
    case kString:
      append_string(out, text);
      return;
    case kList:
      out += '(';
      for (size_t i = 0; i < items.size(); ++i) {
        if (i) out += ' ';
        items[i].append_to(out);
      }
      out += ')';
      return;
  }
}

std::string SlExpression::to_string() const {
  std::string out;
  append_to(out);
  return out;
}

SlExpression parse_sl(std::string_view text, const ParseLimits& limits) {
  if (text.size() > limits.max_message_bytes) {
    throw ParseError(
        limits.max_message_bytes,
        "content longer than the limit of " + std::to_string(limits.max_message_bytes) + " bytes");
  }
  Lexer lexer(text);
  SlExpression value = read_one(lexer, limits);
  Token rest = lexer.next();
  if (rest.kind != Token::kEnd)
    throw ParseError(rest.offset, "unexpected text after the expression");
  return value;
}

std::vector<SlExpression> parse_sl_sequence(std::string_view text, const ParseLimits& limits) {
  if (text.size() > limits.max_message_bytes) {
    throw ParseError(
        limits.max_message_bytes,
        "content longer than the limit of " + std::to_string(limits.max_message_bytes) + " bytes");
  }
  Lexer lexer(text);
  std::vector<SlExpression> values;
  while (lexer.peek().kind != Token::kEnd) values.push_back(read_one(lexer, limits));
  return values;
}

SlExpression agent_id_to_sl(const AgentId& aid) {
  SlExpression term = SlExpression::list({SlExpression::word("agent-identifier")});
  term.add_slot("name", SlExpression::word(aid.name));
  if (!aid.addresses.empty()) {
    SlExpression addresses = SlExpression::list({SlExpression::word("sequence")});
    for (const auto& a : aid.addresses) addresses.items.push_back(SlExpression::word(a));
    term.add_slot("addresses", std::move(addresses));
  }
  if (!aid.resolvers.empty()) {
    SlExpression resolvers = SlExpression::list({SlExpression::word("sequence")});
    for (const auto& r : aid.resolvers) resolvers.items.push_back(agent_id_to_sl(r));
    term.add_slot("resolvers", std::move(resolvers));
  }
  for (const auto& [name, value] : aid.user_defined) term.add_slot(name, SlExpression::word(value));
  return term;
}

AgentId agent_id_from_sl(const SlExpression& term) {
  if (term.head() != "agent-identifier") {
    throw core::Error("expected (agent-identifier :name …), found " +
                      term.to_string().substr(0, 80));
  }
  const SlExpression* name = term.slot("name");
  if (!name || !name->is_atom())
    throw core::Error("agent-identifier without :name: " + term.to_string().substr(0, 80));
  AgentId aid(name->text);
  if (const SlExpression* addresses = term.slot("addresses")) {
    for (size_t i = 1; i < addresses->items.size(); ++i) {
      if (addresses->items[i].is_atom()) aid.addresses.push_back(addresses->items[i].text);
    }
  }
  if (const SlExpression* resolvers = term.slot("resolvers")) {
    for (size_t i = 1; i < resolvers->items.size(); ++i)
      aid.resolvers.push_back(agent_id_from_sl(resolvers->items[i]));
  }
  return aid;
}

}  // namespace coral::acl
