#pragma once
/// \file
/// The FIPA ACL string representation (SC00070, `fipa.acl.rep.string.std`): parsing with
/// JADE's quirks (performatives in any case, `Z` or `T` in dates) and canonical serialization
/// (lower-case performative, parameters in a fixed order, words bare, other text quoted or
/// byte-length encoded). The parser is recursive descent with a depth limit, so hostile
/// nesting ends in a ParseError, never a stack overflow.

#include <string>
#include <string_view>
#include <vector>

#include "acl/acl_message.h"
#include "acl/lexer.h"

namespace coral::acl {

/// Parses exactly one message (white space around it allowed); throws ParseError naming the
/// byte offset of the fault.
AclMessage parse_message(std::string_view text, const ParseLimits& limits = {});

/// Reads messages one after another from a buffer.
class MessageReader {
 public:
  explicit MessageReader(std::string_view input, ParseLimits limits = {})
      : input_(input), limits_(limits) {}
  /// True when only white space remains.
  bool at_end();
  /// The next message; throws ParseError (offsets are from the start of the whole input).
  AclMessage next();
  /// Offset of the first byte not yet consumed.
  size_t position() const { return position_; }

 private:
  std::string_view input_;
  ParseLimits limits_;
  size_t position_ = 0;
};

/// Appends the canonical string form of `message` to `out`.
void serialize_message(const AclMessage& message, std::string& out);
/// The canonical string form of `message`.
std::string serialize_message(const AclMessage& message);
/// The canonical string form of an AID, `(agent-identifier :name … )`.
std::string serialize_agent_id(const AgentId& aid);
/// Appends an AID in canonical form.
void serialize_agent_id(const AgentId& aid, std::string& out);
/// Parses one AID `(agent-identifier …)`; throws ParseError.
AgentId parse_agent_id(std::string_view text, const ParseLimits& limits = {});

}  // namespace coral::acl
