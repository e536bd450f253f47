// python/src/verify.cpp — tbeam.verify: the FE steady state (tbeam's own run,
// another code's history file, or its history in memory) against the closed
// form, judged by the gate (verify/verification.hpp), with the reports the
// CLI writes (JSON, JUnit XML, the table).
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "case_object.hpp"
#include "progress.hpp"
#include "tbeam/core/json.hpp"
#include "tbeam/core/output.hpp"
#include "tbeam/interop/history_arrays.hpp"
#include "tbeam/verify/verification.hpp"

namespace tbeam::python {
namespace {

/// What tbeam.verify returns: the case and the run, reported on demand.
struct VerifyResult {
  verify::ResolvedCase rc;
  verify::VerifyRun run;
};

/// The in-memory history's name in messages and reports (its InputErrors
/// name history.<column>).
constexpr const char* kArrays = "history";

VerifyResult run(const Case& c, const std::string& file, const py::object& arrays,
                 const py::object& progress, bool strict) {
  verify::VerifyRequest request;
  request.fe_results = file;
  if (!arrays.is_none()) {
    interop::HistoryArrays a;
    a.x_start = arrays.attr("x_start").cast<double>();
    a.t = optional_vector(arrays.attr("t"), "history.t");
    a.x = optional_vector(arrays.attr("x"), "history.x");
    a.w = optional_vector(arrays.attr("w"), "history.w");
    a.theta = optional_vector(arrays.attr("theta"), "history.theta");
    a.M = optional_vector(arrays.attr("M"), "history.M");
    a.V = optional_vector(arrays.attr("V"), "history.V");
    a.h = arrays.attr("h").cast<double>();
    a.dt = arrays.attr("dt").cast<double>();
    request.fe_history = interop::history_from_arrays(a, kArrays);
    request.fe_results = "arrays";
  }
  PythonProgress sink(progress);
  request.progress = &sink;
  VerifyResult out{c.rc, {}};
  py::gil_scoped_release release;
  // strict: numerical trouble and too little to judge raise (NumericalError,
  // CannotJudge) instead of returning their cannot_judge verdict
  out.run = strict ? verify::run_verify(c.rc, request) : verify::run_verify_reported(c.rc, request);
  return out;
}

/// A str or os.PathLike as the path it names.
std::string fs_path(const py::object& file) {
  return py::module_::import("os").attr("fsdecode")(file).cast<std::string>();
}

std::string verdict(const VerifyResult& r) {
  return compare::to_string(r.run.v.gate.verdict);
}

}  // namespace

void bind_verify(py::module_& m) {
  py::class_<VerifyResult>(m, "VerifyResult", "A verdict of the gate and the figures behind it")
      .def_property_readonly("verdict", &verdict, "'pass', 'fail' or 'cannot_judge'")
      .def_property_readonly(
          "passed",
          [](const VerifyResult& r) { return r.run.v.gate.verdict == compare::Verdict::pass; })
      .def_property_readonly("reason", [](const VerifyResult& r) { return r.run.v.gate.reason; })
      .def_property_readonly("error_kind", [](const VerifyResult& r) { return r.run.error_kind; })
      .def_property_readonly("source", [](const VerifyResult& r) { return r.run.source; })
      .def_property_readonly("warnings", [](const VerifyResult& r) { return r.run.warnings; })
      .def_property_readonly(
          "json", [](const VerifyResult& r) { return to_python(verify::verify_json(r.rc, r.run)); },
          "the JSON of `tbeam verify --json`, as Python objects")
      .def_property_readonly(
          "table", [](const VerifyResult& r) { return verify::verify_table(r.rc, r.run); })
      .def(
          "to_json",
          [](const VerifyResult& r, const py::object& file) {
            const std::string path = fs_path(file);
            check_output_file(path, "path");
            write_json(path, verify::verify_json(r.rc, r.run));
          },
          py::arg("path"), "writes `tbeam verify --json`'s file (temp + rename)")
      .def(
          "to_junit",
          [](const VerifyResult& r, const py::object& file) {
            const std::string path = fs_path(file);
            check_output_file(path, "path");
            write_output(path, [&](std::ostream& o) { o << verify::verify_junit(r.rc, r.run); });
          },
          py::arg("path"), "writes `tbeam verify --junit`'s file (temp + rename)");
  m.def("_verify", &run, py::arg("case"), py::arg("file"), py::arg("arrays"), py::arg("progress"),
        py::arg("strict"));
}

}  // namespace tbeam::python
