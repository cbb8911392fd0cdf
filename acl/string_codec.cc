#include "acl/string_codec.h"

namespace coral::acl {
namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool keyword_is(std::string_view text, std::string_view keyword) {
  if (text.size() != keyword.size()) return false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (lower(text[i]) != keyword[i]) return false;
  }
  return true;
}

bool is_user_defined(std::string_view name) {
  return name.size() > 2 && (name[0] == 'X' || name[0] == 'x') && name[1] == '-';
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case Token::kEnd:
      return "end of input";
    case Token::kOpen:
      return "'('";
    case Token::kClose:
      return "')'";
    case Token::kAtom:
      return "word \"" + std::string(token.text.substr(0, 40)) + "\"";
    case Token::kString:
    case Token::kByteString:
      return "a string";
  }
  return "a token";
}

// Recursive descent over the lexer. Recursion happens only for AIDs inside :resolvers and is
// bounded by limits.max_depth; nested expressions are skipped iteratively.
class Parser {
 public:
  Parser(std::string_view input, size_t base, const ParseLimits& limits)
      : lexer_(input, base), limits_(limits) {}

  Lexer& lexer() { return lexer_; }

  void expect(Token::Kind kind, const char* what) {
    Token token = lexer_.next();
    if (token.kind != kind)
      lexer_.fail(token.offset, std::string("expected ") + what + ", found " + describe(token));
  }

  AclMessage message() {
    Token open = lexer_.next();
    if (open.kind != Token::kOpen) {
      lexer_.fail(open.offset, "expected '(' to start an ACL message, found " + describe(open));
    }
    Token act = lexer_.next();
    if (act.kind != Token::kAtom)
      lexer_.fail(act.offset, "expected a performative, found " + describe(act));
    auto performative = performative_from_string(act.text);
    if (!performative) {
      lexer_.fail(act.offset,
                  "unknown performative \"" + std::string(act.text.substr(0, 40)) + "\"");
    }
    AclMessage message(*performative);
    for (;;) {
      Token token = lexer_.next();
      if (token.kind == Token::kClose) break;
      if (token.kind == Token::kEnd) lexer_.fail(token.offset, "message not closed: missing ')'");
      if (token.kind != Token::kAtom || token.text.size() < 2 || token.text[0] != ':') {
        lexer_.fail(token.offset,
                    "expected a parameter name such as :content, found " + describe(token));
      }
      parameter(message, token);
    }
    return message;
  }

  void parameter(AclMessage& message, const Token& name_token) {
    std::string_view name = name_token.text.substr(1);
    if (keyword_is(name, "sender")) {
      message.sender = agent_id(1);
    } else if (keyword_is(name, "receiver")) {
      agent_id_set(message.receivers);
    } else if (keyword_is(name, "reply-to")) {
      agent_id_set(message.reply_to);
    } else if (keyword_is(name, "content")) {
      message.content = expression();
    } else if (keyword_is(name, "language")) {
      message.language = expression();
    } else if (keyword_is(name, "encoding")) {
      message.encoding = expression();
    } else if (keyword_is(name, "ontology")) {
      message.ontology = expression();
    } else if (keyword_is(name, "protocol")) {
      message.protocol = expression();
    } else if (keyword_is(name, "conversation-id")) {
      message.conversation_id = expression();
    } else if (keyword_is(name, "reply-with")) {
      message.reply_with = expression();
    } else if (keyword_is(name, "in-reply-to")) {
      message.in_reply_to = expression();
    } else if (keyword_is(name, "reply-by")) {
      Token token = lexer_.next();
      if (token.kind != Token::kAtom && token.kind != Token::kString) {
        lexer_.fail(token.offset, ":reply-by expects a date such as 20261212T123501308, found " +
                                      describe(token));
      }
      auto date = DateTime::parse(token.text);
      if (!date) {
        lexer_.fail(token.offset, ":reply-by \"" + std::string(token.text.substr(0, 40)) +
                                      "\" is not a FIPA date (YYYYMMDDThhmmssmmm)");
      }
      message.reply_by = *date;
    } else if (is_user_defined(name)) {
      std::string value = expression();
      message.user_defined.emplace_back(std::string(name), std::move(value));
    } else {
      lexer_.fail(name_token.offset, "unknown message parameter \"" +
                                         std::string(name_token.text.substr(0, 40)) +
                                         "\" (user-defined ones start with :X-)");
    }
  }

