#include "tbeam/compare/gate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tbeam/compare/external.hpp"
#include "tbeam/compare/options.hpp"
#include "tbeam/core/error.hpp"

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

std::string cannot_judge_reason(const Series& test, const Series& reference,
                                const WindowErrors& gated) {
  if (auto r = reference_cannot_judge_reason(reference); !r.empty()) return r;
  bool any = false;
  for (int k = 0; k < kQuantities; ++k) any = any || test.present[k];
  if (!any) return "the FE results provide none of Phi, Psi, M, V";
  if (test.x1.empty()) return "the x1 window holds no point";
  if (gated.points == 0)
    return fmt::format(
        "the gated window holds no point (every x1 lies within the excluded |x1| < {} m)",
        gated.exclude);
  for (int k = 0; k < kQuantities; ++k) {
    if (!test.present[k]) continue;
    if (!reference.present[k])
      return fmt::format("the reference does not provide {}", kQuantityNames[k]);
    // Only the far field in the gated window: relative errors there measure the
    // decayed tail, not the response (exclude_elements = 249 judged |x1| ≥ 20 m).
    double peak = 0, gated_peak = 0;
    for (std::size_t j = 0; j < reference.x1.size(); ++j) {
      const double a = std::abs(reference.q[k][j]);
      peak = std::max(peak, a);
      if (!(std::abs(reference.x1[j]) < gated.exclude)) gated_peak = std::max(gated_peak, a);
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
  }
  return "";
}

std::string steadiness_reason(const SteadyEvidence& e, const Series& test, const GateOptions& g) {
  for (int k = 0; k < kQuantities; ++k) {
    if (!test.present[k]) continue;
    if (!(e.offset[k] <= g.tol[k]))  // NaN too
      return fmt::format(
          "the file is not a steady response at omega: {} has a constant part of "
          "{:.3g} of its amplitude (allowed <= compare.tol_{} = {:g})",
          kQuantityNames[k], e.offset[k], kQuantityNames[k], g.tol[k]);
    if (!(e.residual[k] <= g.tol[k]))
      return fmt::format(
          "the file is not a steady response at omega: {} deviates from A + "
          "Re(Q e^{{i omega t}}) by {:.3g} of its amplitude away from the load "
          "(allowed <= compare.tol_{} = {:g}): a static part, harmonics, drift, a start-up "
          "transient{}",
          kQuantityNames[k], e.residual[k], kQuantityNames[k], g.tol[k],
          k >= 2 ? ", or the node-crossing ripple of recovered nodal forces (a finer mesh; or "
                   "leave this quantity out of the file)"
                 : "");
    // Φ, Ψ: a tenth of the budget; M, V carry the crossing ripple into each
    // half's fit (kMaxDriftShareOfTolerance), so their drift may reach tol.
    const double share = k < 2 ? kMaxDriftShareOfTolerance : 1.0;
    if (std::isnan(e.drift[k]))
      return fmt::format(
          "cannot show that the file is steady: a half of the fitted window has fewer than {} "
          "samples to compare {} between the halves; give more output times",
          kMinHalfSamples, kQuantityNames[k]);
    if (e.drift[k] > share * g.tol[k])
      return fmt::format(
          "the file is not steady: {} changes by {:.3g} of its amplitude between the two halves "
          "of the fitted window (allowed <= {:g} x compare.tol_{} = {:.3g}): the start-up "
          "transient has not decayed, or the run was restarted; run longer or raise {}",
          kQuantityNames[k], e.drift[k], share, kQuantityNames[k], share * g.tol[k],
          keys::kCompareTMin);
  }
  return "";
}

GateResult apply_gate(const WindowErrors& away, const WindowErrors& full, const Series& test,
                      const Series& reference, const GateOptions& g, const SteadyEvidence* steady) {
  GateResult r;
  const WindowErrors& w = g.window == Window::away ? away : full;
  r.reason = cannot_judge_reason(test, reference, w);
  if (r.reason.empty() && steady) r.reason = steadiness_reason(*steady, test, g);
  bool all = true;
  for (int k = 0; k < kQuantities; ++k) {
    if (!test.present[k]) continue;
    const double v = g.norm == Norm::rel_max ? w.q[k].rel_max : w.q[k].rel_l2;
    r.value[k] = v;
    r.quantity_pass[k] = std::isfinite(v) && v <= g.tol[k];  // NaN fails
    all = all && r.quantity_pass[k];
  }
  // Finite data whose norm is not finite (an overflow in the norm itself)
  // decides nothing either.
  for (int k = 0; k < kQuantities && r.reason.empty(); ++k)
    if (test.present[k] && !std::isfinite(r.value[k]))
      r.reason = fmt::format("the gated {} norm of {} is not finite ({})", to_string(g.norm),
                             kQuantityNames[k], r.value[k]);
  r.verdict = !r.reason.empty() ? Verdict::cannot_judge : all ? Verdict::pass : Verdict::fail;
  r.pass = r.verdict == Verdict::pass;
  return r;
}

}  // namespace tbeam::compare
