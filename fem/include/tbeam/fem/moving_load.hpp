// tbeam/fem/moving_load.hpp — run the FE beam under the moving harmonic load and
// extract the steady state in the moving frame.
//
// The load runs `travel` metres (transients decay like e^{−c_d t/2m} and radiate
// into the absorbing layers), then the response at x = x_L(t) + x1 is sampled
// over `periods` load periods and fitted by least squares to
//   q(x1, t) = A + Re(Q(x1) e^{iωt}) = A + Q_re cos ωt − Q_im sin ωt,
// giving Q = Φ, Ψ, M = EI θ', V = k'AG(θ − w') + N w' with the same meaning as
// the closed form (for ω = 0 the time average, Q_im = 0). The fit over whole
// periods removes the node-crossing ripple that raw snapshots carry.
//
// Defaults adapt to the case through the PDE's own dispersion (the moving-frame
// wave numbers, roots of det of the transformed eqs 5–6 — computed here from the
// PDE, not taken from the closed-form solver): element size from the shortest
// wavelength / decay length, buffers from the slowest spatial decay, absorbing
// layers from the longest wavelength, travel from the decay rate c_d/2m.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "tbeam/core/model.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/options.hpp"

namespace tbeam::fem {

/// Work caps. Each bounds a count computed in floating point before anything
/// is allocated, so no input can overflow an integer or exhaust memory; past a
/// cap the key that caused it is named with its allowed range.
///  * window points: every sample evaluates every point (default 401);
///  * elements: memory ~0.5 kB per DOF for IDA (matrices, KLU factors, ~20
///    2n-vectors), so 2e6 elements (4e6 DOFs) stay within ~2 GB; the largest
///    bundled or swept case plans 0.7e6 DOFs;
///  * time steps: the longest finished run measured took 2.8e5 Newmark steps
///    (ξ = 0.005 at resonance), so 1e7 leaves a margin of 36;
///  * exported history rows (t, x, w, θ): 2e7 rows, ~1.5 GB of CSV text.
inline constexpr double kMaxWindowPoints = 1e5;
inline constexpr double kMaxElements = 2e6;
inline constexpr double kMaxSteps = 1e7;
inline constexpr double kMaxExportRows = 2e7;

/// The moving-frame window x1 = x1_min, x1_min + dx1, … ≤ x1_max (checked).
std::vector<double> window_points(const FemOptions& o);

/// The plan's size and a predicted wall time (sweeps, `--dry-run`, the
/// announcement before a run).
struct PlannedWork {
  double dofs = 0.0;
  double steps = 0.0;  ///< t_end / dt: Newmark's count, IDA's order of magnitude
  double predicted_seconds = 0.0;
};

/// Off a terminal, a progress line (FemOptions::progress) at most this often.
inline constexpr double kProgressSeconds = 10.0;

/// A run predicted longer than this is announced with a warning.
inline constexpr double kLongRunSeconds = 120.0;

/// The resolved run: every automatic choice made, with the reason for each.
struct FemSetup {
  BeamLayout layout;
  double t_sample = 0.0;           ///< sampling starts [s]
  double t_end = 0.0;              ///< last sample [s]
  double sample_dt = 0.0;          ///< between samples [s]
  int samples_per_period = 0;      ///< resolved
  double dt = 0.0;                 ///< Newmark step, a whole number per sample [s]
  double deflection_scale = 0.0;   ///< |F0| β/(2k_s) + |M0| β²/k_s [m]
  std::vector<std::string> notes;  ///< how each default was chosen
  std::vector<std::string> warnings;
  PlannedWork work;                         ///< planned DOFs, steps and the predicted FE time
  Integrator integrator = Integrator::ida;  ///< the one that runs (never automatic)
};

// Why fem.integrator = "auto" is Newmark (average acceleration). Measured on the
// paper's rail (docs/fem.md): its step count is planned (IDA's is not, and at
// low damping it ran out of steps), a moving domain shifts under it at no
// cost (IDA restarts at each shift), a DOF-step costs about half IDA's, and
// at the defaults its error is lower (default case: Φ 8.0e-5 against 3.9e-4
// with IDA at rtol 1e-5; above 1.5 sqrt(k_s/m) IDA also lags in phase). The
// reason IDA had been the choice below that frequency — the mesh-scale wave
// trailing a fast load in V — is removed by fem.wave_filter (v = 500 m/s,
// ω = 4 ω_r: V 1.07e-3 with Newmark, 8.9e-4 with IDA). IDA stays the
// independent check of the time integration (fem.integrator = "ida").

/// fem.domain = "moving" with IDA: elements shifted at once. IDA restarts
/// after each shift at order 1, and a restart cost ~600 steps on the default
/// case (9106 steps with two shifts against 7898 on the fixed beam); Newmark
/// shifts one element at a time at no cost but a copy. docs/fem.md.
inline constexpr int kIdaShiftElements = 200;
/// A graded moving beam's junction lies so far behind the window that the
/// front's slowest-decaying wave falls by this factor over the way (the
/// disturbance a shift makes there reaches the window as the front's waves;
/// moving_load.cpp, coarse_length).
inline constexpr double kJunctionAttenuation = 1e-2;
/// ... and at least this far [m]: not all of the junction's disturbance comes
/// as the front's steady waves. Measured at v = 1300 m/s, ω = 0, ξ = 0.3
/// (front decay 0.87 1/m, so ln(100)/decay = 5.3 m), graded against uniform:
/// M 1.4e-3 with the junction 5.3 m behind the window, 6.7e-4 at 10 m,
/// 5.1e-4 at 20 m, 1.9e-4 at 40 m.
inline constexpr double kJunctionMinMargin = 20.0;
/// The two-node element's automatic fem.h takes fem.elements_per_wave ×
/// (1 − β0²)/(1 − β²) elements per wave above β = v/c_shear = β0 =
/// kSpeedAnchor (the three-node element, automatic there, a root of that
/// factor: kNodeSpacingsPerWave below) (moving_load.cpp,
/// speed_factor): below it 60 per wave kept the worst error within ~0.3 of the
/// tolerance on the rail (0.11–0.19 at 700 m/s, β = 0.5; 0.29 at 900 m/s,
/// ω_r, β = 0.64); at it, 1000 m/s (β = 0.71) gets 1.45 × 60 = 87 per wave,
/// which the measured h^1.9 puts at ~0.4 of the tolerance, at twice the cost.
inline constexpr double kSpeedAnchor = 0.55;
inline constexpr double kMaxSpeedFactor = 16.0;
/// Above kSpeedAnchor the automatic fem.element_order is 2 (the three-node
/// Lagrange element, error ∝ h⁴), below it 1: near the shear-wave speed the
/// two-node element's (kh)² error, amplified, needs (1 − β²)^−1 more elements
/// (5.1 × at 1300 m/s: 2.4e11 DOF-steps, refused), while the order-2 element's
/// needs far less. Measured on the rail, worst error over tolerance and FE
/// time, order 1 → order 2, docs/fem.md: 800 m/s, ω_r 0.14, 23 s → 0.05,
/// 15 s; 1000 m/s, ω_r 0.25, 80 s → 0.05, 42 s; 1300 m/s refused → 0.27.
/// Its automatic element spans 2 node spacings, kNodeSpacingsPerWave per
/// shortest wave (fem.elements_per_wave counts node spacings for orders ≥ 2)
/// times (speed factor)^kHigherOrderSpeedExponent. Measured (spatial: a 4 ×
/// finer step changed nothing): at 800 m/s, ω_r 12 per wave gave 0.57, 24
/// gave 0.15, 36 gave 0.05; at k_s = 1e8, v = 870 m/s (2 % above its critical
/// speed), ω = 0, 24 gave 0.75, 36 gave 0.18, 48 gave 0.08.
inline constexpr double kNodeSpacingsPerWave = 36.0;
/// The exponent is measured, not derived: an error ∝ h⁴ amplified as the
/// two-node element's was, (1 − β²)^−2, would call for ½, but at 1300 m/s
/// (factor 5.1) 54, 61 and 71 node spacings per wave gave the same answer
/// (0.27, 0.28, 0.29 of the tolerance, the step's error), while ½ asks for 81
/// (2.1e10 DOF-steps, over the default fem.work_limit); ¼ gives 54 there and
/// changes the count by ≤ 10 % below 1000 m/s.
inline constexpr double kHigherOrderSpeedExponent = 0.25;
/// For orders ≥ 2 the automatic step is no longer tied to h/(4v) of a fine
/// two-node mesh, and the trapezoidal rule's frequency error (Ω dt)²/12 is
/// what is left: the step keeps the fixed-frame phase advance of the shortest
/// moving-frame wave, max|p| v dt, at most this. Measured at 1300 m/s, ω_r
/// (time-limited: 61 and 71 node spacings per wave gave the same answer):
/// 0.0153 gave V 2.9e-3 (0.29 of the tolerance), 0.031 gave 1.16e-2.
inline constexpr double kPhasePerStep = 0.015;

FemSetup plan(const Model& model, const MovingLoad& load, const FemOptions& options);

/// Wall time per planned DOF-step (DOFs × t_end/dt of the plan), measured on
/// the bundled cases with the defaults (2-core machine, docs/benchmarks.md):
/// Newmark 14.6–20.1 ns, IDA 25.9–34.4 ns (IDA's own step count is within
/// 0.6–1.1× the planned one there, but 3.6× for the moment load, 132 ns).
inline constexpr double kSecondsPerPlannedDofStepNewmark = 17e-9;
inline constexpr double kSecondsPerPlannedDofStepIda = 35e-9;
/// Elements of order p couple each DOF to more (8 nonzeros per row on
/// average for order 2, 10 for order 3, against 6): measured Newmark 22.7–27.6
/// ns per planned DOF-step with order 2 (v = 800 and 1000 m/s, 4.9–12.9 k
/// DOFs), 1.3–1.6 × the two-node figure; order 3 scaled by its nonzeros.
inline constexpr double kOrder2CostFactor = 1.5;
inline constexpr double seconds_per_planned_dof_step(Integrator integrator, int order = 1) {
  const double base = integrator == Integrator::newmark ? kSecondsPerPlannedDofStepNewmark
                                                        : kSecondsPerPlannedDofStepIda;
  return order == 1 ? base : base * kOrder2CostFactor * (order == 2 ? 1.0 : 10.0 / 8.0);
}

PlannedWork planned_work(const FemSetup& setup, Integrator integrator);

struct SteadyPoint {
  double x1;
  std::complex<double> Phi, Psi, M, V;
};

struct FemStats {
  std::string integrator;
  std::string ida_linear_solver;  ///< IDA only
  double rho_inf = 1.0;           ///< Newmark only
  int dofs = 0;
  long steps = 0, residual_evals = 0, jacobian_evals = 0, linear_setups = 0, nonlinear_iters = 0,
       nonlinear_conv_fails = 0, error_test_fails = 0;
  double wall_seconds = 0.0;
};

struct History {
  std::vector<std::array<double, 4>> nodes;  ///< export_history: rows (t, x, w, θ)
  std::vector<double> t;
  std::vector<std::vector<double>> fixed;   ///< [point][sample] w at history_x
  std::vector<std::vector<double>> moving;  ///< [point][sample] w at x_L(t) + history_x1
};

struct FemResult {
  FemSetup setup;
  std::vector<SteadyPoint> points;
  FemStats stats;
  History history;
};

FemResult run_moving_load(const Model& model, const MovingLoad& load, const FemOptions& options);

/// The x1 filter of fem.wave_filter: q̄(x1) = Σ w_i q(x1 + σ u_i), u_i = −4 … 4
/// in steps of ½ (about four points per wavelength of the trailing mesh wave,
/// 1.44 h measured), w_i = G(u_i)(a + b u_i²) with G the Gaussian, a and b
/// such that Σ w_i = 1 and Σ w_i u_i² = 0: exact for quadratics, so a physical
/// wave of wavenumber k is changed by O((kσ)⁴) — 3.5e-6 at 60 elements per
/// wavelength and σ = 0.7 h — while the mesh wave (k σ ≈ 3) keeps 5 % of its
/// amplitude (the stencil's response at kσ = 3.05; docs/fem.md).
struct WaveFilter {
  std::vector<double> u, w;  ///< stencil offsets (in σ) and weights
  double sigma = 0.0;        ///< [m]; 0: off
};
WaveFilter wave_filter(double sigma);

/// Moving-frame wave numbers p (roots of the PDE's symbol) used to size the run.
std::vector<std::complex<double>> pde_wave_numbers(const Model& model, const MovingLoad& load);

}  // namespace tbeam::fem
