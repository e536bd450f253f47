// tbeam/compare/gate.hpp — the pass/fail gate of a cross-validation, and the
// one rule that decides whether there is anything to judge.
//
// A quantity passes when its `norm` (rel_max or rel_l2) on the gated window
// (away from the load, or full) is ≤ its tolerance (options.hpp). Defaults
// (case keys compare.*): 1 % for Φ, Ψ, M and V on the away window, with
// exclude = 3 element lengths: above the FE model's default-mesh error and
// below the printed K's error, so that it separates right from wrong
// (docs/verification.md, the gate, gives both).
//
// A verdict only from evidence (judge()), in two parts:
//   * the run: the gate says "cannot judge" for the whole run — never pass —
//     when the test provides no quantity, the x1 window or the gated window
//     holds no point, or the reference is empty, non-finite or zero everywhere
//     (no load); then every quantity is cannot_judge with that reason;
//   * each quantity the test provides (and the gate judges, g.judged): its own
//     verdict and reason — cannot_judge when the reference does not provide
//     it, the gated window holds only its far field, a value of the test is
//     non-finite anywhere on the window, the reference is zero on the gated
//     window, its gated norm is not finite, or (another code's history) it is
//     not a steady response; else pass when its norm is ≤ its tolerance, fail
//     otherwise.
// The run's verdict is the worst of the quantities judged: any quantity fail
// → fail; else any quantity cannot_judge → cannot_judge; else pass. A quantity
// that cannot be judged is never counted as a pass: a run passes only when
// every quantity judged was checked and is within its tolerance. Quantities
// the test does not provide, and those left out by compare.quantities, take
// no part in it.
#pragma once

#include <array>
#include <string>

#include "tbeam/compare/metrics.hpp"
#include "tbeam/compare/options.hpp"

namespace tbeam::compare {

struct SteadyEvidence;  // external.hpp

enum class Verdict { pass, fail, cannot_judge };
/// "pass", "fail", "cannot_judge" (the JSON values).
const char* to_string(Verdict v);

struct GateResult {
  Verdict verdict = Verdict::cannot_judge;  ///< the worst of quantity_verdict (the rule above)
  bool pass = false;                        ///< verdict == pass
  /// Why the run cannot be judged, when verdict == cannot_judge (empty
  /// otherwise): the whole-run reason, or the reasons of the quantities that
  /// cannot be judged, "; "-separated.
  std::string reason;
  bool whole_run = false;  ///< reason is a whole-run reason (no quantity has a verdict of its own)
  std::array<bool, kQuantities> quantity_pass = {false, false, false, false};  ///< verdict pass
  std::array<double, kQuantities> value = {0, 0, 0, 0};                        ///< the gated norm
  /// Each provided quantity's verdict, and why it cannot be judged (empty when
  /// it was judged). A quantity the test does not provide stays cannot_judge
  /// with an empty reason and takes no part in `verdict`.
  std::array<Verdict, kQuantities> quantity_verdict = {
      Verdict::cannot_judge, Verdict::cannot_judge, Verdict::cannot_judge, Verdict::cannot_judge};
  std::array<std::string, kQuantities> quantity_reason;
};

/// The part of the evidence rule that needs only the reference (checked
/// before an FE run is spent on it): empty, or why nothing can be judged.
std::string reference_cannot_judge_reason(const Series& reference);

/// The whole-run part of the evidence rule: empty when there is something to
/// judge, else the reason.
std::string run_cannot_judge_reason(const Series& test, const Series& reference,
                                    const WindowErrors& gated);

/// The evidence rule for quantity k of `test` alone: empty when it can be judged.
std::string quantity_cannot_judge_reason(int k, const Series& test, const Series& reference,
                                         const WindowErrors& gated);

/// The evidence rule: the whole-run reason, else the first quantity's.
std::string cannot_judge_reason(const Series& test, const Series& reference,
                                const WindowErrors& gated);

/// The steady-state part of the evidence rule for quantity k of another code's
/// history: a fitted offset or a residual (both relative, SteadyEvidence)
/// above the quantity's tolerance means the file is not a steady response at ω
/// — a static part, harmonics, drift or a start-up kick — and the fitted
/// amplitude cannot be trusted. (tbeam's own exported histories: offsets ≤
/// 5.1e-6, residuals away from the load ≤ 2.1e-3 on the bundled cases.) When
/// the case's foundation is undamped, or too lightly damped for the start-up
/// transient to decay before the window (SteadyEvidence::decay_rate), the
/// reason says that running longer does not help. Empty when steady.
std::string quantity_steadiness_reason(int k, const SteadyEvidence& e, const GateOptions& g);

/// quantity_steadiness_reason of the first quantity `test` provides that has one.
std::string steadiness_reason(const SteadyEvidence& e, const Series& test, const GateOptions& g);

/// The gate: the evidence rule (with `steady`, the steadiness of another code's
/// history too), then the tolerances, per quantity, and the run's verdict from
/// them (the rule above). `test` and `reference` are the series the window
/// errors were computed from.
GateResult apply_gate(const WindowErrors& away, const WindowErrors& full, const Series& test,
                      const Series& reference, const GateOptions& g,
                      const SteadyEvidence* steady = nullptr);

}  // namespace tbeam::compare
