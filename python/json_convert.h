#pragma once
/// \file
/// JSON (nlohmann, what coral's files and configurations are made of) to Python objects and
/// back: objects ↔ dicts, arrays ↔ lists, strings, numbers, booleans and null ↔ None.

#include <string>

#include <pybind11/pybind11.h>

#include "core/json.h"

namespace coral::python {

/// The Python value of `json` (dicts with the keys in the JSON object's order: sorted).
pybind11::object to_python(const core::Json& json);

/// The JSON of a Python value made of dicts with str keys, lists or tuples, str, int, float,
/// bool and None; throws TypeError naming `context` and the key path of anything else.
core::Json to_json(pybind11::handle value, const std::string& context);

/// `defaults` updated with the fields of `options` (a dict of a configuration's JSON fields);
/// throws TypeError naming `context` and the field that `defaults` does not have, listing those
/// it has (a misspelt option is an error, not ignored).
core::Json with_options(core::Json defaults, const pybind11::dict& options,
                        const std::string& context);

}  // namespace coral::python
