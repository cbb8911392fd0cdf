#include "acl/lexer.h"

namespace coral::acl {
namespace {

bool is_space(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_delimiter(unsigned char c) { return c <= 0x20 || c == '(' || c == ')'; }

// Length of the valid UTF-8 sequence at text[i], or 0 if it is not valid.
size_t utf8_sequence(std::string_view text, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char c = byte(i);
  if (c < 0x80) return 1;
  size_t length;
  unsigned min_value;
  unsigned value;
  if ((c & 0xE0) == 0xC0) {
    length = 2, min_value = 0x80, value = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    length = 3, min_value = 0x800, value = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    length = 4, min_value = 0x10000, value = c & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  if (value < min_value || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
  return length;
}

}  // namespace

bool is_valid_utf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    size_t n = utf8_sequence(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

void Lexer::fail(size_t offset, const std::string& what) const { throw ParseError(offset, what); }

void Lexer::fail_limit() const {
  fail(base_ + limit_, "message longer than the limit of " + std::to_string(limit_) + " bytes");
}

void Lexer::check_utf8(size_t begin, size_t end) const {
  std::string_view text = input_.substr(0, end);
  for (size_t i = begin; i < end;) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      ++i;
      continue;
    }
    size_t n = utf8_sequence(text, i);
    if (n == 0) fail(base_ + i, "invalid UTF-8 byte sequence");
    i += n;
  }
}

void Lexer::skip_space() {
  while (pos_ < input_.size() && is_space(static_cast<unsigned char>(input_[pos_]))) ++pos_;
}

size_t Lexer::position() {
  if (has_peeked_) return peeked_.offset - base_;
  skip_space();
  return pos_;
}

Token Lexer::peek() {
  if (!has_peeked_) {
    peeked_ = next();
    has_peeked_ = true;
  }
  return peeked_;
}

Token Lexer::next() {
  if (has_peeked_) {
    has_peeked_ = false;
    return peeked_;
  }
  skip_space();
  Token token;
  token.offset = base_ + pos_;
  if (pos_ >= input_.size()) return token;
  unsigned char c = static_cast<unsigned char>(input_[pos_]);
  if (c == '(') {
    ++pos_;
    token.kind = Token::kOpen;
  } else if (c == ')') {
    ++pos_;
    token.kind = Token::kClose;
  } else if (c == '"') {
    token = lex_string(pos_);
  } else if (c == '#') {
    token = lex_byte_string(pos_);
  } else if (c < 0x20 || c == 0x7F) {
    fail(token.offset, "unexpected control byte 0x" + std::string(1, "0123456789abcdef"[c >> 4]) +
                           std::string(1, "0123456789abcdef"[c & 15]));
  } else {
    size_t start = pos_;
    bool ascii = true;
    while (pos_ < input_.size() && !is_delimiter(static_cast<unsigned char>(input_[pos_]))) {
      ascii &= static_cast<unsigned char>(input_[pos_]) < 0x80;
      ++pos_;
    }
    if (!ascii) check_utf8(start, pos_);
    token.kind = Token::kAtom;
    token.text = input_.substr(start, pos_ - start);
  }
  if (pos_ > limit_) fail_limit();
  return token;
}

Token Lexer::lex_string(size_t start) {
  Token token;
  token.kind = Token::kString;
  token.offset = base_ + start;
  size_t i = start + 1;
  bool ascii = true;
  // The last `\"` seen, and whether an escape came before it: where the string ends when no
  // unescaped quote follows (JADE writes content ending in a backslash as `"…\"` and reads it
  // back so, its lexer taking the longest string that ends in a quote).
  size_t last_escaped_quote = 0;
  bool escaped_before_last = false;
  for (;;) {
    if (i >= input_.size()) {
      if (last_escaped_quote == 0) fail(base_ + start, "unterminated string (no closing quote)");
      i = last_escaped_quote;
      token.escaped = escaped_before_last;
      ascii = false;  // Re-checked below over the shortened range.
      break;
    }
    char c = input_[i];
    if (c == '"') break;
    if (c == '\\' && i + 1 < input_.size() && input_[i + 1] == '"') {
      escaped_before_last = token.escaped;
      last_escaped_quote = i + 1;
      token.escaped = true;
      i += 2;
      continue;
    }
    ascii &= static_cast<unsigned char>(c) < 0x80;
    ++i;
  }
  if (!ascii) check_utf8(start + 1, i);
  token.text = input_.substr(start + 1, i - start - 1);
  pos_ = i + 1;
  return token;
}

Token Lexer::lex_byte_string(size_t start) {
  Token token;
  token.kind = Token::kByteString;
  token.offset = base_ + start;
  size_t i = start + 1;
  size_t length = 0;
  size_t digits = 0;
  while (i < input_.size() && input_[i] >= '0' && input_[i] <= '9') {
    if (++digits > 12) fail(base_ + start, "byte-length string: length has too many digits");
    length = length * 10 + static_cast<size_t>(input_[i] - '0');
    ++i;
  }
  if (digits == 0) fail(base_ + start, "byte-length string: expected digits after '#'");
  if (i >= input_.size() || input_[i] != '"') {
    fail(base_ + i, "byte-length string: expected '\"' after the length");
  }
  ++i;
  if (i + length > limit_ && length <= input_.size() - i) fail_limit();
  if (length > input_.size() - i) {
    fail(base_ + start, "byte-length string: declares " + std::to_string(length) +
                            " bytes but only " + std::to_string(input_.size() - i) + " follow");
  }
  token.text = input_.substr(i, length);
  pos_ = i + length;
  return token;
}

std::string unescape(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '\\' && i + 1 < raw.size() && raw[i + 1] == '"') {
      out.push_back('"');
      ++i;
    } else {
      out.push_back(raw[i]);
    }
  }
  return out;
}

std::string token_value(const Token& token) {
  if (token.kind == Token::kString && token.escaped) return unescape(token.text);
  return std::string(token.text);
}

bool is_word(std::string_view text) {
  if (text.empty()) return false;
  unsigned char first = static_cast<unsigned char>(text[0]);
  if (first == '#' || (first >= '0' && first <= '9') || first == '-' || first == '@' ||
      first == ';' || first == '"' || first == '+' || first == ':') {
    return false;
  }
  for (unsigned char c : text) {
    if (c <= 0x20 || c == '(' || c == ')' || c == '"' || c >= 0x7F) return false;
  }
  return true;
}

void append_string(std::string& out, std::string_view text) {
  // Only \" is an escape, so a backslash that ends the text or precedes a quote cannot be
  // written inside quotes; neither can bytes that are not UTF-8. Those go byte-length encoded.
  bool quotable = true;
  bool ascii = true;
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    ascii &= c < 0x80;
    if (c == '\\' && (i + 1 == text.size() || text[i + 1] == '"')) {
      quotable = false;
      break;
    }
  }
  if (quotable && !ascii) quotable = is_valid_utf8(text);
  if (!quotable) {
    out += '#';
    out += std::to_string(text.size());
    out += '"';
    out.append(text);
    return;
  }
  out.push_back('"');
  for (char c : text) {
    if (c == '"') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
}

void append_word_or_string(std::string& out, std::string_view text) {
  if (is_word(text)) {
    out.append(text);
  } else {
    append_string(out, text);
  }
}

}  // namespace coral::acl
