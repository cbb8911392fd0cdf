// Malformed and hostile inputs: every one ends in a ParseError naming a byte offset.

#include <string>

#include <gtest/gtest.h>

#include "acl/sl_expression.h"
#include "acl/string_codec.h"

namespace coral::acl {
namespace {

// Parses `text`, expecting a ParseError at `offset` whose message contains `fragment`.
void expect_error(const std::string& text, size_t offset, const std::string& fragment,
                  const ParseLimits& limits = {}) {
  try {
    parse_message(text, limits);
    FAIL() << "no error for: " << text.substr(0, 80);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), offset) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte offset " + std::to_string(offset)),
              std::string::npos);
  }
}

TEST(Malformed, UnbalancedParentheses) {
  expect_error("(inform :content \"x\"", 20, "missing ')'");
  expect_error("(inform :reply-with (a (b)", 20, "never closed");
  expect_error("(inform))", 8, "after the end");
  expect_error(")", 0, "expected '('");
}

TEST(Malformed, WrongByteCounts) {
  expect_error("(inform :content #10\"abc)", 17, "declares 10 bytes but only 4 follow");
  expect_error("(inform :content #\"abc\")", 17, "expected digits");
  expect_error("(inform :content #3abc)", 19, "expected '\"' after the length");
  expect_error("(inform :content #99999999999999\"x)", 17, "too many digits");
  // A correct count that swallows the closing parenthesis leaves the message open.
  expect_error("(inform :content #4\"abc)", 24, "missing ')'");
}

TEST(Malformed, TruncatedStrings) {
  expect_error("(inform :content \"abc", 17, "unterminated string");
  // `"abc\"` then no other quote: JADE's reading, the string ends at the last quote (content
  // `abc\`, see StringCodec.ReadsWhatJadeWritesAndReadsBack); what follows must still parse.
  expect_error("(inform :content \"abc\\\" x)", 24, "expected a parameter name");
  expect_error("(inform :content", 16, "expected a value");
}

TEST(Malformed, InvalidUtf8) {
  expect_error("(inform :content \"ab\xff\")", 20, "invalid UTF-8");
  expect_error("(inform :language caf\xc3)", 21, "invalid UTF-8");
  expect_error("(inform :content \"\xed\xa0\x80\")", 18, "invalid UTF-8");  // a surrogate
  expect_error("(inform :content \"\xc0\xaf\")", 18, "invalid UTF-8");      // overlong
  // Valid multibyte text is fine.
  EXPECT_EQ(parse_message("(inform :content \"h\xc3\xa9llo \xe2\x9c\x93\")").content,
            "h\xc3\xa9llo \xe2\x9c\x93");
}

TEST(Malformed, BadParametersAndValues) {
  expect_error("(shout)", 1, "unknown performative \"shout\"");
  expect_error("(inform :colour red)", 8, "unknown message parameter \":colour\"");
  expect_error("(inform content)", 8, "expected a parameter name");
  expect_error("(inform :reply-by tomorrow)", 18, "not a FIPA date");
  expect_error("(inform :reply-by 20261312T000000000)", 18, "not a FIPA date");
  expect_error("(inform :sender (set))", 17, "expected \"agent-identifier\"");
  expect_error("(inform :sender (agent-identifier :addresses (sequence a)))", 16, "without :name");
  expect_error("(inform :receiver (agent-identifier :name a))", 19, "expected \"set\"");
  expect_error("(inform :content :language x)", 17, "missing value");
  expect_error("(inform \x01)", 8, "control byte 0x01");
  expect_error("", 0, "expected '('");
}

TEST(Malformed, TenMegabyteContentParsesAndTheSizeLimitIsEnforced) {
  std::string big(10u << 20, 'x');
  std::string text = "(inform :content \"" + big + "\")";
  EXPECT_EQ(parse_message(text).content.size(), big.size());
  std::string byte_text = "(inform :content #" + std::to_string(big.size()) + "\"" + big + ")";
  EXPECT_EQ(parse_message(byte_text).content.size(), big.size());
  ParseLimits small;
  small.max_message_bytes = 1u << 20;
  expect_error(byte_text, 1u << 20, "longer than the limit", small);
  expect_error(text, 1u << 20, "longer than the limit", small);
}

TEST(Malformed, HundredThousandDeepNestingIsAnErrorNotACrash) {
  const size_t depth = 100000;
  std::string text = "(inform :content " + std::string(depth, '(') + std::string(depth, ')') + ")";
  expect_error(text, 17 + 256, "nested deeper than 256");
  std::string sl = std::string(depth, '(') + std::string(depth, ')');
  try {
    parse_sl(sl);
    FAIL() << "deep SL accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.offset(), 256u);
  }
  // Deep resolvers chains are bounded too.
  const std::string link = "(agent-identifier :name a :resolvers (sequence ";
  std::string aid;
  for (int i = 0; i < 300; ++i) aid += link;
  expect_error("(inform :sender " + aid, 16 + 256 * link.size(), "nested deeper than 256");
}

TEST(Malformed, ByteStringSurvivesEveryTruncation) {
  std::string good =
      "(inform :sender (agent-identifier :name a@b) :content #5\"((((( :X-a (b \"c\"))";
  ASSERT_NO_THROW(parse_message(good));
  for (size_t n = 0; n < good.size(); ++n) {
    EXPECT_THROW(parse_message(good.substr(0, n)), ParseError) << n;
  }
}

}  // namespace
}  // namespace coral::acl
