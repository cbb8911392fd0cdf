#pragma once
/// \file
/// Behaviours made of behaviours: sequential, parallel and finite-state-machine, as JADE's
/// SequentialBehaviour, ParallelBehaviour and FSMBehaviour. A composite blocks while the
/// children it would run are blocked, and wakes when any of them is restarted.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platform/behaviour.h"

namespace coral::platform {

/// Common base: owns the children.
class CompositeBehaviour : public Behaviour {
 public:
  /// The children, in the order they were added.
  const std::vector<std::unique_ptr<Behaviour>>& children() const { return children_; }

 protected:
  /// Adds a child (owned by this composite); returns it.
  Behaviour* add_child(std::unique_ptr<Behaviour> child);
  // Runs one child's action (and on_start first); true when that child is now done.
  bool step_child(Behaviour& child);
  // Runs one child's action without ending it.
  static void run_child(Behaviour& child) { child.run_action(); }
  // Makes a child and its descendants runnable.
  static void restart_child(Behaviour& child) { child.restart_all(); }

 private:
  void restart_all() override;
  void attach(Agent* agent) override;
  std::vector<std::unique_ptr<Behaviour>> children_;
};

/// Runs its children one after another; done when the last is done.
class SequentialBehaviour : public CompositeBehaviour {
 public:
  /// Appends a child.
  Behaviour* add_sub_behaviour(std::unique_ptr<Behaviour> child) {
    return add_child(std::move(child));
  }
  void action() override;
  bool done() override { return current_ >= children().size(); }
  void reset() override;

 private:
  size_t current_ = 0;
};

/// Runs its children side by side; done when all, any, or N of them are done.
class ParallelBehaviour : public CompositeBehaviour {
 public:
  /// When the parallel behaviour ends.
  enum class Termination { kWhenAll, kWhenAny };
  explicit ParallelBehaviour(Termination when = Termination::kWhenAll)
      : needed_(when == Termination::kWhenAny ? 1 : 0) {}
  /// Ends once `count` children are done.
  explicit ParallelBehaviour(size_t count) : needed_(count) {}
  /// Adds a child.
  Behaviour* add_sub_behaviour(std::unique_ptr<Behaviour> child);
  void action() override;
  bool done() override;
  void reset() override;

 private:
  size_t needed_;  // 0 = all
  std::vector<bool> finished_;
  size_t finished_count_ = 0;
};

/// A finite state machine whose states are behaviours; the exit code (on_end()) of a state
/// chooses the transition. It ends after a final state ends; its on_end() is that state's code.
class FsmBehaviour : public CompositeBehaviour {
 public:
  /// Adds a state; the first one registered with `first` is where the machine starts.
  void register_state(std::string name, std::unique_ptr<Behaviour> state, bool first = false,
                      bool final = false);
  /// Shorthands for the first and final states.
  void register_first_state(std::string name, std::unique_ptr<Behaviour> state) {
    register_state(std::move(name), std::move(state), true, false);
  }
  void register_last_state(std::string name, std::unique_ptr<Behaviour> state) {
    register_state(std::move(name), std::move(state), false, true);
  }
  /// From `from`, an exit code `event` leads to `to`.
  void register_transition(const std::string& from, const std::string& to, int event);
  /// From `from`, any exit code without its own transition leads to `to`.
  void register_default_transition(const std::string& from, const std::string& to);
  /// The state now running (empty before the start).
  const std::string& current_state() const { return current_; }

  void action() override;
  bool done() override { return finished_; }
  int on_end() override { return last_exit_; }
  void reset() override;

 private:
  struct State {
    Behaviour* behaviour;
    bool final;
    std::map<int, std::string> transitions;
    std::string fallback;
  };
  State& state(const std::string& name);
  std::map<std::string, State> states_;
  std::string first_, current_;
  bool finished_ = false;
  int last_exit_ = 0;
};

}  // namespace coral::platform
