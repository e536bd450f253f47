#include "tbeam/verify/verification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/compare/external.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/compare/options.hpp"
#include "tbeam/compare/verify.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/interop/calculix_results.hpp"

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

/// Model form: the shear coefficient k' for which the closed form fits the
/// file's Φ best (rel_l2 on the away window), and the range of k' that keeps
/// Φ within its tolerance. Scanned on kKappaGrid log-spaced values over
/// [kMinKappaFit, kMaxKappaFit] (ratio 1.08 between neighbours), the best one
/// refined by golden section. An element whose model form is another k' (ccx's
/// B31 behaves as k' = 1) shows it when the case is sensitive to k' (a narrow
/// range); a bug fits no k' well. The fit absorbs discretisation error too:
/// compare it across meshes, not from one run.
constexpr double kMinKappaFit = 0.05, kMaxKappaFit = 5.0;
constexpr int kKappaGrid = 61;

nlohmann::json kappa_fit(const ResolvedCase& rc, const compare::Verification& v, double tol) {
  const auto error_at = [&](double log_kappa) {
    Model m = rc.c.model;
    m.kappa = std::exp(log_kappa);
    try {
      const auto ref = compare::closed_form(m, rc.load, rc.train, rc.formulation, v.fe.x1);
      const double e = compare::errors(v.fe, ref, v.away.exclude).q[0].rel_l2;
      return std::isfinite(e) ? e : 1e300;
    } catch (const NumericalError&) {  // a degenerate k' (a critical speed): not a fit
      return 1e300;
    } catch (const InputError&) {  // a k' the closed form refuses (past the shear speed)
      return 1e300;
    }
  };
  const double lo = std::log(kMinKappaFit),
               step = std::log(kMaxKappaFit / kMinKappaFit) / (kKappaGrid - 1);
  std::vector<double> e(kKappaGrid);
  for (int i = 0; i < kKappaGrid; ++i) e[static_cast<std::size_t>(i)] = error_at(lo + i * step);
  const int ib = static_cast<int>(std::min_element(e.begin(), e.end()) - e.begin());
  double a = lo + std::max(ib - 1, 0) * step, b = lo + std::min(ib + 1, kKappaGrid - 1) * step;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = error_at(c), fd = error_at(d);
  for (int i = 0; i < 40 && b - a > 1e-6; ++i) {  // 1e-6 in log k': far below any model error
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = error_at(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = error_at(d);
    }
  }
  const double best = std::exp(0.5 * (a + b));
  int i0 = ib, i1 = ib;  // the contiguous grid range within the tolerance
  while (i0 > 0 && e[static_cast<std::size_t>(i0 - 1)] <= tol) --i0;
  while (i1 < kKappaGrid - 1 && e[static_cast<std::size_t>(i1 + 1)] <= tol) ++i1;
  nlohmann::json j = {{"best_kappa", best},
                      {"Phi_rel_l2_at_best", error_at(std::log(best))},
                      {"case_kappa", rc.c.model.kappa},
                      {"Phi_rel_l2_at_case", v.away.q[0].rel_l2},
                      {"kappa_scan_min", kMinKappaFit},
                      {"kappa_scan_max", kMaxKappaFit}};
  if (e[static_cast<std::size_t>(ib)] <= tol) {
    j["kappa_within_tol_min"] = std::exp(lo + i0 * step);
    j["kappa_within_tol_max"] = std::exp(lo + i1 * step);
  }
  return j;
}

/// A run-information value that must be the case's: a deck exported for
/// another speed or frequency is not this case's run.
void check_same(double given, double in_case, const char* what, const std::string& info_path) {
  if (std::isnan(given)) return;
  if (!(std::abs(given - in_case) <= 1e-9 * std::max(std::abs(given), std::abs(in_case))))
    throw InputError("--fe-results",
                     fmt::format("{} says {} = {}, the case has {}: the results are of another "
                                 "case (export the deck from this one)",
                                 info_path, what, given, in_case));
}

