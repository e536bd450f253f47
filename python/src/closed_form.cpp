// python/src/closed_form.cpp — the closed form's outputs as arrays: the
// response (eq 26, or the independent wavenumber integral), K(v) (eqs 21–23),
// the undamped critical velocities and resonant frequencies (eq 28); the same
// library calls as `tbeam response`, `stiffness`, `critical`, `resonance`
// (verify/closed_form.hpp), so the numbers are the CLI's to the bit.
#include "tbeam/verify/closed_form.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "case_object.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/options.hpp"

namespace tbeam::python {
namespace {

template <class E, std::size_t N>
E choice(const Choice<E> (&choices)[N], const std::string& name, const char* field) {
  if (const auto c = find_choice(choices, name)) return *c;
  throw InputError(field,
                   fmt::format("'{}' is not one of {}", name, quoted_list(choice_names(choices))));
}

py::dict response(const Case& c, const RealArray& x1, const std::string& method) {
  const auto x = finite_vector(x1, "x1");
  const auto how = choice(verify::kResponseMethods, method, "method");
  std::vector<analytic::ResponsePoint> points;
  {
    py::gil_scoped_release release;
    points = verify::response(c.rc, x, how);
  }
  std::vector<std::complex<double>> q[4];
  for (const auto& p : points) {
    q[0].push_back(p.Phi), q[1].push_back(p.Psi), q[2].push_back(p.M), q[3].push_back(p.V);
  }
  py::dict out;
  out["x1"] = real_array(x);
  out["Phi"] = complex_array(q[0]);
  out["Psi"] = complex_array(q[1]);
  out["M"] = complex_array(q[2]);
  out["V"] = complex_array(q[3]);
  return out;
}

/// K(v) as (speeds kept, K as (n, 2, 2), det, the rows skipped and why).
py::tuple stiffness(const Case& c, const RealArray& v, const std::string& part) {
  const auto vs = finite_vector(v, "v");
  const auto which = choice(verify::kStiffnessParts, part, "part");
  std::vector<std::string> skipped;
  const auto k = verify::stiffness_table(
      c.rc, vs, which, [&](const std::string& why) { skipped.push_back(why); }, "v");
  const auto n = static_cast<py::ssize_t>(k.table.rows());
  py::array_t<double> speeds(n);
  py::array_t<std::complex<double>> K({n, py::ssize_t{2}, py::ssize_t{2}});
  py::array_t<std::complex<double>> det(n);
  auto s = speeds.mutable_unchecked<1>();
  auto kk = K.mutable_unchecked<3>();
  auto d = det.mutable_unchecked<1>();
  for (py::ssize_t r = 0; r < n; ++r) {
    const auto row = static_cast<std::size_t>(r);
    s(r) = k.table.at(row, 0);
    for (int e = 0; e < 4; ++e)
      kk(r, e / 2, e % 2) = {k.table.at(row, 1 + 2 * e), k.table.at(row, 2 + 2 * e)};
    d(r) = {k.table.at(row, 9), k.table.at(row, 10)};
  }
  return py::make_tuple(speeds, K, det, skipped);
}

}  // namespace

void bind_closed_form(py::module_& m) {
  m.def("_response", &response, py::arg("case"), py::arg("x1"), py::arg("method"));
  m.def("_stiffness", &stiffness, py::arg("case"), py::arg("v"), py::arg("part"));
  m.def(
      "_critical_velocities",
      [](const Case& c, double omega) {
        return real_array(verify::critical_velocities(c.rc, omega, "omega"));
      },
      py::arg("case"), py::arg("omega"));
  m.def(
      "_resonant_frequencies",
      [](const Case& c, double v, double omega_max) {
        return real_array(verify::resonant_frequencies(c.rc, v, omega_max, "v", "omega_max"));
      },
      py::arg("case"), py::arg("v"), py::arg("omega_max"));
}

}  // namespace tbeam::python
