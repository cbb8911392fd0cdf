#include "acl/performative.h"

namespace coral::acl {
namespace {

constexpr std::array<std::string_view, kPerformativeCount> kNames = {
    "accept-proposal",  "agree",     "cancel",          "cfp",       "confirm",
    "disconfirm",       "failure",   "inform",          "inform-if", "inform-ref",
    "not-understood",   "propagate", "propose",         "proxy",     "query-if",
    "query-ref",        "refuse",    "reject-proposal", "request",   "request-when",
    "request-whenever", "subscribe"};

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool equals_ignore_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != b[i]) return false;
  }
  return true;
}

}  // namespace

const std::array<Performative, kPerformativeCount>& all_performatives() {
  static const auto all = [] {
    std::array<Performative, kPerformativeCount> result{};
    for (int i = 0; i < kPerformativeCount; ++i) result[i] = static_cast<Performative>(i);
    return result;
  }();
  return all;
}

std::string_view to_string(Performative performative) {
  return kNames[static_cast<size_t>(performative)];
}

std::optional<Performative> performative_from_string(std::string_view name) {
  for (int i = 0; i < kPerformativeCount; ++i) {
    if (equals_ignore_case(name, kNames[i])) return static_cast<Performative>(i);
  }
  return std::nullopt;
}

}  // namespace coral::acl