/// The start-up transient the run leaves, relative to max|Φ|: on evidence,
/// the bound its last check measured on Φ; at the planned end, the
/// deflection scale decayed by exp(−c_d/(2m) t_sample) (fem.travel's rule,
/// docs/verification.md, "Order verification"). An error below it may be the
/// transient's, not the discretisation's.
double transient_floor(const Model& md, const fem::FemResult& r, const compare::Series& reference) {
  if (r.steady.on_evidence) return r.steady.bound[0];
  const fem::FemSetup& s = r.setup;
  double peak = 0.0;
  for (const auto& z : reference.q[0]) peak = std::max(peak, std::abs(z));
  const double level = std::exp(-md.cd / (2.0 * md.m) * s.t_sample);
  return peak > 0 ? level * s.deflection_scale / peak : std::nan("");
}

/// The file as an external history: the tbeam FE-history CSV, or ccx's .frd /
/// .dat with the run information next to it.
interop::ExternalHistory read_fe_results(const ResolvedCase& rc, const std::string& path,
                                         nlohmann::json& about) {
  if (!interop::is_calculix_results(path)) return interop::read_external_history(path);
  const std::string info_path = interop::calculix_run_info_path(path);
  const auto info = interop::read_calculix_run_info(info_path);
  check_same(info.v, rc.load.v, "v", info_path);
  check_same(info.omega, rc.load.omega, "omega", info_path);
  const std::string differs = interop::fingerprint_difference(
      info.case_values, interop::case_fingerprint(rc.c.model, rc.load, rc.train));
  if (!differs.empty())
    throw InputError("--fe-results",
                     fmt::format("{} records the case the deck was exported from: {}: the "
                                 "results are of another case (export the deck from this one, "
                                 "with the same --set)",
                                 info_path, differs));
  about["format"] = "calculix";
  about["run_information"] = info_path;
  if (!std::isnan(info.t_min)) about["t_min_of_run"] = info.t_min;
  if (interop::is_calculix_dat(path))  // the reader chosen reads U only: said, not silent
    about["reading_notes"] = {fmt::format("M and V not read: a .dat holds U only{}",
                                          info.M_component.empty() && info.V_component.empty()
                                              ? ""
                                              : " (the run's .frd has the section forces "
                                                "the run information names: judged "
                                                "from it, the verdict may differ)")};
  return interop::read_calculix_results(path, info);
}

/// The file must hold the `periods` load periods a fit at ω needs:
/// CannotJudge under one period, InputError naming compare.periods above the span.
void check_periods_held(const compare::ExternalHistory& h, const MovingLoad& L, int periods) {
  if (!(L.omega > 0)) return;
  // samples cover [t, t + spacing) each: n samples span n × spacing
  const double n = static_cast<double>(h.times.size());
  const double spacing = n > 1 ? (h.times.back() - h.times.front()) / (n - 1) : 0.0;
  const double span = spacing * n, T = 2 * M_PI / L.omega;
  if (span < T * (1 - 1e-6))
    throw CannotJudge(
        fmt::format("the file spans {:.6g} s, less than one load period of {:.6g} "
                    "s: a steady state cannot be fitted from it",
                    span, T));
  if (periods * T > span * (1 + 1e-6))
    throw InputError(keys::kComparePeriods,
                     fmt::format("{} load periods of {:.6g} s are asked for, the file spans "
                                 "{:.6g} s ({:.3g} periods; the period is the case's "
                                 "load.omega: a file sampled for another frequency spans "
                                 "another number of them): allowed range [1, {}]",
                                 periods, T, span, span / T,
                                 std::max(1, static_cast<int>(std::floor(span / T * (1 + 1e-6))))));
}

/// The external mesh's node spacing (the median at the last time; `fallback`
/// without two nodes): the excluded zone's unit.
double node_spacing(const compare::ExternalHistory& h, double fallback) {
  std::vector<double> dx;
  for (std::size_t i = 1; i < h.x.back().size(); ++i)
    dx.push_back(h.x.back()[i] - h.x.back()[i - 1]);
  if (dx.empty()) return fallback;
  std::nth_element(dx.begin(), dx.begin() + static_cast<long>(dx.size() / 2), dx.end());
  return dx[dx.size() / 2];
}

