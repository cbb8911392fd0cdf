#pragma once
/// \file
/// Reading actions and observations given from Python: numbers and numpy arrays checked for the
/// kind the environment takes, with messages that name what was given and what is expected.

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace coral::python {

/// "an int 7", "a float 0.5", "a str 'up'", "an array of shape (2,) and dtype float64".
std::string describe(const pybind11::handle& value);

/// "(3, 5)".
std::string shape_text(const pybind11::array& array);
std::string shape_text(const std::vector<pybind11::ssize_t>& shape);

/// The integer `value` stands for: a Python int or bool, a numpy integer scalar, or a numpy
/// integer array of one element; std::nullopt for anything else (floats included).
std::optional<long long> integer_of(const pybind11::handle& value);

/// `value` as a numpy array (lists are converted) of an integer dtype; throws TypeError naming
/// `what` and the expected `form` for another dtype or something that is no array.
pybind11::array integer_array(const pybind11::handle& value, const std::string& what,
                              const std::string& form);
/// The same for a real (float or integer, not bool) dtype.
pybind11::array real_array(const pybind11::handle& value, const std::string& what,
                           const std::string& form);

/// The data of `array` as a C-contiguous T array: its own when it already is one (no copy),
/// else converted into `scratch` (which keeps its capacity, so a steady caller allocates once).
template <class T>
const T* contiguous_as(const pybind11::array& array, std::vector<T>& scratch) {
  namespace py = pybind11;
  if (array.dtype().is(py::dtype::of<T>()) && (array.flags() & py::array::c_style)) {
    return static_cast<const T*>(array.data());
  }
  scratch.resize(static_cast<std::size_t>(array.size()));
  using Wide = std::conditional_t<std::is_integral_v<T>, std::int64_t, double>;
  if (array.dtype().is(py::dtype::of<Wide>()) && (array.flags() & py::array::c_style)) {
    // numpy's default integer and float: widened, so converted here without numpy's machinery
    const auto* wide = static_cast<const Wide*>(array.data());
    for (std::size_t k = 0; k < scratch.size(); ++k) scratch[k] = static_cast<T>(wide[k]);
    return scratch.data();
  }
  py::array_t<T> target({static_cast<py::ssize_t>(scratch.size())}, {}, scratch.data(), py::none());
  // numpy's own casting copy (same-kind checked by the callers' dtype tests), into scratch.
  py::module_::import("numpy").attr("copyto")(target, array.attr("reshape")(-1),
                                              py::arg("casting") = "unsafe");
  return scratch.data();
}

}  // namespace coral::python
