#include "python/numpy_support.h"

namespace py = pybind11;

namespace coral::python {

std::string describe(const py::handle& value) {
  if (py::isinstance<py::array>(value)) {
    const auto array = py::reinterpret_borrow<py::array>(value);
    return "an array of shape " + shape_text(array) + " and dtype " +
           py::str(array.dtype()).cast<std::string>();
  }
  const auto type = py::str(value.get_type().attr("__name__")).cast<std::string>();
  const bool vowel = !type.empty() && std::string("aeiou").find(type[0]) != std::string::npos;
  return std::string(vowel ? "an " : "a ") + type + " " + py::repr(value).cast<std::string>();
}

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string out = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    out += (k ? ", " : "") + std::to_string(shape[k]);
  }
  return out + (shape.size() == 1 ? ",)" : ")");
}

std::string shape_text(const py::array& array) {
  return shape_text(std::vector<py::ssize_t>(array.shape(), array.shape() + array.ndim()));
}

std::optional<long long> integer_of(const py::handle& value) {
  if (PyLong_Check(value.ptr())) {
    int overflow = 0;
    const long long number = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow != 0) return overflow > 0 ? LLONG_MAX : LLONG_MIN;
    return number;
  }
  if (py::isinstance<py::array>(value)) {
    const auto array = py::reinterpret_borrow<py::array>(value);
    const char kind = array.dtype().kind();
    if (array.size() != 1 || (kind != 'i' && kind != 'u')) return std::nullopt;
    return integer_of(array.attr("item")());
  }
  if (PyFloat_Check(value.ptr()) || !PyIndex_Check(value.ptr())) return std::nullopt;
  PyObject* index = PyNumber_Index(value.ptr());  // numpy's integer scalars
  if (index == nullptr) {
    PyErr_Clear();
    return std::nullopt;
  }
  const auto number = integer_of(py::handle(index));
  Py_DECREF(index);
  return number;
}

namespace {

py::array as_array(const py::handle& value, const std::string& what, const std::string& form) {
  if (py::isinstance<py::array>(value)) return py::reinterpret_borrow<py::array>(value);
  if (!py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value)) {
    throw py::type_error(what + ": got " + describe(value) + ", expected an " + form);
  }
  return py::module_::import("numpy").attr("asarray")(value);
}

}  // namespace

py::array integer_array(const py::handle& value, const std::string& what, const std::string& form) {
  py::array array = as_array(value, what, form);
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::type_error(what + ": got " + describe(array) + ", expected an " + form +
                         " (discrete actions are integers, one per agent)");
  }
  return array;
}

py::array real_array(const py::handle& value, const std::string& what, const std::string& form) {
  py::array array = as_array(value, what, form);
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(what + ": got " + describe(array) + ", expected an " + form);
  }
  return array;
}

}  // namespace coral::python
