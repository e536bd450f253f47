#include "tbeam/verify/verification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/compare/external.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::verify {
namespace {

/// For each quantity another code gave: when the file fits the closed form far
/// better with its sign flipped (a tenth of the error or less, inside the
/// tolerance), a warning naming tbeam's sign convention.
std::vector<std::string> sign_hints(const compare::Verification& v, const compare::GateOptions& g) {
  static const char* convention[compare::kQuantities] = {
      "w positive +y", "theta counter-clockwise, the sense of Psi", "M = EI theta'",
      "V = k'AG(theta - w') + N w'"};
  compare::Series negated = v.fe;
  for (auto& q : negated.q)
    for (auto& z : q) z = -z;
  const auto flipped = compare::errors(negated, compare::reference_series(v), v.away.exclude);
  std::vector<std::string> hints;
  for (int k = 0; k < compare::kQuantities; ++k) {
    const double as_is = v.away.q[k].rel_max, other = flipped.q[k].rel_max;
    if (v.fe.present[k] && other <= 0.1 * as_is && other <= g.tol[k])
      hints.push_back(fmt::format(
          "{} in the file fits the closed form with its sign flipped ({:.3g} against {:.3g} as "
          "given): tbeam's convention is {} (docs/verification.md)",
          compare::kQuantityNames[k], other, as_is, convention[k]));
  }
  return hints;
}

/// Another code's history, reduced the same way as ours and judged.
void judge_external(const ResolvedCase& rc, const fem::FemOptions& o, const std::vector<double>& x1,
                    const std::string& fe_results, VerifyRun& r) {
  const auto ext = external_options(rc.c);
  auto h = compare::from_time(compare::read_external_history(fe_results), ext.t_min);
  if (!std::isnan(ext.x_start)) h.x_start = ext.x_start;
  const int periods = ext.periods > 0 ? ext.periods : o.periods;
  if (rc.load.omega > 0) {  // the file must hold the periods asked for
    // samples cover [t, t + spacing) each: n samples span n × spacing
    const double n = static_cast<double>(h.times.size());
    const double spacing = n > 1 ? (h.times.back() - h.times.front()) / (n - 1) : 0.0;
    const double span = spacing * n, T = 2 * M_PI / rc.load.omega;
    if (span < T * (1 - 1e-6))
      throw InputError(
          "--fe-results",
          fmt::format("the file spans {:.6g} s, less than one load period of {:.6g} s: "
                      "a steady state cannot be fitted from it",
                      span, T));
    if (periods * T > span * (1 + 1e-6))
      throw InputError(
          "compare.periods",
          fmt::format("{} load periods of {:.6g} s are asked for, the file spans "
                      "{:.6g} s ({:.3g} periods): allowed range [1, {}]",
                      periods, T, span, span / T,
                      std::max(1, static_cast<int>(std::floor(span / T * (1 + 1e-6))))));
  }
  // excluded zone from the node spacing of the external mesh
  std::vector<double> dx;
  for (std::size_t i = 1; i < h.x.back().size(); ++i)
    dx.push_back(h.x.back()[i] - h.x.back()[i - 1]);
  std::nth_element(dx.begin(), dx.begin() + static_cast<long>(dx.size() / 2), dx.end());
  const double spacing = dx.empty() ? o.dx1 : dx[dx.size() / 2];
  compare::SteadyEvidence evidence;
  const auto s = compare::extract_steady_state(h, rc.load, x1, periods, &evidence,
                                               r.gate.exclude_elements * spacing);
  r.fem = {
      {"file", fe_results},       {"times", h.times.size()}, {"nodes_last_time", h.x.back().size()},
      {"has_theta", h.has_theta}, {"has_M", h.has_M},        {"has_V", h.has_V},
      {"x_start", h.x_start},     {"node_spacing", spacing}};
  for (int k = 0; k < compare::kQuantities; ++k)
    if (k < 2 || s.present[k]) {  // Phi and Psi always (the released keys), M and V when given
      r.fem["steady"]["offset"][compare::kQuantityNames[k]] = evidence.offset[k];
      r.fem["steady"]["residual"][compare::kQuantityNames[k]] = evidence.residual[k];
    }
  r.source = fmt::format("external results {} ({} times, {} nodes)", fe_results, h.times.size(),
                         h.x.back().size());
  r.v = compare::verify(rc.c.model, rc.load, s, spacing, r.gate, rc.formulation, &evidence);
  for (auto& hint : sign_hints(r.v, r.gate)) r.warnings.push_back(std::move(hint));
}

}  // namespace

VerifyRun run_verify(const ResolvedCase& rc, const VerifyRequest& request) {
  const std::string& fe_results = request.fe_results;
  VerifyRun r;
  r.gate = gate_options(rc.c);
  fem::FemOptions o = request.options ? *request.options : fem_options(rc.c);
  const auto x1 = fem::window_points(o);
  // Nothing to judge (e.g. no load): say so before any FE run is spent on it.
  const auto reason = compare::reference_cannot_judge_reason(
      compare::closed_form(rc.c.model, rc.load, rc.formulation, x1));
  if (!reason.empty()) {
    r.v.reference = rc.formulation;
    r.v.fe.present = {false, false, false, false};
    r.v.gate.reason = reason;
    r.source = "not run: nothing to judge";
    return r;
  }
  if (fe_results.empty()) {
    o.progress = request.progress;
    if (request.on_plan) request.on_plan(fem::plan(rc.c.model, rc.load, o));
    const auto res = fem::run_moving_load(rc.c.model, rc.load, o);
    if (!request.on_plan) r.warnings = res.setup.warnings;
    r.fem = fem_json(res);
    r.fem["rtol"] = o.rtol;
    r.source = fmt::format("tbeam fem ({}, {} DOFs, {} steps, {:.2f} s)", res.stats.integrator,
                           res.stats.dofs, res.stats.steps, res.stats.wall_seconds);
    r.v = compare::verify(rc.c.model, rc.load, compare::from_fem(res), res.setup.layout.h, r.gate,
                          rc.formulation);
  } else {
    judge_external(rc, o, x1, fe_results, r);
  }
  return r;
}

}  // namespace tbeam::verify
