// python/src/case.cpp — tbeam.Case: a case read and resolved by the library
// exactly as the CLI reads it (verify/resolved_case.hpp): every key declared
// once, the same validation, the same messages.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "case_object.hpp"
#include "tbeam/core/formulation.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/verify/case_keys.hpp"

namespace tbeam::python {
namespace {

/// The overrides' origin in messages ("unknown key in set; …").
constexpr const char* kSetOrigin = "set";
constexpr const char* kDictOrigin = "the dict";

Case load(const std::string& path, const std::vector<std::string>& assignments) {
  return Case{verify::resolve_layers(path, {{kSetOrigin, assignments}})};
}

Case from_assignments(const std::vector<std::string>& assignments) {
  return Case{verify::resolve_text_layers("", {{kDictOrigin, assignments}}, "<dict>")};
}

/// The beam and foundation as used (tbeam::Model's fields, SI).
py::dict model(const Case& c) {
  const Model& d = c.rc.c.model;
  py::dict out;
  for (const auto& [key, value] : {std::pair{"E", d.E},
                                   {"G", d.G},
                                   {"A", d.A},
                                   {"I", d.I},
                                   {"kappa", d.kappa},
                                   {"m", d.m},
                                   {"J", d.J},
                                   {"N", d.N},
                                   {"ks", d.ks},
                                   {"cd", d.cd}})
    out[key] = value;
  return out;
}

/// The load as used, omega_ratio resolved.
py::dict load_of(const Case& c) {
  const MovingLoad& l = c.rc.load;
  py::dict out;
  out["F0"] = l.F0;
  out["M0"] = l.M0;
  out["v"] = l.v;
  out["omega"] = l.omega;
  return out;
}

/// The load periods the gate fits on another code's history, as verify resolves them.
int periods(const Case& c) {
  return verify::external_periods(verify::external_options(c.rc.c), verify::fem_options(c.rc.c));
}

/// The loads of a train as used (phases resolved; empty: the single load).
py::list train_of(const Case& c) {
  py::list out;
  for (const auto& l : c.rc.train.loads) {
    py::dict d;
    d["offset"] = l.offset;
    d["scale"] = l.scale;
    d["phase"] = l.phase;
    out.append(d);
  }
  return out;
}

py::tuple window(const Case& c) {
  const fem::FemOptions o = verify::fem_options(c.rc.c);
  return py::make_tuple(o.x1_min, o.x1_max);
}

std::string repr(const Case& c) {
  const auto& rc = c.rc;
  return "<tbeam.Case '" + rc.c.name + "' v=" + std::to_string(rc.load.v) +
         " m/s omega=" + std::to_string(rc.load.omega) + " rad/s>";
}

}  // namespace

void bind_case(py::module_& m) {
  py::class_<Case>(m, "Case", "A case, resolved (load.omega_ratio → omega) and validated")
      .def_property_readonly("name", [](const Case& c) { return c.rc.c.name; })
      .def_property_readonly("description", [](const Case& c) { return c.rc.c.description; })
      .def_property_readonly("source", [](const Case& c) { return c.rc.c.source; })
      .def_property_readonly(
          "v", [](const Case& c) { return c.rc.load.v; }, "load speed [m/s]")
      .def_property_readonly(
          "omega", [](const Case& c) { return c.rc.load.omega; },
          "load frequency [rad/s], omega_ratio resolved")
      .def_property_readonly(
          "omega_r", [](const Case& c) { return c.rc.omega_r; },
          "lowest undamped resonant frequency at v [rad/s] (NaN: none)")
      .def_property_readonly("formulation",
                             [](const Case& c) { return std::string(to_string(c.rc.formulation)); })
      .def_property_readonly(
          "resolved", [](const Case& c) { return c.rc.c.resolved; },
          "every key as used, 'section.key = value'")
      .def_property_readonly("model", &model,
                             "the beam and foundation as used: E, G, A, I, kappa, m, J, N, ks, cd "
                             "(SI; cd from foundation.xi)")
      .def_property_readonly("load", &load_of, "the load as used: F0, M0, v, omega")
      .def_property_readonly("train", &train_of,
                             "a train's loads as used: offset [m], scale, phase [rad] each "
                             "(load.phase_rule resolved); empty: the single load")
      .def_property_readonly("window", &window,
                             "the moving-frame window (fem.x1_min, fem.x1_max) [m] the gate judges")
      .def_property_readonly("periods", &periods,
                             "the load periods the gate fits on a history (compare.periods)")
      .def("__repr__", &repr);
  m.def("_load_case", &load, py::arg("path"), py::arg("assignments"));
  m.def("_case_from_assignments", &from_assignments, py::arg("assignments"));
  m.def("_keys_markdown", [] { return verify::case_keys_markdown(); });
}

}  // namespace tbeam::python
