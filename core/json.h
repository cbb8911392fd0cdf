#pragma once
/// \file
/// JSON helpers over nlohmann::json: reading and writing files with errors that name the file,
/// and typed field access with errors that name the field.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace coral::core {

using Json = nlohmann::json;

/// Parses the JSON file at `path`; throws `Error` naming the file and the parse position.
Json read_json_file(const std::filesystem::path& path);

/// Writes `value` to `path` (pretty-printed, trailing newline); throws `Error` on I/O failure.
void write_json_file(const std::filesystem::path& path, const Json& value);

/// Writes `text` to `path`; throws `Error` on I/O failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

namespace detail {

template <class T>
struct IsVector : std::false_type {};
template <class U>
struct IsVector<std::vector<U>> : std::true_type {};

// Throws Error naming `where` unless `value` (when a number) is a whole number an I can hold.
template <class I>
void require_whole(const Json& value, const std::string& where) {
  if (!value.is_number()) return;  // the conversion names the wrong type
  using Limits = std::numeric_limits<I>;
  bool fits = false;
  if (value.is_number_unsigned()) {
    fits = value.template get<std::uint64_t>() <= static_cast<std::uint64_t>(Limits::max());
  } else if (value.is_number_integer()) {
    const auto v = value.template get<std::int64_t>();
    fits = (Limits::is_signed || v >= 0) &&
           (!Limits::is_signed || v >= static_cast<std::int64_t>(Limits::min())) &&
           (v < 0 || static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(Limits::max()));
  } else {
    const double v = value.template get<double>();
    fits = std::isfinite(v) && v == std::trunc(v) && v >= static_cast<double>(Limits::min()) &&
           v < 2.0 * static_cast<double>(Limits::max() / 2 + 1);
  }
  if (!fits)
    throw Error(where + " is " + value.dump() + ", not a whole number from " +
                std::to_string(Limits::min()) + " to " + std::to_string(Limits::max()));
}

}  // namespace detail

/// The field `key` of the object `object` as a T; throws `Error` naming `context`.`key` when it
/// is missing or of the wrong type. An integer T, or the elements of a std::vector of integers,
/// take only a whole number they can hold: a number out of range (or with a fraction) is named,
/// never converted (nlohmann's conversion of 6.7e63 to int is undefined behaviour; found by
/// fuzz/policy_file_fuzz, first for a field, then for an array's element).
template <class T>
T get_field(const Json& object, const std::string& key, const std::string& context) {
  if (!object.is_object()) throw Error(context + " is not a JSON object");
  auto it = object.find(key);
  if (it == object.end()) throw Error(context + " has no field \"" + key + "\"");
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    detail::require_whole<T>(*it, context + "." + key);
  } else if constexpr (detail::IsVector<T>::value) {
    using U = typename T::value_type;
    if constexpr (std::is_integral_v<U> && !std::is_same_v<U, bool>) {
      if (it->is_array())
        for (std::size_t i = 0; i < it->size(); ++i)
          detail::require_whole<U>((*it)[i], context + "." + key + "[" + std::to_string(i) + "]");
    }
  }
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(context + "." + key + " has the wrong type: " + e.what());
  }
}

/// Like `get_field`, but returns `fallback` when the field is absent.
template <class T>
T get_field_or(const Json& object, const std::string& key, const std::string& context, T fallback) {
  if (!object.is_object() || !object.contains(key)) return fallback;
  return get_field<T>(object, key, context);
}

}  // namespace coral::core
