#pragma once
/// \file
/// A finite MDP given by its dynamics p(s', r | s, a) (Sutton & Barto §3.2), for dynamic
/// programming. Each (s, a) has a short list of outcomes whose probabilities sum to 1.

#include <span>

namespace coral::rl {

/// One outcome of taking action a in state s.
struct Transition {
  double probability;
  int next_state;
  double reward;
  bool terminal;  ///< whether next_state is terminal (its value is 0 by definition)
};

/// The dynamics of a finite MDP.
class TabularModel {
 public:
  virtual ~TabularModel() = default;
  virtual int num_states() const = 0;
  virtual int num_actions() const = 0;
  /// Whether s is terminal: no action is taken there and its value is 0.
  virtual bool is_terminal(int state) const = 0;
  /// The outcomes of action `action` in the non-terminal state `state`.
  virtual std::span<const Transition> transitions(int state, int action) const = 0;
};

}  // namespace coral::rl
