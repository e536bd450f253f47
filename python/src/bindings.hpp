// python/src/bindings.hpp — the module tbeam._tbeam, one file per room of the
// library it binds (docs/python.md). The bindings translate and release the
// GIL; they hold no numerics (those are the C++ library's, as the CLI calls it).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <complex>
#include <nlohmann/json.hpp>
#include <vector>

namespace tbeam::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_case(py::module_& m);
void bind_closed_form(py::module_& m);
void bind_fem(py::module_& m);
void bind_verify(py::module_& m);

// arrays.cpp: NumPy in and out.
using RealArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// A 1-D array of finite numbers (InputError naming `field` otherwise).
std::vector<double> finite_vector(const RealArray& a, const char* field);
/// The same, an empty vector for None.
std::vector<double> optional_vector(const py::object& a, const char* field);
py::array_t<double> real_array(const std::vector<double>& v);
py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v);
/// nlohmann JSON as Python objects (dict, list, float, …), by the json module.
py::object to_python(const nlohmann::json& j);

}  // namespace tbeam::python
