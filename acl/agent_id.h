#pragma once
/// \file
/// FIPA agent identifier (SC00023 §6.1): a globally unique name `local@platform`, transport
/// addresses, resolvers (name services) and user-defined `X-` slots.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coral::acl {

/// An agent identifier. Two AIDs denote the same agent when their names are equal.
struct AgentId {
  /// Globally unique name, e.g. "ping0@TestPlatform".
  std::string name;
  /// Transport addresses (URLs), most preferred first.
  std::vector<std::string> addresses;
  /// Name-resolution services, themselves AIDs.
  std::vector<AgentId> resolvers;
  /// User-defined slots; each name starts with "X-" (kept as written), each value is text.
  std::vector<std::pair<std::string, std::string>> user_defined;

  AgentId() = default;
  /// An AID with a name and optional addresses.
  explicit AgentId(std::string agent_name, std::vector<std::string> agent_addresses = {})
      : name(std::move(agent_name)), addresses(std::move(agent_addresses)) {}

  /// The part of the name before the last '@' (the whole name if there is none).
  std::string_view local_name() const;
  /// The part after the last '@' (empty if there is none).
  std::string_view platform() const;

  /// Full structural equality (name, addresses, resolvers, user slots).
  bool operator==(const AgentId& other) const = default;
  /// Equality by name only: the FIPA notion of "the same agent".
  bool same_agent(const AgentId& other) const { return name == other.name; }
};

}  // namespace coral::acl