/// What verify's JSON says of the file: its shape, resolution and steadiness evidence.
nlohmann::json external_json(const compare::ExternalHistory& h, const std::string& file,
                             double spacing, const nlohmann::json& about,
                             const compare::SteadyEvidence& evidence,
                             const std::array<bool, compare::kQuantities>& present) {
  nlohmann::json j = {{"file", file},
                      {"times", h.times.size()},
                      {"nodes_last_time", h.x.back().size()},
                      {"has_theta", h.has_theta},
                      {"has_M", h.has_M},
                      {"has_V", h.has_V},
                      {"x_start", h.x_start},
                      {"node_spacing", spacing}};
  j.update(about);
  // The producer's resolution, for an order study that is given none.
  if (!std::isnan(h.h)) j["resolution"]["h"] = h.h;
  if (!std::isnan(h.dt)) j["resolution"]["dt"] = h.dt;
  for (int k = 0; k < compare::kQuantities; ++k)
    if (k < 2 || present[k]) {  // Phi and Psi always (the released keys), M and V when given
      j["steady"]["offset"][compare::kQuantityNames[k]] = evidence.offset[k];
      j["steady"]["residual"][compare::kQuantityNames[k]] = evidence.residual[k];
      j["steady"]["drift"][compare::kQuantityNames[k]] = evidence.drift[k];
    }
  return j;
}

/// Another code's history (the file `fe_results`, or `in_memory` named by
/// it), reduced the same way as ours and judged.
void judge_external(const ResolvedCase& rc, const fem::FemOptions& o, const std::vector<double>& x1,
                    const std::string& fe_results,
                    const std::optional<interop::ExternalHistory>& in_memory, VerifyRun& r) {
  const auto ext = external_options(rc.c);
  nlohmann::json about = nlohmann::json::object();
  if (in_memory) about["format"] = "arrays";
  auto h = compare::from_time(in_memory ? *in_memory : read_fe_results(rc, fe_results, about),
                              ext.t_min);
  if (!std::isnan(ext.x_start)) h.x_start = ext.x_start;
  const int periods = external_periods(ext, o);
  check_periods_held(h, rc.load, periods);
  const double spacing = node_spacing(h, o.dx1);
  compare::SteadyEvidence evidence;
  std::vector<double> loads;
  for (const TrainLoad& l : rc.train.members()) loads.push_back(l.offset);
  const auto s = compare::extract_steady_state(h, rc.load, x1, periods, &evidence,
                                               r.gate.exclude_elements * spacing, loads);
  r.fem = external_json(h, fe_results, spacing, about, evidence, s.present);
  r.source = fmt::format("external results {} ({} times, {} nodes)", fe_results, h.times.size(),
                         h.x.back().size());
  r.v =
      compare::verify(rc.c.model, rc.load, rc.train, s, spacing, r.gate, rc.formulation, &evidence);
  for (auto& hint : sign_hints(r.v, r.gate)) r.warnings.push_back(std::move(hint));
  if (r.v.gate.verdict != compare::Verdict::cannot_judge)
    r.fem["model_form"] = kappa_fit(rc, r.v, r.gate.tol[0]);
}

/// The compare.* settings that differ from their defaults: the gate's, and
/// with another code's file (`external`) how it is read.
std::vector<std::string> changed_settings(const ResolvedCase& rc, bool external) {
  auto changed = compare::gate_options_table().differences(gate_options(rc.c));
  if (external)
    for (auto& c : compare::external_options_table().differences(external_options(rc.c)))
      changed.push_back(std::move(c));
  return changed;
}

/// A run with no FE series, judged cannot_judge for `reason`.
VerifyRun not_judged(const ResolvedCase& rc, std::string reason, std::string source) {
  VerifyRun r;
  r.gate = gate_options(rc.c);
  r.non_default = changed_settings(rc, false);
  r.v.reference = rc.formulation;
  r.v.fe.present = {false, false, false, false};
  r.v.gate.reason = std::move(reason);
  r.v.gate.whole_run = true;
  r.source = std::move(source);
  return r;
}

}  // namespace

/// What the reports call the results judged: the file, "arrays" for a
/// history in memory that names none, empty for tbeam's own run.
namespace {
std::string results_name(const VerifyRequest& request) {
  return request.fe_history && request.fe_results.empty() ? "arrays" : request.fe_results;
}
}  // namespace

