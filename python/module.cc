/// \file
/// The `coral._coral` extension: coral's environments, policy files and ACL codec for Python
/// (bindings.h). Built by `make build` into build/python/coral/.

#include <pybind11/pybind11.h>

#include "core/error.h"
#include "python/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_coral, m) {
  m.doc() = "coral's C++ core: MPE, gridworld and coverage environments, policies, ACL";
  // The sanitizer this module was built with ("address": ASan+UBSan, "thread": TSan, "": none),
  // from python/CMakeLists.txt; tests that measure resident memory skip under one.
#ifdef CORAL_SANITIZER
  m.attr("sanitizer") = CORAL_SANITIZER;
#else
  m.attr("sanitizer") = "";
#endif
  // The message of every core::Error names the file, field or input that was wrong.
  const auto& error = py::register_exception<coral::core::Error>(m, "Error", PyExc_ValueError);
  auto mpe = m.def_submodule("mpe", "MPE scenarios: one environment and batches");
  coral::python::bind_mpe(mpe);
  auto grid = m.def_submodule("grid", "the thesis' gridworld (SPEC §2)");
  coral::python::bind_grid(grid);
  auto coverage = m.def_submodule("coverage", "the coverage world: the two-agent grid and arena");
  coral::python::bind_coverage(coverage);
  auto policy = m.def_submodule("policy", "policy files from the command line");
  coral::python::bind_policy(policy);
  auto acl = m.def_submodule("acl", "the FIPA ACL string codec (SC00070)");
  coral::python::bind_acl(acl, error);
}
