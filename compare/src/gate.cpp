#include "tbeam/compare/gate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "tbeam/compare/external.hpp"
#include "tbeam/compare/options.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"

namespace tbeam::compare {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::cannot_judge:
      break;
  }
  return "cannot_judge";
}

namespace {

// The gated window must hold at least this share of each quantity's peak over
// the whole window, else it holds only the far field (docs/verification.md,
// the verdicts, gives what the bundled cases hold).
constexpr double kMinGatedShare = 1e-2;

/// The first non-finite value of `s`'s quantity k, as "<source> <q> is <v> at x1 = <x>".
std::string first_non_finite(const Series& s, int k, const char* source) {
  for (std::size_t j = 0; j < s.x1.size(); ++j) {
    const auto z = j < s.q[k].size() ? s.q[k][j] : std::complex<double>(std::nan(""));
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()) || !std::isfinite(s.x1[j]))
      return fmt::format("{} {} is not finite ({}{:+}i) at x1 = {} m", source, kQuantityNames[k],
                         z.real(), z.imag(), s.x1[j]);
  }
  return "";
}

}  // namespace

std::string reference_cannot_judge_reason(const Series& reference) {
  if (reference.x1.empty()) return "the x1 window holds no point";
  bool any_nonzero = false;
  for (int k = 0; k < kQuantities; ++k) {
    if (!reference.present[k]) continue;
    if (auto r = first_non_finite(reference, k, "the closed-form"); !r.empty()) return r;
    for (const auto& z : reference.q[k]) any_nonzero = any_nonzero || z != 0.0;
  }
  if (!any_nonzero)
    return "the closed-form response is zero everywhere (load.F0 = load.M0 = 0?): a relative "
           "error against nothing cannot be judged";
  return "";
}

std::string run_cannot_judge_reason(const Series& test, const Series& reference,
                                    const WindowErrors& gated) {
  if (auto r = reference_cannot_judge_reason(reference); !r.empty()) return r;
  bool any = false;
  for (int k = 0; k < kQuantities; ++k) any = any || test.present[k];
  if (!any) return "the FE results provide none of Phi, Psi, M, V";
  if (test.x1.empty()) return "the x1 window holds no point";
  if (gated.points == 0)
    return fmt::format(
        "the gated window holds no point (every x1 lies within {} m of a load, excluded)",
        gated.exclude);
  return "";
}

std::string quantity_cannot_judge_reason(int k, const Series& test, const Series& reference,
                                         const WindowErrors& gated) {
  if (!reference.present[k])
    return fmt::format("the reference does not provide {}", kQuantityNames[k]);
  // Only the far field in the gated window: relative errors there measure the
  // decayed tail, not the response (exclude_elements = 249 judged |x1| ≥ 20 m).
  double peak = 0, gated_peak = 0;
  for (std::size_t j = 0; j < reference.x1.size(); ++j) {
    const double a = std::abs(reference.q[k][j]);
    peak = std::max(peak, a);
    if (!near_a_load(reference.x1[j], reference.loads, gated.exclude))
      gated_peak = std::max(gated_peak, a);
  }
  if (peak > 0 && gated_peak < kMinGatedShare * peak)
    return fmt::format(
        "the gated window holds only the far field of {}: its largest closed-form "
        "value is {:.2g} of the peak (at least {:g} needed)",
        kQuantityNames[k], gated_peak / peak, kMinGatedShare);
  if (auto r = first_non_finite(test, k, "FE"); !r.empty()) return r;
  if (!(gated.q[k].rel_max >= 0.0))  // NaN: the reference is zero on the gated window
    return fmt::format(
        "the closed-form {} is zero on the gated window (no load?): a relative error against "
        "nothing cannot be judged",
        kQuantityNames[k]);
  return "";
}

std::string cannot_judge_reason(const Series& test, const Series& reference,
                                const WindowErrors& gated) {
  if (auto r = run_cannot_judge_reason(test, reference, gated); !r.empty()) return r;
  for (int k = 0; k < kQuantities; ++k)
    if (test.present[k])
      if (auto r = quantity_cannot_judge_reason(k, test, reference, gated); !r.empty()) return r;
  return "";
}

namespace {

/// Why running longer does not bring a steady state, when the case says so
/// ("" otherwise): an undamped foundation (decay rate 0), or one whose
/// start-up transient — taken as large as the response — cannot fall to
/// `bound` before the fitted window begins.
std::string no_decay_note(const SteadyEvidence& e, double bound) {
  if (e.decay_rate == 0.0)
    return fmt::format(
        "the case's foundation is undamped ({} = 0): an undamped foundation has no decaying "
        "start-up transient, so the steady state is not reached by running longer; judge a "
        "damped case ({} > 0)",
        keys::kFoundationXi, keys::kFoundationXi);
  if (!(e.decay_rate > 0) || !(e.window_start > 0) || !(bound > 0 && bound < 1)) return "";
  const double needed = std::log(1.0 / bound) / e.decay_rate;  // exp(-rate t) = bound
  if (e.window_start >= needed) return "";
  return fmt::format(
      "the case's foundation damping lets a start-up transient decay as exp(-c_d t/(2m)) = "
      "exp(-t/{:.3g} s): it needs {:.3g} s to fall to {:.3g} of the response, the fitted window "
      "begins at {:.3g} s, so it cannot decay in this run; run past {:.3g} s, or judge a more "
      "damped case (a larger {})",
      1.0 / e.decay_rate, needed, bound, e.window_start, needed, keys::kFoundationXi);
}

}  // namespace

