// tbeam/compare/external.hpp — another FE code's time history (interop/), reduced
// to the moving-frame steady state the same way as tbeam's own FE model.
//
// The history comes from interop/ (fe_history.hpp, calculix_results.hpp): the
// load is at x_L(t) = x_start + v t with v and ω from the case. The last
// `periods` load periods are fitted (all times for ω = 0); at each time w (and
// θ) are interpolated to x_L(t) + x1 by 4-point Lagrange interpolation over the
// nodes (O(h⁴) for smooth fields).
#pragma once

#include <array>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/interop/fe_history.hpp"

namespace tbeam::compare {

using interop::ExternalHistory;

/// The history from `t_min` on (compare.t_min); InputError naming the key
/// if no time is left.
ExternalHistory from_time(ExternalHistory h, double t_min);

/// How well the fitted window is a steady response at ω, per quantity (Φ, Ψ),
/// relative to the quantity's scale (max |Q| over the window; for ω = 0 the
/// largest time average): `offset`, the largest fitted constant A (a steady
/// response to a harmonic load has none), and `residual`, the largest
/// deviation of a sample from A + Re(Q e^{iωt}) (anything not at ω — a static
/// part, harmonics, drift, a start-up kick), and `drift`, the largest change of
/// the fitted Q between the two halves of the window (each half fitted alone;
/// for ω = 0 the two halves' time averages). The gate refuses (cannot judge) an
/// offset or a residual above the tolerance, a drift above
/// kMaxDriftShareOfTolerance of it (Φ, Ψ) or above it (M, V), and a drift it
/// could not measure (NaN).
struct SteadyEvidence {
  std::array<double, kQuantities> offset = {0, 0, 0, 0}, residual = {0, 0, 0, 0},
                                  drift = {0, 0, 0, 0};
  /// The first time of the fitted window [s], in the file's time (the load
  /// starts at t = 0 in an exported deck); NaN: not known.
  double window_start = std::numeric_limits<double>::quiet_NaN();
  /// The case's start-up decay rate c_d/(2m) [1/s] (eq 1: the foundation's
  /// dashpot per mass), set by compare::verify; 0: an undamped foundation,
  /// whose transient does not decay; NaN: not known. It only words the reason.
  double decay_rate = std::numeric_limits<double>::quiet_NaN();
};

/// The drift between the window's halves may use this share of Φ's and Ψ's
/// tolerance: the gate judges discretisation error, so the uncertainty of the
/// steady state itself must stay small beside it (a tenth of the budget). M
/// and V, recovered forces with a node-crossing ripple that leaks into each
/// half's fit, may drift up to their tolerance (docs/external-codes.md,
/// steady-state evidence, gives the drifts measured on ccx).
inline constexpr double kMaxDriftShareOfTolerance = 0.1;
/// Each half of the fitted window needs this many samples for its own fit
/// (3 unknowns A, Re Q, Im Q, and one to spare); fewer is "cannot judge".
inline constexpr unsigned kMinHalfSamples = 4;

/// Moving-frame Φ (and Ψ, M, V where the file has them) on `x1`; the others
/// are marked absent.
/// The evidence leaves out the points within `exclude` of each of `loads`
/// (the gate's away window; one load: |x1| < exclude), where the
/// node-crossing ripple of any C⁰ element concentrates.
Series extract_steady_state(const ExternalHistory& h, const MovingLoad& load,
                            const std::vector<double>& x1, int periods,
                            SteadyEvidence* evidence = nullptr, double exclude = 0.0,
                            const std::vector<double>& loads = {0.0});

}  // namespace tbeam::compare
