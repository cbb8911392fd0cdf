#pragma once
/// \file
/// A table of named choices — learners, DP methods, agent types, camera noises: each name with
/// a description and a value (usually the function that does the work). A command takes the
/// names of its option from the table (`check()` for CLI11, `names_text()` for its help), so a
/// choice is added in one place and an unknown name is an error that lists the valid ones.

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace coral::apps {

template <class Value>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    Value value;
  };

  /// `kind` names an entry in errors ("learner", "agent type"); names are unique.
  Registry(std::string kind, std::vector<Entry> entries)
      : kind_(std::move(kind)), entries_(std::move(entries)) {}

  /// The entry `name`; throws `core::Error` naming the kind, the name and the valid names.
  const Entry& entry(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return e;
    throw core::Error("unknown " + kind_ + " \"" + name + "\"", names_text());
  }
  /// The value of the entry `name` (see `entry`).
  const Value& at(const std::string& name) const { return entry(name).value; }

  const std::vector<Entry>& entries() const { return entries_; }

  std::vector<std::string> names() const {
    std::vector<std::string> names;
    for (const auto& e : entries_) names.push_back(e.name);
    return names;
  }

  /// The names as prose: "a, b or c".
  std::string names_text() const { return join(false); }
  /// The names with their descriptions: "a (what a is), b (…) or c (…)".
  std::string described_text() const { return join(true); }

  /// A CLI11 check that accepts the names only, failing with `entry`'s error.
  CLI::Validator check() const {
    return CLI::Validator(
        [table = *this](std::string& name) -> std::string {
          try {
            table.entry(name);
          } catch (const core::Error& e) {
            return e.what();
          }
          return "";
        },
        "");
  }

 private:
  std::string join(bool described) const {
    std::string text;
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      if (k > 0) text += k + 1 == entries_.size() ? " or " : ", ";
      text += entries_[k].name;
      if (described && !entries_[k].description.empty())
        text += " (" + entries_[k].description + ")";
    }
    return text;
  }

  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace coral::apps
