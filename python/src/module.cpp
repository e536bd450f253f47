// python/src/module.cpp — tbeam._tbeam, the compiled half of the package
// `tbeam` (python/tbeam/__init__.py is the API; docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_tbeam, m) {
  m.doc() = "tbeam's C++ library for Python (use the package tbeam, not this module)";
  tbeam::python::bind_errors(m);
  tbeam::python::bind_case(m);
  tbeam::python::bind_closed_form(m);
  tbeam::python::bind_fem(m);
  tbeam::python::bind_verify(m);
}