  // An Expression as text: a word or string is its value, a nested expression its source.
  std::string expression() {
    Token token = lexer_.next();
    switch (token.kind) {
      case Token::kAtom:
        if (token.text[0] == ':')
          lexer_.fail(token.offset, "missing value before " + describe(token));
        return std::string(token.text);
      case Token::kString:
      case Token::kByteString:
        return token_value(token);
      case Token::kOpen: {
        size_t begin = token.offset - lexer_.base();
        size_t end = skip_nested(token);
        return std::string(lexer_.input().substr(begin, end - begin));
      }
      default:
        lexer_.fail(token.offset, "expected a value, found " + describe(token));
    }
  }

  // Consumes a balanced expression whose '(' was just read; returns the end offset (relative).
  size_t skip_nested(const Token& open) {
    size_t depth = 1;
    for (;;) {
      Token token = lexer_.next();
      if (token.kind == Token::kOpen) {
        if (++depth > limits_.max_depth) {
          lexer_.fail(token.offset, "expressions nested deeper than " +
                                        std::to_string(limits_.max_depth) + " levels");
        }
      } else if (token.kind == Token::kClose) {
        if (--depth == 0) return token.offset - lexer_.base() + 1;
      } else if (token.kind == Token::kEnd) {
        lexer_.fail(open.offset, "unbalanced parentheses: '(' never closed");
      }
    }
  }

  std::string word_value(const char* what) {
    Token token = lexer_.next();
    if (token.kind == Token::kAtom || token.kind == Token::kString ||
        token.kind == Token::kByteString) {
      if (token.kind == Token::kAtom && token.text[0] == ':') {
        lexer_.fail(token.offset, std::string("missing ") + what + " before " + describe(token));
      }
      return token_value(token);
    }
    lexer_.fail(token.offset, std::string("expected ") + what + ", found " + describe(token));
  }

  void open_keyword(std::string_view keyword) {
    Token open = lexer_.next();
    if (open.kind != Token::kOpen) {
      lexer_.fail(open.offset, "expected '(" + std::string(keyword) + "', found " + describe(open));
    }
    Token word = lexer_.next();
    if (word.kind != Token::kAtom || !keyword_is(word.text, keyword)) {
      lexer_.fail(word.offset,
                  "expected \"" + std::string(keyword) + "\", found " + describe(word));
    }
  }

  AgentId agent_id(size_t depth) {
    Token start = lexer_.peek();
    if (depth > limits_.max_depth) {
      lexer_.fail(start.offset,
                  "agent identifiers nested deeper than " + std::to_string(limits_.max_depth));
    }
    open_keyword("agent-identifier");
    AgentId aid;
    bool has_name = false;
    for (;;) {
      Token token = lexer_.next();
      if (token.kind == Token::kClose) break;
      if (token.kind != Token::kAtom || token.text.size() < 2 || token.text[0] != ':') {
        lexer_.fail(
            token.offset,
            "expected :name, :addresses, :resolvers or :X-… in an agent-identifier, found " +
                describe(token));
      }
      std::string_view name = token.text.substr(1);
      if (keyword_is(name, "name")) {
        aid.name = word_value("an agent name");
        has_name = true;
      } else if (keyword_is(name, "addresses")) {
        open_keyword("sequence");
        while (lexer_.peek().kind != Token::kClose) aid.addresses.push_back(word_value("a URL"));
        lexer_.next();
      } else if (keyword_is(name, "resolvers")) {
        open_keyword("sequence");
        while (lexer_.peek().kind != Token::kClose) aid.resolvers.push_back(agent_id(depth + 1));
        lexer_.next();
      } else if (is_user_defined(name)) {
        std::string value = expression();
        aid.user_defined.emplace_back(std::string(name), std::move(value));
      } else {
        lexer_.fail(token.offset, "unknown agent-identifier slot \"" +
                                      std::string(token.text.substr(0, 40)) + "\"");
      }
    }
    if (!has_name) lexer_.fail(start.offset, "agent-identifier without :name");
    return aid;
  }

