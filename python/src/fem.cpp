// python/src/fem.cpp — tbeam's own FE run (fem/moving_load.hpp), planned and
// run as `tbeam fem` runs it, the GIL released while it runs.
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "case_object.hpp"
#include "progress.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::python {
namespace {

/// What tbeam.fem returns: the moving-frame steady state on the window and
/// the run's statistics (the `fem` block of `tbeam verify --json`).
struct FemRun {
  std::vector<double> x1;
  std::vector<std::complex<double>> q[4];
  nlohmann::json stats;
  std::vector<std::string> warnings;
};

FemRun run(const Case& c, const py::object& progress) {
  const fem::FemOptions o = verify::fem_options(c.rc.c);
  PythonProgress sink(progress);
  fem::FemResult r;
  {
    py::gil_scoped_release release;
    const fem::FemSetup planned = verify::plan_fem(c.rc, o);
    r = fem::run_moving_load(c.rc.c.model, c.rc.load, o, planned, &sink);
  }
  FemRun out;
  for (const auto& p : r.points) {
    out.x1.push_back(p.x1);
    out.q[0].push_back(p.Phi), out.q[1].push_back(p.Psi), out.q[2].push_back(p.M),
        out.q[3].push_back(p.V);
  }
  out.stats = verify::fem_json(r);
  out.warnings = r.setup.warnings;
  return out;
}

}  // namespace

void bind_fem(py::module_& m) {
  py::class_<FemRun>(m, "FemResult",
                     "tbeam's FE steady state in the moving frame, and the run's statistics")
      .def_property_readonly("x1", [](const FemRun& r) { return real_array(r.x1); })
      .def_property_readonly("Phi", [](const FemRun& r) { return complex_array(r.q[0]); })
      .def_property_readonly("Psi", [](const FemRun& r) { return complex_array(r.q[1]); })
      .def_property_readonly("M", [](const FemRun& r) { return complex_array(r.q[2]); })
      .def_property_readonly("V", [](const FemRun& r) { return complex_array(r.q[3]); })
      .def_property_readonly("stats", [](const FemRun& r) { return to_python(r.stats); })
      .def_property_readonly("warnings", [](const FemRun& r) { return r.warnings; })
      .def("__getitem__", [](const FemRun& r, const std::string& k) -> py::object {
        for (int i = 0; i < 4; ++i)
          if (k == std::array<const char*, 4>{"Phi", "Psi", "M", "V"}[static_cast<std::size_t>(i)])
            return complex_array(r.q[i]);
        if (k == "x1") return real_array(r.x1);
        throw py::key_error(k);
      });
  m.def("_fem", &run, py::arg("case"), py::arg("progress"));
}

}  // namespace tbeam::python
