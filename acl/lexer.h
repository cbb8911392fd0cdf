#pragma once
/// \file
/// Tokens of the FIPA string representation (SC00070) and the parse error that names the byte
/// offset of the fault. Shared by the ACL codec and the S-expression (fipa-sl) reader.

#include <cstddef>
#include <string>
#include <string_view>

#include "core/error.h"

namespace coral::acl {

/// A malformed input: `offset()` is the byte offset (from 0) where the fault was found.
class ParseError : public core::Error {
 public:
  ParseError(size_t offset, const std::string& what)
      : core::Error("byte offset " + std::to_string(offset) + ": " + what), offset_(offset) {}
  /// Byte offset of the fault in the input.
  size_t offset() const { return offset_; }

 private:
  size_t offset_;
};

/// Limits that keep hostile input from exhausting the stack or memory.
struct ParseLimits {
  /// Deepest nesting of parentheses accepted.
  size_t max_depth = 256;
  /// Largest message accepted, in bytes (the whole message, content included).
  size_t max_message_bytes = 64u << 20;
};

/// One token. For kString, `text` is the raw text between the quotes (`escaped` tells whether
/// it holds a `\"` to undo); for kByteString it is the payload; for kAtom the word itself.
struct Token {
  enum Kind { kEnd, kOpen, kClose, kAtom, kString, kByteString };
  Kind kind = kEnd;
  size_t offset = 0;
  std::string_view text;
  bool escaped = false;
};

/// Splits input into tokens. Words, numbers and dates are all kAtom: the reader decides what an
/// atom must be. Atoms and quoted strings must be valid UTF-8; byte-length strings may hold any
/// bytes, and their length counts bytes, as SC00070 says (JADE counts characters, UTF-16 units:
/// the two agree on ASCII; JADE never writes them itself). A quoted string with no unescaped
/// closing quote before the end of the input ends at its last `\"`, as JADE reads the content it
/// writes when that content ends in a backslash (`"C:\temp\"`). Throws ParseError on a fault.
class Lexer {
 public:
  /// `base_offset` is added to every offset reported (for inputs that are slices).
  explicit Lexer(std::string_view input, size_t base_offset = 0)
      : input_(input), base_(base_offset) {}

  /// The next token (kEnd at the end of the input).
  Token next();
  /// The next token without consuming it.
  Token peek();
  /// Offset (relative to the input) of the next unread byte, after skipping white space.
  size_t position();
  /// Throws ParseError at `offset` (an absolute offset, as in tokens) with `what`.
  [[noreturn]] void fail(size_t offset, const std::string& what) const;
  /// The input as given.
  std::string_view input() const { return input_; }
  /// The base offset given at construction.
  size_t base() const { return base_; }
  /// Fails any token that ends beyond `limit` bytes from the start of the input.
  void set_limit(size_t limit) { limit_ = limit; }

 private:
  void skip_space();
  Token lex_string(size_t start);
  Token lex_byte_string(size_t start);
  void check_utf8(size_t begin, size_t end) const;
  [[noreturn]] void fail_limit() const;

  std::string_view input_;
  size_t base_;
  size_t pos_ = 0;
  size_t limit_ = static_cast<size_t>(-1);
  bool has_peeked_ = false;
  Token peeked_;
};

/// Undoes `\"` escapes (the only escape SC00070 and JADE know) in a quoted string's raw text.
std::string unescape(std::string_view raw);
/// A token's value as text: the atom, the unescaped string, or the byte string's payload.
std::string token_value(const Token& token);
/// True when `text` can be written as an SC00070 Word (no quoting needed).
bool is_word(std::string_view text);
/// Appends `text` as a Word if it is one, else as a quoted string, else (when a quoted string
/// could not hold it: a trailing backslash, a backslash before a quote, invalid UTF-8) as a
/// byte-length string.
void append_word_or_string(std::string& out, std::string_view text);
/// Appends `text` as a quoted or byte-length string (never a bare word).
void append_string(std::string& out, std::string_view text);
/// True when `text` is valid UTF-8.
bool is_valid_utf8(std::string_view text);

}  // namespace coral::acl