VerifyRun run_verify_reported(const ResolvedCase& rc, const VerifyRequest& request) {
  try {
    return run_verify(rc, request);
  } catch (const NumericalError& e) {
    const bool cannot = dynamic_cast<const CannotJudge*>(&e) != nullptr;
    const std::string file = results_name(request);
    VerifyRun r = not_judged(
        rc,
        file.empty() ? fmt::format("{}{}", cannot ? "" : "numerical error: ", e.what())
                     : fmt::format("{}{}: {}", cannot ? "" : "numerical error: ", file, e.what()),
        file.empty() ? (cannot ? "tbeam fem: not shown steady within its bound (no result)"
                               : "tbeam fem: ended in numerical trouble (no result)")
                     : fmt::format("external results {} (not judged)", file));
    r.error_kind = cannot ? "cannot_judge" : "numerical_error";
    r.non_default = changed_settings(rc, !file.empty());
    // a run not steady by its capped end: what it did (its plan, checks, bounds), for the report
    if (const auto* run = dynamic_cast<const fem::NotSteadyRun*>(&e))
      r.fem = fem_json(run->result());
    return r;
  }
}

std::vector<std::string> non_default_gate(const VerifyRun& r) {
  return r.non_default;
}

/// The deliberate FE errors are tbeam's own run's and an exported deck's:
/// another code's results are judged against the case as given, so a
/// fem.defect* key there would be accepted and ignored (InputError naming it).
void refuse_defects_for_results(const fem::FemOptions& o) {
  const char* given = o.defect != fem::Defect::none ? keys::kFemDefect
                      : o.defect_input >= 0         ? keys::kFemDefectInput
                                                    : nullptr;
  if (given)
    throw InputError(given,
                     "makes tbeam's own FE run (or an exported deck) wrong; another code's "
                     "results are judged against the case as given: leave it out with "
                     "--fe-results");
}

/// What a deliberately wrong run is, said in its report.
std::vector<std::string> defect_warnings(const fem::FemOptions& o) {
  std::vector<std::string> w;
  if (o.defect != fem::Defect::none)
    w.push_back(fmt::format("fem.defect = \"{}\" (test only): the FE model is deliberately wrong",
                            fem::to_string(o.defect)));
  if (o.defect_input >= 0)
    w.push_back(fmt::format(
        "fem.defect_input = \"{}\" (test only): the FE run is of the case "
        "with {} x {:g}",
        physical_inputs()[static_cast<std::size_t>(o.defect_input)].name,
        physical_inputs()[static_cast<std::size_t>(o.defect_input)].name, o.defect_factor));
  return w;
}

namespace {

/// fem.steady_tol's default under a gate, as a share of the smallest
/// tolerance gated: the transient tbeam's own run may leave stays below its
/// discretisation error at the defaults (~1e-4 of max|Φ| against the default
/// 1e-2; docs/fem.md, "Stop on evidence"), so the arbiter's errors are its
/// mesh's and step's.
constexpr double kSteadyShareOfTolerance = 0.01;

/// fem.steady_tol's default under the gate `g`, within the key's range.
double steady_tol_for(const compare::GateOptions& g) {
  double tol = INFINITY;
  for (std::size_t k = 0; k < g.tol.size(); ++k)
    if (g.judged[k]) tol = std::min(tol, g.tol[k]);
  if (!std::isfinite(tol)) return fem::kDefaultSteadyTol;
  return std::clamp(kSteadyShareOfTolerance * tol, 1e-8, 0.1);
}

}  // namespace

