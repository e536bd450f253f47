// The case keys compare.*, each declared once: range, unit, help, default.
#include "tbeam/compare/options.hpp"

#include <fmt/format.h>

#include "tbeam/fem/options.hpp"

namespace tbeam::compare {
namespace {

OptionTable<GateOptions> make_gate_table() {
  OptionTable<GateOptions> t;
  static const char* what[kQuantities] = {"deflection Phi", "rotation Psi", "bending moment M",
                                          "shear force V"};
  for (int k = 0; k < kQuantities; ++k)
    t.number(
        fmt::format("compare.tol_{}", kQuantityNames[k]),
        [k](GateOptions& g) -> double& { return g.tol[static_cast<std::size_t>(k)]; },
        Interval::closed(kMinTolerance, kMaxTolerance), "",
        fmt::format("gate tolerance for the {} (relative; below 1e-12 the reference's own "
                    "round-off, above 1 any result passes)",
                    what[k]));
  t.choice(keys::kCompareNorm, &GateOptions::norm, kNorms,
           "the gated norm: largest pointwise error or L2 error, relative to max |reference|");
  t.choice(keys::kCompareWindow, &GateOptions::window, kWindows,
           "the gated window: away from the load, or all of it");
  t.number(keys::kCompareExcludeElements, &GateOptions::exclude_elements, Interval::closed(0, 1e4),
           "elements", "half-width of the zone around the load left out of the away window");
  t.subset(keys::kCompareQuantities, &GateOptions::judged, kQuantityNames,
           "the quantities judged; one left out takes no part in the verdict and the report "
           "names it (e.g. \"Phi\" to judge a file whose section forces are not steady)");
  return t;
}

OptionTable<ExternalOptions> make_external_table() {
  OptionTable<ExternalOptions> t;
  t.number(keys::kCompareXStart, &ExternalOptions::x_start, Interval::open(-INFINITY, INFINITY),
           "m", "external results: load position at t = 0 (overrides the file's)",
           "the file's x_start line");
  t.integer(keys::kComparePeriods, &ExternalOptions::periods, 1, 1000,
            "external results: load periods fitted (at most what the file spans)", 0,
            keys::kFemPeriods, OptionTable<ExternalOptions>::Special::default_only);
  t.number(keys::kCompareTMin, &ExternalOptions::t_min, Interval::open(-INFINITY, INFINITY), "s",
           "external results: rows before this time are not used (a start-up transient)",
           "every row");
  return t;
}

}  // namespace

const OptionTable<GateOptions>& gate_options_table() {
  static const OptionTable<GateOptions> table = make_gate_table();
  return table;
}

const OptionTable<ExternalOptions>& external_options_table() {
  static const OptionTable<ExternalOptions> table = make_external_table();
  return table;
}

std::string judged_quantities_text(const GateOptions& g) {
  return subset_text(kQuantityNames, g.judged);
}

void check(const GateOptions& g) {
  gate_options_table().check(g);
}

}  // namespace tbeam::compare
