#include "platform/composite_behaviour.h"

#include "core/error.h"

namespace coral::platform {

Behaviour* CompositeBehaviour::add_child(std::unique_ptr<Behaviour> child) {
  core::require(child != nullptr, "a composite behaviour was given a null child");
  child->parent_ = this;
  child->attach(attached_agent());
  children_.push_back(std::move(child));
  return children_.back().get();
}

bool CompositeBehaviour::step_child(Behaviour& child) {
  child.run_action();
  if (child.done()) {
    child.on_end();
    return true;
  }
  return false;
}

void CompositeBehaviour::restart_all() {
  Behaviour::restart_all();
  for (auto& child : children_) child->restart_all();
}

void CompositeBehaviour::attach(Agent* agent) {
  Behaviour::attach(agent);
  for (auto& child : children_) child->attach(agent);
}

void SequentialBehaviour::action() {
  if (current_ >= children().size()) return;
  Behaviour& child = *children()[current_];
  if (!child.is_runnable()) {
    block();
    return;
  }
  if (step_child(child)) {
    ++current_;
  } else if (!child.is_runnable()) {
    block();
  }
}

void SequentialBehaviour::reset() {
  CompositeBehaviour::reset();
  current_ = 0;
  for (const auto& child : children()) child->reset();
}

Behaviour* ParallelBehaviour::add_sub_behaviour(std::unique_ptr<Behaviour> child) {
  finished_.push_back(false);
  return add_child(std::move(child));
}

void ParallelBehaviour::action() {
  bool any_runnable = false;
  for (size_t i = 0; i < children().size() && !done(); ++i) {
    if (finished_[i]) continue;
    Behaviour& child = *children()[i];
    if (!child.is_runnable()) continue;
    if (step_child(child)) {
      finished_[i] = true;
      ++finished_count_;
    } else if (child.is_runnable()) {
      any_runnable = true;
    }
  }
  if (!done() && !any_runnable) block();
}

bool ParallelBehaviour::done() {
  size_t needed = needed_ == 0 ? children().size() : std::min(needed_, children().size());
  return finished_count_ >= needed;
}

void ParallelBehaviour::reset() {
  CompositeBehaviour::reset();
  finished_.assign(children().size(), false);
  finished_count_ = 0;
  for (const auto& child : children()) child->reset();
}

FsmBehaviour::State& FsmBehaviour::state(const std::string& name) {
  auto it = states_.find(name);
  core::require(it != states_.end(), "FSM has no state \"" + name + "\"");
  return it->second;
}

void FsmBehaviour::register_state(std::string name, std::unique_ptr<Behaviour> behaviour,
                                  bool first, bool final) {
  core::require(!states_.count(name), "FSM state \"" + name + "\" registered twice");
  Behaviour* raw = add_child(std::move(behaviour));
  states_.emplace(name, State{raw, final, {}, {}});
  if (first) first_ = name;
}

void FsmBehaviour::register_transition(const std::string& from, const std::string& to, int event) {
  state(to);
  state(from).transitions[event] = to;
}

void FsmBehaviour::register_default_transition(const std::string& from, const std::string& to) {
  state(to);
  state(from).fallback = to;
}

void FsmBehaviour::action() {
  if (finished_) return;
  if (current_.empty()) {
    core::require(!first_.empty(), "FSM has no first state");
    current_ = first_;
  }
  State& now = state(current_);
  Behaviour& behaviour = *now.behaviour;
  if (!behaviour.is_runnable()) {
    block();
    return;
  }
  run_child(behaviour);
  if (!behaviour.done()) {
    if (!behaviour.is_runnable()) block();
    return;
  }
  last_exit_ = behaviour.on_end();
  if (now.final) {
    finished_ = true;
    return;
  }
  auto it = now.transitions.find(last_exit_);
  const std::string& next = it != now.transitions.end() ? it->second : now.fallback;
  core::require(!next.empty(), "FSM state \"" + current_ + "\" ended with exit code " +
                                   std::to_string(last_exit_) + " and has no transition for it");
  current_ = next;
  state(current_).behaviour->reset();
  restart_child(*state(current_).behaviour);
}

void FsmBehaviour::reset() {
  CompositeBehaviour::reset();
  current_.clear();
  finished_ = false;
  for (const auto& child : children()) child->reset();
}

}  // namespace coral::platform
