#pragma once
/// \file
/// The FIPA XML envelope of the HTTP MTP (SC00085) as JADE writes it:
/// `<envelope><params index="1"><to>…</to><from>…</from><acl-representation>…
/// <payload-length>…<date>…<intended-receiver>…</params></envelope>`, AIDs as
/// `<agent-identifier><name>…</name><addresses><url>…</url></addresses></agent-identifier>`.
/// The parser is a small, bounded XML reader: it accepts the prolog, comments, attributes and
/// the five predefined entities, and names the byte offset of any fault.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "acl/agent_id.h"

namespace coral::transport::http_mtp {

/// The ACL representation coral sends and accepts.
inline constexpr std::string_view kStringRepresentation = "fipa.acl.rep.string.std";

/// The transport-level envelope of one message.
struct Envelope {
  std::vector<acl::AgentId> to;
  std::optional<acl::AgentId> from;
  std::string comments;
  std::string acl_representation;
  std::optional<size_t> payload_length;
  std::string payload_encoding;
  /// As written (JADE puts 'Z' where SC00070 has 'T').
  std::string date;
  std::vector<acl::AgentId> intended_receivers;

  bool operator==(const Envelope&) const = default;
};

/// The XML text of `envelope` (with the `<?xml version="1.0"?>` prolog, as JADE sends it).
std::string envelope_to_xml(const Envelope& envelope);
/// Parses an envelope; throws core::Error naming the element or byte offset that is wrong.
Envelope parse_envelope(std::string_view xml);

}  // namespace coral::transport::http_mtp
