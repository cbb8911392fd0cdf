#pragma once
/// \file
/// A policy file's action rule applied on a gridworld of a given geometry: what `coral grid eval`
/// and the platform run. Linear kinds work on any grid (their features are bearings, which do
/// not depend on the grid's size: the thesis' 30 × 30 → 300 × 300 transfer); "mlp-q" needs the
/// grid its one-hot input was built for; "tabular" needs the same number of states.

#include <memory>
#include <optional>
#include <string>

#include "core/rng.h"
#include "policy/features.h"
#include "policy/policy_file.h"

namespace coral::policy {

class GridPolicy {
 public:
  /// Builds the rule of `document` for `grid`. `epsilon` overrides the file's ε (ε-greedy kinds;
  /// for "tabular" the default is 0, greedy; "softmax-linear" samples its softmax and rejects ε).
  /// Throws `core::Error` naming the file and what does not fit.
  static GridPolicy load(const PolicyDocument& document, const GridGeometry& grid,
                         std::optional<double> epsilon = std::nullopt);
  /// The action in `state` (a draw from `rng` where the rule is stochastic).
  int choose(int state, core::Rng& rng) const { return rule_->choose(state, rng); }
  /// E.g. "linear-q, epsilon-greedy with epsilon 0.3".
  const std::string& description() const { return description_; }

  struct Rule {
    virtual ~Rule() = default;
    virtual int choose(int state, core::Rng& rng) const = 0;
  };

 private:
  std::shared_ptr<const Rule> rule_;
  std::string description_;
};

}  // namespace coral::policy
