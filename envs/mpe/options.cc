#include "envs/mpe/options.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace coral::envs::mpe {

Options::Options(const core::Json& values, std::string scenario, std::string where)
    : values_(values.is_null() ? core::Json::object() : values),
      scenario_(std::move(scenario)),
      where_(std::move(where)) {
  if (!values_.is_object())
    throw core::Error(scenario_ + ": options must be an object of name: value",
                      "e.g. {\"N\": 3, \"local_ratio\": 0.5}");
}

const core::Json* Options::find(const std::string& key) {
  read_.push_back(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &*it;
}

void Options::wrong(const std::string& key, const std::string& want) const {
  throw core::Error(scenario_ + ": option " + key +
                    (where_.empty() ? std::string() : " (" + where_ + key + ")") + " is " +
                    values_.at(key).dump() + ", not " + want);
}

int Options::integer(const std::string& key, int fallback, int min, int max) {
  const core::Json* v = find(key);
  if (v == nullptr) return fallback;
  const std::string want = "an integer " + std::to_string(min) + ".." + std::to_string(max);
  if (!v->is_number_integer()) wrong(key, want);
  const auto n = v->get<long long>();
  if (n < min || n > max) wrong(key, want);
  return static_cast<int>(n);
}

double Options::real(const std::string& key, double fallback, double min, double max) {
  const core::Json* v = find(key);
  if (v == nullptr) return fallback;
  const std::string want =
      "a number in [" + core::Json(min).dump() + ", " + core::Json(max).dump() + "]";
  if (!v->is_number()) wrong(key, want);
  const double x = v->get<double>();
  if (!(x >= min && x <= max)) wrong(key, want);
  return x;
}

bool Options::flag(const std::string& key, bool fallback) {
  const core::Json* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_boolean()) wrong(key, "true or false");
  return v->get<bool>();
}

std::optional<int> Options::optional_integer(const std::string& key, int min, int max) {
  const core::Json* v = find(key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  read_.pop_back();
  return integer(key, 0, min, max);
}

Options::Common Options::common() {
  Common c;
  c.max_cycles = integer("max_cycles", 25, 1, 1'000'000);
  c.continuous_actions = flag("continuous_actions", false);
  c.dynamic_rescaling = flag("dynamic_rescaling", false);
  c.benchmark_data = flag("benchmark_data", false);
  return c;
}

void Options::finish() const {
  for (const auto& [key, value] : values_.items()) {
    if (std::find(read_.begin(), read_.end(), key) != read_.end()) continue;
    std::vector<std::string> names = read_;
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::string accepted;
    for (const auto& n : names) accepted += (accepted.empty() ? "" : ", ") + n;
    throw core::Error(scenario_ + " has no option " + key +
                          (where_.empty() ? std::string() : " (" + where_ + key + ")"),
                      "its options: " + accepted);
  }
}

std::pair<std::string, core::Json> parse_option(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw core::Error("option \"" + text + "\" is not key=value", "e.g. --option N=5");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  if (value == "true" || value == "True") return {key, true};
  if (value == "false" || value == "False") return {key, false};
  if (value == "null" || value == "None") return {key, nullptr};
  char* end = nullptr;
  const long long n = std::strtoll(value.c_str(), &end, 10);
  if (!value.empty() && *end == '\0') return {key, n};
  const double x = std::strtod(value.c_str(), &end);
  if (!value.empty() && *end == '\0' && std::isfinite(x)) return {key, x};
  return {key, value};
}

}  // namespace coral::envs::mpe
