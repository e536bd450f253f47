// tbeam/fem/cost.hpp — the predicted FE wall time of a plan, term by term
// (docs/fem.md, "The cost model"):
//   T = steps × (c_dof n + c_nz nnz)                      (the integrator)
//     + S × (P_f × taps + P_u) × c_field(order)           (the final fit)
//     + checks × S × (P_cf × taps + P_cu) × c_field(order) (the stop's checks)
//     + c_start n                                         (the moving-frame start)
// with n DOFs, nnz the matrix nonzeros (2p + 4 per DOF for order p), S the
// samples of a fitted window, P_f / P_u the window points the wave filter does
// / does not average, P_cf / P_cu the same of the checked points. Newmark's and the field's
// constants are refitted by `bench_fem cost` (docs/benchmarks.md); IDA's and
// the start's are measured as docs/fem.md, "Measured basis of the planner's
// constants", states. Not counted: history outputs (fem.history_x/x1,
// --export-history: a copy of the state and field evaluations at every
// output) and the cubic Hermite interpolation of outputs inside a given
// fem.dt coarser than the sample spacing; a run with either may take longer.
#pragma once

#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem {

/// Newmark: wall time per DOF and per matrix nonzero of one step [s].
inline constexpr double kNewmarkSecondsPerDofStep = 10.5e-9;
inline constexpr double kNewmarkSecondsPerNonzeroStep = 0.86e-9;
/// IDA: wall time per DOF and step [s], any order (KLU's solve dominates). The
/// plan counts the planned steps t_end/dt; IDA's own count is 0.6–1.7 times
/// that (docs/fem.md, "The cost model").
inline constexpr double kIdaSecondsPerDofStep = 34e-9;
/// One field evaluation (Φ, Ψ, M, V at a point from the nodal vector) [s], by
/// element order 1, 2, 3.
inline constexpr double kFieldSeconds[3] = {40e-9, 56e-9, 84e-9};
/// The moving-frame start's complex solve, per DOF [s].
inline constexpr double kStartSecondsPerDof = 8e-6;

/// The terms of the prediction [s].
struct CostTerms {
  double steps = 0.0;   ///< the integrator's steps
  double fit = 0.0;     ///< the final window's fit
  double checks = 0.0;  ///< the stop on evidence's check windows
  double start = 0.0;   ///< the moving-frame start's solve
  double total() const { return steps + fit + checks + start; }
};

/// Matrix nonzeros per DOF of the two-DOF-per-node chain of order p elements.
inline constexpr double nonzeros_per_dof(int order) {
  return 2.0 * order + 4.0;
}

/// The predicted cost of running `s` (the plan of `o`) with its final window
/// from `window_start` [s]: the steps up to that window's end (or `steps`, the
/// count a run took, when given), the checks whose windows start before it,
/// the fit, the start.
CostTerms predicted_cost(const FemSetup& s, const FemOptions& o, double window_start,
                         double steps = -1.0);

/// The plan's bound: the run to its planned end (window from s.t_sample).
inline CostTerms planned_cost(const FemSetup& s, const FemOptions& o) {
  return predicted_cost(s, o, s.t_sample);
}

}  // namespace tbeam::fem
