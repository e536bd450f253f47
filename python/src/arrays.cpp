// python/src/arrays.cpp — NumPy arrays in and out of the bindings.
#include <fmt/format.h>

#include <cmath>

#include "bindings.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::python {

std::vector<double> finite_vector(const RealArray& a, const char* field) {
  if (a.ndim() != 1)
    throw InputError(field, fmt::format("a {}-D array: give a 1-D array of numbers", a.ndim()));
  std::vector<double> v(a.data(), a.data() + a.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InputError(field, fmt::format("entry {} is {}: every value must be finite", i, v[i]));
  return v;
}

std::vector<double> optional_vector(const py::object& a, const char* field) {
  if (a.is_none()) return {};
  return finite_vector(a.cast<RealArray>(), field);
}

py::array_t<double> real_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace tbeam::python
