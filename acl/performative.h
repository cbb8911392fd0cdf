#pragma once
/// \file
/// The 22 FIPA communicative acts (SC00037) and their names.

#include <array>
#include <optional>
#include <string_view>

namespace coral::acl {

/// A FIPA communicative act. The order is the alphabetical order of SC00037.
enum class Performative : unsigned char {
  kAcceptProposal,
  kAgree,
  kCancel,
  kCfp,
  kConfirm,
  kDisconfirm,
  kFailure,
  kInform,
  kInformIf,
  kInformRef,
  kNotUnderstood,
  kPropagate,
  kPropose,
  kProxy,
  kQueryIf,
  kQueryRef,
  kRefuse,
  kRejectProposal,
  kRequest,
  kRequestWhen,
  kRequestWhenever,
  kSubscribe,
};

/// Number of communicative acts.
inline constexpr int kPerformativeCount = 22;

/// Every performative, in enum order.
const std::array<Performative, kPerformativeCount>& all_performatives();

/// The lower-case FIPA name, e.g. "not-understood".
std::string_view to_string(Performative performative);

/// Looks a name up case-insensitively (JADE writes "INFORM"); nullopt when it is not one of
/// the 22 acts.
std::optional<Performative> performative_from_string(std::string_view name);

}  // namespace coral::acl
