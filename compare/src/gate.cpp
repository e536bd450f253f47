#include "tbeam/compare/gate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::compare {

void check(const GateOptions& g) {
  for (int k = 0; k < kQuantities; ++k)
    if (!(g.tol[k] > 0.0 && std::isfinite(g.tol[k])))
      throw InputError(fmt::format("compare.tol_{}", kQuantityNames[k]),
                       fmt::format("allowed range (0, inf); got {}", g.tol[k]));
  if (g.norm != "rel_max" && g.norm != "rel_l2")
    throw InputError(
        "compare.norm",
        fmt::format("'{}' is not allowed; allowed values: \"rel_max\", \"rel_l2\"", g.norm));
  if (g.window != "away" && g.window != "full")
    throw InputError(
        "compare.window",
        fmt::format("'{}' is not allowed; allowed values: \"away\", \"full\"", g.window));
  if (!(g.exclude_elements >= 0.0 && g.exclude_elements <= 1e4))
    throw InputError("compare.exclude_elements", "allowed range [0, 1e4]");
}

GateResult apply_gate(const WindowErrors& away, const WindowErrors& full, const Series& test,
                      const GateOptions& g) {
  GateResult r;
  const WindowErrors& w = g.window == "away" ? away : full;
  for (int k = 0; k < kQuantities; ++k) {
    if (!test.present[k]) continue;
    const double v = g.norm == "rel_max" ? w.q[k].rel_max : w.q[k].rel_l2;
    r.value[k] = v;
    r.quantity_pass[k] = std::isfinite(v) && v <= g.tol[k];  // NaN fails
    r.pass = r.pass && r.quantity_pass[k];
  }
  return r;
}

}  // namespace tbeam::compare