  void agent_id_set(std::vector<AgentId>& out) {
    open_keyword("set");
    while (lexer_.peek().kind != Token::kClose) out.push_back(agent_id(1));
    lexer_.next();
  }

 private:
  Lexer lexer_;
  const ParseLimits& limits_;
};

void append_aid_set(std::string& out, const char* name, const std::vector<AgentId>& aids) {
  if (aids.empty()) return;
  out += name;
  out += "(set";
  for (const auto& aid : aids) {
    out += ' ';
    serialize_agent_id(aid, out);
  }
  out += ')';
}

void append_text(std::string& out, const char* name, const std::string& value) {
  if (value.empty()) return;
  out += name;
  append_word_or_string(out, value);
}

}  // namespace

AclMessage parse_message(std::string_view text, const ParseLimits& limits) {
  MessageReader reader(text, limits);
  AclMessage message = reader.next();
  if (!reader.at_end()) {
    throw ParseError(reader.position(), "unexpected text after the end of the message");
  }
  return message;
}

bool MessageReader::at_end() {
  Lexer rest(input_.substr(position_));
  position_ += rest.position();
  return position_ >= input_.size();
}

AclMessage MessageReader::next() {
  at_end();
  Parser parser(input_.substr(position_), position_, limits_);
  parser.lexer().set_limit(limits_.max_message_bytes);
  AclMessage message = parser.message();
  position_ += parser.lexer().position();
  return message;
}

AgentId parse_agent_id(std::string_view text, const ParseLimits& limits) {
  Parser parser(text, 0, limits);
  parser.lexer().set_limit(limits.max_message_bytes);
  AgentId aid = parser.agent_id(1);
  Token rest = parser.lexer().next();
  if (rest.kind != Token::kEnd)
    throw ParseError(rest.offset, "unexpected text after the agent-identifier");
  return aid;
}

void serialize_agent_id(const AgentId& aid, std::string& out) {
  out += "(agent-identifier :name ";
  append_word_or_string(out, aid.name);
  if (!aid.addresses.empty()) {
    out += " :addresses (sequence";
    for (const auto& address : aid.addresses) {
      out += ' ';
      append_word_or_string(out, address);
    }
    out += ')';
  }
  if (!aid.resolvers.empty()) {
    out += " :resolvers (sequence";
    for (const auto& resolver : aid.resolvers) {
      out += ' ';
      serialize_agent_id(resolver, out);
    }
    out += ')';
  }
  for (const auto& [name, value] : aid.user_defined) {
    out += " :";
    out += name;
    out += ' ';
    append_word_or_string(out, value);
  }
  out += ')';
}

std::string serialize_agent_id(const AgentId& aid) {
  std::string out;
  serialize_agent_id(aid, out);
  return out;
}

void serialize_message(const AclMessage& message, std::string& out) {
  out += '(';
  out += to_string(message.performative);
  if (message.sender) {
    out += " :sender ";
    serialize_agent_id(*message.sender, out);
  }
  append_aid_set(out, " :receiver ", message.receivers);
  append_aid_set(out, " :reply-to ", message.reply_to);
  if (!message.content.empty()) {
    out += " :content ";
    append_string(out, message.content);
  }
  append_text(out, " :language ", message.language);
  append_text(out, " :encoding ", message.encoding);
  append_text(out, " :ontology ", message.ontology);
  append_text(out, " :protocol ", message.protocol);
  append_text(out, " :conversation-id ", message.conversation_id);
  append_text(out, " :reply-with ", message.reply_with);
  append_text(out, " :in-reply-to ", message.in_reply_to);
  if (message.reply_by) {
    out += " :reply-by ";
    out += message.reply_by->to_string();
  }
  for (const auto& [name, value] : message.user_defined) {
    out += " :";
    out += name;
    out += ' ';
    append_word_or_string(out, value);
  }
  out += ')';
}

std::string serialize_message(const AclMessage& message) {
  std::string out;
  out.reserve(256 + message.content.size());
  serialize_message(message, out);
  return out;
}

}  // namespace coral::acl