VerifyRun run_verify(const ResolvedCase& rc, const VerifyRequest& request) {
  const std::string fe_results = results_name(request);
  const bool external = request.fe_history.has_value() || !fe_results.empty();

  VerifyRun r;
  r.gate = gate_options(rc.c);
  r.non_default = changed_settings(rc, external);
  fem::FemOptions o = request.options ? *request.options : fem_options(rc.c);
  if (external) refuse_defects_for_results(o);
  if (std::isnan(o.steady_tol)) o.steady_tol = steady_tol_for(r.gate);
  const auto x1 = fem::window_points(o);
  // Nothing to judge (e.g. no load): say so before any FE run is spent on it.
  const auto reason = compare::reference_cannot_judge_reason(
      compare::closed_form(rc.c.model, rc.load, rc.train, rc.formulation, x1));
  if (!reason.empty()) return not_judged(rc, reason, "not run: nothing to judge");
  if (!external) {
    const fem::FemSetup planned = plan_fem(rc, o);  // announced, then run
    if (request.on_plan) request.on_plan(planned);
    const auto res = fem::run_moving_load(rc.c.model, rc.load, o, planned, request.progress);
    if (!request.on_plan) r.warnings = res.setup.warnings;
    r.fem = fem_json(res);
    r.fem["rtol"] = o.rtol;
    const int order = res.setup.layout.element_order;
    r.source = fmt::format("tbeam fem ({}{}, {} DOFs, {} steps, {:.2f} s)",
                           to_string(res.stats.integrator),
                           order > 1 ? fmt::format(", order-{} elements", order) : "",
                           res.stats.dofs, res.stats.steps, res.stats.wall_seconds);
    // a deliberately wrong run says so wherever its source is shown (table, report, JUnit, JSON)
    for (auto& w : defect_warnings(o)) {
      r.source += "; " + w;
      r.warnings.push_back(std::move(w));
    }
    r.v = compare::verify(rc.c.model, rc.load, rc.train, compare::from_fem(res), res.setup.layout.h,
                          r.gate, rc.formulation);
    r.fem["transient_floor"] = transient_floor(rc.c.model, res, compare::reference_series(r.v));
  } else {
    judge_external(rc, o, x1, fe_results, request.fe_history, r);
  }
  if (!(r.v.gate.verdict == compare::Verdict::cannot_judge && r.v.gate.whole_run)) {
    std::array<bool, compare::kQuantities> gated{};
    for (int k = 0; k < compare::kQuantities; ++k)
      gated[k] = r.v.fe.present[k] && r.gate.judged[static_cast<std::size_t>(k)];
    r.sensitivity = compare::case_sensitivity(rc.c.model, rc.load, rc.train, rc.formulation,
                                              r.v.fe.x1, r.v.away.exclude, r.gate, gated);
  }
  return r;
}

std::string detectability_line(const VerifyRun& r) {
  if (!r.sensitivity) return {};
  const auto& sens = *r.sensitivity;
  std::string seen, unseen, zero;
  int zeros = 0;
  for (const auto& i : sens.inputs) {
    std::string& list = i.zero ? zero : i.detectable ? seen : unseen;
    list += (list.empty() ? "" : ", ") + std::string(i.input.name);
    zeros += i.zero;
  }
  const double percent = (compare::kDetectFactor - 1.0) * 100.0;
  std::string line =
      unseen.empty()
          ? fmt::format("this case detects a {:g} % error of every input ({})", percent, seen)
          : fmt::format(
                "this case detects a {:g} % error of {}; not of {} (it moves no gated "
                "quantity past its tolerance: docs/verification.md, \"What a case can "
                "detect\")",
                percent, seen.empty() ? "no input" : seen, unseen);
  if (sens.smallest_margin >= 0) {
    const auto& i = sens.inputs[static_cast<std::size_t>(sens.smallest_margin)];
    line += fmt::format(
        "; the smallest margin, {}'s, is {:.2g}: a code whose own error is larger "
        "may hide it",
        i.input.name, i.margin);
  }
  if (zeros > 0) line += fmt::format("; {} {} 0 here", zero, zeros == 1 ? "is" : "are");
  return line;
}

ExitCode exit_code(const VerifyRun& r) {
  return exit_code(r.v.gate.verdict);
}

ExitCode exit_code(compare::Verdict verdict) {
  switch (verdict) {
    case compare::Verdict::pass:
      return ExitCode::ok;
    case compare::Verdict::fail:
      return ExitCode::gate_failed;
    case compare::Verdict::cannot_judge:
      break;
  }
  return ExitCode::cannot_judge;
}

}  // namespace tbeam::verify
