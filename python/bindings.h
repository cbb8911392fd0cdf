#pragma once
/// \file
/// The parts of the `_coral` extension, one function per submodule (module.cc calls them), and
/// what they share. The Python package `coral` (python/coral/) wraps these in the PettingZoo and
/// Gymnasium APIs; the classes here are its engine and are not meant to be used directly.
///
/// Errors: core::Error becomes `coral.Error` (a ValueError), acl::ParseError
/// `coral.acl.ParseError` (a coral.Error with the byte offset in `.offset`); bad arguments raise
/// TypeError (wrong type or dtype), ValueError (wrong shape or value) or KeyError (an agent
/// name), each naming what was wrong and what was expected.

#include <pybind11/pybind11.h>

namespace coral::python {

void bind_mpe(pybind11::module_& m);
/// `_coral.mpe.Vector` (called by bind_mpe).
void bind_mpe_vector(pybind11::module_& m);
void bind_grid(pybind11::module_& m);
void bind_coverage(pybind11::module_& m);
void bind_policy(pybind11::module_& m);
/// `error`: coral.Error, the base of coral.acl.ParseError.
void bind_acl(pybind11::module_& m, pybind11::handle error);

}  // namespace coral::python