std::string quantity_steadiness_reason(int k, const SteadyEvidence& e, const GateOptions& g) {
  const char* q = kQuantityNames[k];
  if (!(e.offset[k] <= g.tol[k]))  // NaN too
    return fmt::format(
        "the file is not a steady response at omega: {} has a constant part of "
        "{:.3g} of its amplitude (allowed <= compare.tol_{} = {:g})",
        q, e.offset[k], q, g.tol[k]);
  if (!(e.residual[k] <= g.tol[k])) {
    const std::string note = no_decay_note(e, g.tol[k]);
    return fmt::format(
        "the file is not a steady response at omega: {} deviates from A + "
        "Re(Q e^{{i omega t}}) by {:.3g} of its amplitude away from the load "
        "(allowed <= compare.tol_{} = {:g}): a static part, harmonics, drift, a start-up "
        "transient{}{}",
        q, e.residual[k], q, g.tol[k],
        k >= 2 ? fmt::format(", or the node-crossing ripple of recovered nodal forces (a finer "
                             "mesh; or leave {} out of {})",
                             q, keys::kCompareQuantities)
               : std::string(),
        note.empty() ? "" : "; " + note);
  }
  // Φ, Ψ: a tenth of the budget; M, V carry the crossing ripple into each
  // half's fit (kMaxDriftShareOfTolerance), so their drift may reach tol.
  const double share = k < 2 ? kMaxDriftShareOfTolerance : 1.0;
  if (std::isnan(e.drift[k]))
    return fmt::format(
        "cannot show that the file is steady: a half of the fitted window has fewer than {} "
        "samples to compare {} between the halves; give more output times",
        kMinHalfSamples, q);
  if (e.drift[k] > share * g.tol[k]) {
    const std::string note = no_decay_note(e, share * g.tol[k]);
    return fmt::format(
        "the file is not steady: {} changes by {:.3g} of its amplitude between the two halves "
        "of the fitted window (allowed <= {:g} x compare.tol_{} = {:.3g}): the start-up "
        "transient has not decayed, or the run was restarted; {}",
        q, e.drift[k], share, q, share * g.tol[k],
        note.empty() ? fmt::format("run longer or raise {}", keys::kCompareTMin) : note);
  }
  return "";
}

std::string steadiness_reason(const SteadyEvidence& e, const Series& test, const GateOptions& g) {
  for (int k = 0; k < kQuantities; ++k)
    if (test.present[k])
      if (auto r = quantity_steadiness_reason(k, e, g); !r.empty()) return r;
  return "";
}

namespace {

/// Quantity k's verdict and reason (k provided and judged, the run judgeable).
std::pair<Verdict, std::string> judge_quantity(int k, const WindowErrors& w, const Series& test,
                                               const Series& reference, const GateOptions& g,
                                               const SteadyEvidence* steady, double value) {
  std::string why = quantity_cannot_judge_reason(k, test, reference, w);
  if (why.empty() && steady) why = quantity_steadiness_reason(k, *steady, g);
  // Finite data whose norm is not finite (an overflow in the norm itself)
  // decides nothing either.
  if (why.empty() && !std::isfinite(value))
    why = fmt::format("the gated {} norm of {} is not finite ({})", to_string(g.norm),
                      kQuantityNames[k], value);
  if (!why.empty()) return {Verdict::cannot_judge, why};
  return {value <= g.tol[k] ? Verdict::pass : Verdict::fail, ""};
}

}  // namespace

GateResult apply_gate(const WindowErrors& away, const WindowErrors& full, const Series& test,
                      const Series& reference, const GateOptions& g, const SteadyEvidence* steady) {
  GateResult r;
  const WindowErrors& w = g.window == Window::away ? away : full;
  Series judged = test;  // the quantities the gate judges: provided, and not left out
  for (int k = 0; k < kQuantities; ++k) judged.present[k] = test.present[k] && g.judged[k];
  r.reason = run_cannot_judge_reason(test, reference, w);
  if (r.reason.empty() &&
      std::none_of(judged.present.begin(), judged.present.end(), [](bool p) { return p; }))
    r.reason = fmt::format("the FE results provide none of the quantities judged ({} = \"{}\")",
                           keys::kCompareQuantities, judged_quantities_text(g));
  r.whole_run = !r.reason.empty();
  bool any_fail = false, any_cannot = false;
  std::string reasons;
  for (int k = 0; k < kQuantities; ++k) {
    if (!judged.present[k]) continue;
    r.value[k] = g.norm == Norm::rel_max ? w.q[k].rel_max : w.q[k].rel_l2;
    if (r.whole_run) {
      r.quantity_reason[k] = r.reason;
      continue;
    }
    auto [verdict, why] = judge_quantity(k, w, judged, reference, g, steady, r.value[k]);
    r.quantity_verdict[k] = verdict;
    r.quantity_pass[k] = verdict == Verdict::pass;
    any_fail = any_fail || verdict == Verdict::fail;
    any_cannot = any_cannot || verdict == Verdict::cannot_judge;
    if (!why.empty()) reasons += (reasons.empty() ? "" : "; ") + why;
    r.quantity_reason[k] = std::move(why);
  }
  // The worst of the quantities judged (gate.hpp): fail, else cannot_judge, else pass.
  r.verdict = r.whole_run  ? Verdict::cannot_judge
              : any_fail   ? Verdict::fail
              : any_cannot ? Verdict::cannot_judge
                           : Verdict::pass;
  if (!r.whole_run) r.reason = r.verdict == Verdict::cannot_judge ? reasons : "";
  r.pass = r.verdict == Verdict::pass;
  return r;
}

}  // namespace tbeam::compare
