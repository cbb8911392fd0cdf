#pragma once
/// \file
/// A generic S-expression of the FIPA string syntax, as used by fipa-sl contents
/// (`((action (agent-identifier :name df@p) (search … )))`). The reader is iterative and
/// limits nesting, so any input ends in a value or a ParseError.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "acl/agent_id.h"
#include "acl/lexer.h"

namespace coral::acl {

/// One S-expression: a word (symbols, numbers, dates, `:slot` names), a string, or a list.
struct SlExpression {
  enum Kind { kWord, kString, kList };
  Kind kind = kList;
  /// The word or the (unescaped) string; empty for a list.
  std::string text;
  /// The elements of a list.
  std::vector<SlExpression> items;

  /// A word.
  static SlExpression word(std::string text);
  /// A string (written quoted).
  static SlExpression string(std::string text);
  /// A list of the given elements.
  static SlExpression list(std::vector<SlExpression> items);
  /// A list of the given elements.
  static SlExpression list(std::initializer_list<SlExpression> items);

  bool is_list() const { return kind == kList; }
  bool is_atom() const { return kind != kList; }
  /// For a list whose first element is a word, that word lower-cased; else empty.
  std::string head() const;
  /// For a frame `(name :slot value …)`, the value of `:slot` (case-insensitive), or nullptr.
  const SlExpression* slot(std::string_view name) const;
  /// Appends ` :name value` to a frame.
  void add_slot(std::string_view name, SlExpression value);
  /// The canonical text (words bare, strings quoted or byte-length encoded).
  std::string to_string() const;
  /// Appends the canonical text to `out`.
  void append_to(std::string& out) const;

  bool operator==(const SlExpression& other) const = default;
};

/// Parses exactly one expression; throws ParseError (offsets from the start of `text`).
SlExpression parse_sl(std::string_view text, const ParseLimits& limits = {});
/// Parses a whole content: a sequence of expressions, e.g. `((action …))` has one.
std::vector<SlExpression> parse_sl_sequence(std::string_view text, const ParseLimits& limits = {});

/// An AID as the SL term `(agent-identifier :name … :addresses (sequence …))`.
SlExpression agent_id_to_sl(const AgentId& aid);
/// The AID that the term `(agent-identifier …)` denotes; throws core::Error if it is not one.
AgentId agent_id_from_sl(const SlExpression& term);

}  // namespace coral::acl
