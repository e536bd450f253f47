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

namespace tbeam::fem {

inline constexpr double kAuto = std::numeric_limits<double>::quiet_NaN();

/// Options of the FE run (case keys fem.*). NaN means "choose from the case".
struct FemOptions {
  double length = kAuto;           ///< fem.length: beam length [m]
  double h = kAuto;                ///< fem.h: element size [m]
  double absorb_length = kAuto;    ///< fem.absorb_length: each end [m]
  double absorb_strength = kAuto;  ///< fem.absorb_strength: a_max [1/s]
  std::string integrator = "ida";  ///< fem.integrator: "ida" or "newmark"
  /// fem.ida_linear_solver: IDA's Newton systems by "reduced" (velocities
  /// eliminated: KLU on cj² M + cj C + K, n × n) or "full" (SUNLinSol_KLU on the
  /// 2n × 2n Jacobian). Same answer to round-off; "reduced" is faster.
  std::string ida_linear_solver = "reduced";
  double rtol = 1e-5;   ///< fem.rtol (IDA)
  double atol = kAuto;  ///< fem.atol (IDA) [m]; default rtol × deflection scale
  double dt = kAuto;    ///< fem.dt (Newmark) [s]
  /// fem.rho_inf (Newmark): generalized-α spectral radius at ω dt → ∞, in [0, 1];
  /// 1 = average acceleration, no numerical damping.
  double rho_inf = 1.0;
  double travel = kAuto;  ///< fem.travel: distance run before sampling [m]
  double ramp = kAuto;    ///< fem.ramp: smooth-start duration [s]
  int periods = 2;        ///< fem.periods: load periods fitted
  /// fem.work_limit: the planned DOFs × time steps may not exceed this. Measured
  /// cost 15–50 ns per DOF-step (Newmark–IDA, docs/benchmarks.md): 2e10 is
  /// ~5 min (Newmark) to ~15 min (IDA) on this 2-core machine; the bundled
  /// cases plan ≤ 1.1e9 (uic60_low_damping).
  double work_limit = 2e10;
  /// fem.samples_per_period; 0 = automatic: max(32, 16 per element crossing).
  /// Samples must not be synchronous with node crossing (period h/v): if they
  /// are, the crossing ripple aliases into a bias of the fit (measured: V off by
  /// 4 % at ω = 2.5 ω_r, h = 0.04 m, where T/32 = h/v exactly).
  int samples_per_period = 0;
  double x1_min = -20.0, x1_max = 20.0, dx1 = 0.1;  ///< fem.x1_min, fem.x1_max, fem.dx1 [m]
  std::vector<double> history_x;                    ///< fixed points whose w(t) is recorded
  std::vector<double> history_x1;                   ///< moving-frame points whose w(t) is recorded
  bool progress = false;                            ///< progress line on stderr
  /// Not a case key (bench only): false runs IDA on SUNDIALS' own serial vector
  /// kernels instead of tbeam's compiled ones (nvector_kernels.hpp).
  bool ida_fast_vector_ops = true;
  /// Test only (fem.defect): "linear_load_split" distributes the force linearly
  /// onto the deflection DOFs; "foundation_damping_sign" flips c_d in the FE
  /// model. Both exist to show that the comparison gate catches real errors.
  std::string defect = "none";
  /// Record (t, x, w, θ) of the nodes around the window at every sample time,
  /// in the external-history format of compare/external.hpp.
  bool export_history = false;
};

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

/// Throws InputError naming the first bad field ("fem.h", …) and its range.
void check(const FemOptions& o);

/// The moving-frame window x1 = x1_min, x1_min + dx1, … ≤ x1_max (checked).
std::vector<double> window_points(const FemOptions& o);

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
};

FemSetup plan(const Model& model, const MovingLoad& load, const FemOptions& options);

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

/// Moving-frame wave numbers p (roots of the PDE's symbol) used to size the run.
std::vector<std::complex<double>> pde_wave_numbers(const Model& model, const MovingLoad& load);

}  // namespace tbeam::fem
