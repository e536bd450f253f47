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
// A verdict only from evidence (judge()): the gate says "cannot judge" —
// never pass — when the test provides no quantity, the gated window holds no
// point, or a provided quantity of the test or the reference is non-finite
// anywhere on the window or identically zero on the gated window (no load).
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
  Verdict verdict = Verdict::cannot_judge;
  bool pass = false;   ///< verdict == pass
  std::string reason;  ///< why the gate cannot judge (empty otherwise)
  std::array<bool, kQuantities> quantity_pass = {false, false, false, false};
  std::array<double, kQuantities> value = {0, 0, 0, 0};  ///< the gated norm
};

/// The part of the evidence rule that needs only the reference (checked
/// before an FE run is spent on it): empty, or why nothing can be judged.
std::string reference_cannot_judge_reason(const Series& reference);

/// The evidence rule alone: empty when there is something to judge, else the reason.
std::string cannot_judge_reason(const Series& test, const Series& reference,
                                const WindowErrors& gated);

/// The steady-state part of the evidence rule for another code's history:
/// a fitted offset or a residual (both relative, SteadyEvidence) above the
/// quantity's tolerance means the file is not a steady response at ω — a static
/// part, harmonics, drift or a start-up kick — and the fitted amplitude cannot
/// be trusted. (tbeam's own exported histories: offsets ≤ 5.1e-6, residuals
/// away from the load ≤ 2.1e-3 on the bundled cases.) Empty when steady.
std::string steadiness_reason(const SteadyEvidence& e, const Series& test, const GateOptions& g);

/// The gate: the evidence rule (with `steady`, the steadiness of another code's
/// history too), then the tolerances. `test` and `reference` are the series the
/// window errors were computed from.
GateResult apply_gate(const WindowErrors& away, const WindowErrors& full, const Series& test,
                      const Series& reference, const GateOptions& g,
                      const SteadyEvidence* steady = nullptr);

}  // namespace tbeam::compare
