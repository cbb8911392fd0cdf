#pragma once
/// \file
/// JSON helpers over nlohmann::json: reading and writing files with errors that name the file,
/// and typed field access with errors that name the field.

#include <filesystem>
#include <string>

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

/// The field `key` of the object `object` as a T; throws `Error` naming `context`.`key` when it
/// is missing or of the wrong type.
template <class T>
T get_field(const Json& object, const std::string& key, const std::string& context) {
  if (!object.is_object()) throw Error(context + " is not a JSON object");
  auto it = object.find(key);
  if (it == object.end()) throw Error(context + " has no field \"" + key + "\"");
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
