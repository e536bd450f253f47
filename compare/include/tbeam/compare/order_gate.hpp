// tbeam/compare/order_gate.hpp — code verification by the observed order of
// accuracy (Roache 1998; Oberkampf & Roy 2010, ch. 5): a sequence of refined
// runs in one parameter (h or dt) whose errors e_i against the closed form
// must fall at the formal order P of the code's discretisation.
//
// Runs i = 0 … n−1 from coarse to fine (parameter r_0 > r_1 > …); successive
// orders q_i = ln(e_i/e_{i+1}) / ln(r_i/r_{i+1}), i = 0 … n−2
// (convergence.hpp). For each quantity given a formal order (docs/verification.md,
// "Order verification", states each rule with its reason):
//   - cannot judge with fewer than kMinOrderRuns runs, an error that is zero,
//     non-finite, below kOrderErrorFloor (the closed form's own accuracy) or
//     not above its run's steadiness floor (the fitted amplitude's change
//     between the window's halves, when known: an error that small may be the
//     start-up transient's, not the discretisation's), an error that stalls
//     (the finest successive order below kStallOrder: another error dominates,
//     which this parameter does not refine), or a series not in the asymptotic
//     range: the two finest successive orders differ by more than the band;
//   - the asymptotic range: the finest three runs, extended coarser while each
//     further successive order lies within the band of the finest one;
//   - the judged order is the least-squares slope of ln e on ln r over that
//     range: pass when |p − P| ≤ band, fail otherwise.
// The overall verdict: fail when a judged quantity fails, else cannot judge
// when one cannot be judged, else pass (nothing judged: cannot judge).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tbeam/compare/gate.hpp"
#include "tbeam/compare/metrics.hpp"

namespace tbeam::compare {

/// Three runs give two successive orders: the fewest that show whether the
/// series is in its asymptotic range (two runs give an order but no check).
inline constexpr std::size_t kMinOrderRuns = 3;
/// Default band around the formal order. The study decides between the
/// formal order P and an order lost (P − 1 or less); 0.5 is the midpoint.
/// A correct code at the meshes users afford is a few tenths below P (0.30:
/// Ψ of tbeam's own runs on the paper's case, h = 0.32 … 0.08 m,
/// docs/verification.md); `--order-band` tightens it for finer series.
inline constexpr double kDefaultOrderBand = 0.5;
/// The finest successive order below which the error stalls (it falls by
/// less than 16 % over a halving): what dominates is not refined by this
/// parameter — in a dt study the mesh's error, in an h study a fixed step's —
/// and the series says nothing of its order.
inline constexpr double kStallOrder = 0.25;
/// Errors below this are not discretisation errors: the closed form agrees
/// with the independent wavenumber integral to 1e-11 (docs/theory.md); a
/// hundredfold margin.
inline constexpr double kOrderErrorFloor = 1e-9;

struct OrderGateOptions {
  /// The formal order expected of each quantity; nullopt: reported, not judged.
  std::array<std::optional<double>, kQuantities> formal{};
  double band = kDefaultOrderBand;
  /// One order for every quantity ("--formal-order 2"): a quantity no run
  /// gives is then not judged; named ones ("Phi=2") must be given by every run.
  bool all = false;
};

/// One quantity's order judgement.
struct QuantityOrder {
  bool judged = false;             ///< a formal order was given and the quantity is present
  std::vector<double> successive;  ///< q_i, coarse to fine
  std::size_t range_first = 0;     ///< the first run of the asymptotic range
  double observed = 0.0;           ///< least-squares order over the range (NaN: none)
  Verdict verdict = Verdict::cannot_judge;
  std::string reason;  ///< why it failed or cannot be judged; empty on pass
};

struct OrderGateResult {
  Verdict verdict = Verdict::cannot_judge;
  std::string
      reason;  ///< the first failing or unjudgeable quantity's reason, or a whole-series one
  std::array<QuantityOrder, kQuantities> q;
};

/// Parses `--formal-order`: one number for every quantity ("2"), or
/// "Phi=2,Psi=2,M=1" (quantities not named are not judged). Each order finite
/// and in (0, 10]; InputError(field) otherwise.
OrderGateOptions parse_formal_orders(const std::string& text, const std::string& field);

/// Per quantity and run, the error below which the run cannot measure it
/// (its steadiness floor; NaN or absent: not known).
using ErrorFloors = std::array<std::vector<double>, kQuantities>;

/// The judgement of errors `e[k][i]` at parameters `r[i]` (coarse to fine,
/// r strictly decreasing); `present[k]`: the quantity is given by every run.
OrderGateResult judge_orders(const std::vector<double>& r,
                             const std::array<std::vector<double>, kQuantities>& e,
                             const std::array<bool, kQuantities>& present,
                             const OrderGateOptions& options, const ErrorFloors& floors = {});

/// The overall verdict and reason from the quantities' (the rule above);
/// for callers that mark a quantity cannot judge for a reason of their own.
void settle_order_verdict(OrderGateResult& g);

}  // namespace tbeam::compare
