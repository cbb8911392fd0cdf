#pragma once
/// \file
/// coral's error type: every failure a user can cause (bad file, bad field, bad argument) is
/// reported as a `coral::core::Error` whose message names what was wrong and, where possible,
/// how to fix it.

#include <stdexcept>
#include <string>
#include <utility>

namespace coral::core {

/// An error with a message a user can act on.
class Error : public std::runtime_error {
 public:
  /// `what` names the file, field or input that was wrong; `hint` (optional) says how to fix it.
  explicit Error(const std::string& what, const std::string& hint = "")
      : std::runtime_error(hint.empty() ? what : what + " (" + hint + ")") {}
};

/// Throws `Error(what, hint)` unless `condition` holds.
inline void require(bool condition, const std::string& what, const std::string& hint = "") {
  if (!condition) throw Error(what, hint);
}

/// A configuration's field checks: check(ok, field, rule) throws Error("OWNER: FIELD RULE")
/// unless `ok` ("qmix: buffer must hold at least one minibatch (batch)").
class FieldCheck {
 public:
  explicit FieldCheck(std::string owner) : owner_(std::move(owner)) {}
  void operator()(bool ok, const std::string& field, const std::string& rule) const {
    if (!ok) throw Error(owner_ + ": " + field + " " + rule);
  }

 private:
  std::string owner_;
};

}  // namespace coral::core
