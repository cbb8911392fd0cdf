#include "python/json_convert.h"

namespace py = pybind11;

namespace coral::python {

py::object to_python(const core::Json& json) {
  switch (json.type()) {
    case core::Json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : json.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    case core::Json::value_t::array: {
      py::list out;
      for (const auto& value : json) out.append(to_python(value));
      return out;
    }
    case core::Json::value_t::string:
      return py::str(json.get_ref<const std::string&>());
    case core::Json::value_t::boolean:
      return py::bool_(json.get<bool>());
    case core::Json::value_t::number_integer:
      return py::int_(json.get<std::int64_t>());
    case core::Json::value_t::number_unsigned:
      return py::int_(json.get<std::uint64_t>());
    case core::Json::value_t::number_float:
      return py::float_(json.get<double>());
    default:
      return py::none();
  }
}

core::Json to_json(py::handle value, const std::string& context) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    core::Json out = core::Json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error(context + ": a key is " + py::repr(key).cast<std::string>() +
                             ", not a str");
      }
      const auto name = key.cast<std::string>();
      out[name] = to_json(item, context + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    core::Json out = core::Json::array();
    std::size_t k = 0;
    for (const auto& item : value) {
      out.push_back(to_json(item, context + "[" + std::to_string(k++) + "]"));
    }
    return out;
  }
  // numpy scalars and other numbers
  if (py::hasattr(value, "__index__")) return value.attr("__index__")().cast<std::int64_t>();
  if (py::hasattr(value, "__float__")) return value.attr("__float__")().cast<double>();
  throw py::type_error(context + " is a " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       "; only dicts, lists, str, numbers, bool and None have a JSON form");
}

core::Json with_options(core::Json defaults, const py::dict& options, const std::string& context) {
  const core::Json given = to_json(options, context);
  for (const auto& [key, value] : given.items()) {
    if (!defaults.contains(key)) {
      std::string known;
      for (const auto& [name, unused] : defaults.items())
        known += (known.empty() ? "" : ", ") + name;
      throw py::type_error(context + " has no option \"" + key + "\"; its options are " + known);
    }
    defaults[key] = value;
  }
  return defaults;
}

}  // namespace coral::python
