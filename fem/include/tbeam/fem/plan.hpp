// tbeam/fem/plan.hpp — the plan of an FE run: every automatic choice made from
// the case, with the reason for each (docs/fem.md, "The planner's rules").
//
// The defaults follow the PDE's own dispersion: the moving-frame wave numbers
// p, roots of the symbol of the transformed eqs 5–6 (computed here from the
// PDE, not taken from the closed-form solver), size the element (the shortest
// wavelength or decay length), the buffers (the slowest spatial decay) and the
// absorbing layers (the longest wavelength); the travel follows the decay
// rate c_d/2m. The rules are pure functions (fem/src/plan/), called in order by
// plan() (fem/src/plan/planner.cpp).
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
#include "tbeam/fem/plan_log.hpp"

namespace tbeam::fem {

/// Work caps: each bounds a count computed in floating point before anything
/// is allocated, so no input overflows an integer or exhausts memory; past a
/// cap the key that caused it is named with its allowed range (docs/fem.md,
/// "Limits and cost"; the measured basis of each: "Measured basis of the
/// planner's constants").
inline constexpr double kMaxWindowPoints = 1e5;  ///< points of the x1 window
inline constexpr double kMaxElements = 2e6;      ///< node spacings of the beam (memory)
inline constexpr double kMaxSteps = 1e7;         ///< time steps of a run
inline constexpr double kMaxExportRows = 2e7;    ///< rows (t, x, w, θ) of an exported history

/// Relative level to which transients have decayed at the start of sampling
/// (the planned travel; docs/fem.md, "Travel, sampling and step").
inline constexpr double kDecayLevel = 1e-4;
/// Relative level to which the steady field has decayed at a buffer's end:
/// what the layer reflects comes back through the buffer again (docs/fem.md,
/// "Buffers and layers", gives the error measured against the level).
inline constexpr double kBufferLevel = 1e-4;

/// The stop on evidence (docs/fem.md, "Stop on evidence"): the window fitted
/// at check k is compared with each check 1 … SteadyChecks::lag checks
/// earlier; the difference D from one Δt earlier bounds what is left by
/// D ρ/(1 − ρ), ρ = e^{−σ Δt} (σ the transient's slowest decay rate), and
/// the smallest of those bounds is the check's. The longest lag is the one
/// over which the transient's envelope falls by kSteadyLagDecay; checks are
/// kChecksPerLag per that lag, unless a fitted window and a sample are longer.
inline constexpr double kSteadyLagDecay = 0.5;
inline constexpr int kChecksPerLag = 8;
/// fem.steady_tol's default: below the FE's own discretisation error at its
/// defaults (~1e-4 of max|Φ|, docs/fem.md), a hundredth of the gate's
/// default tolerance.
inline constexpr double kDefaultSteadyTol = 1e-4;
/// M and V, recovered with a node-crossing ripple, are stopped on at this
/// many times fem.steady_tol (the gate's drift rule for them, a tenth as strict).
inline constexpr double kForceSteadyFactor = 10.0;
/// The checks fit every window point a stride apart that keeps this many per
/// shortest wave 2π/max|p| (no wave of the transient hides between them),
/// none within kSteadyCheckExclude elements of the load (where the crossing
/// ripple is).
inline constexpr double kSteadyCheckPointsPerWave = 8.0;
inline constexpr double kSteadyCheckExclude = 3.0;
/// Checks are at least this many fitted windows apart (and a sample): a
/// check's window never overlaps the next one's; the final window after a
/// check that passes is the next check's window, a sample earlier.
inline constexpr double kMinCheckSpacing = 1.0;
/// At most this many checks in a run, and at most kMaxCheckOutputs samples
/// of their windows (their spacing grows to fit).
inline constexpr int kMaxSteadyChecks = 1000;
inline constexpr double kMaxCheckOutputs = 2e6;
/// The decay the bound assumes, ρ over a lag, is checked against the one the
/// checks show: check k's change over check k − lag's at the same lag; the
/// larger is used, up to this per lag ln(1/kSteadyLagDecay)/σ, the same rate
/// over other lags (a transient decaying at 0.15 σ, the share of the
/// dashpot's action on the shortest wave a fine mesh carries, docs/fem.md).
inline constexpr double kMaxObservedLagDecay = 0.9;

/// A run predicted longer than this [s] is announced with a warning.
inline constexpr double kLongRunSeconds = 120.0;

/// IDA on a moving beam shifts this many elements at once (it restarts after
/// each shift; docs/fem.md, "Domain and grading").
inline constexpr int kIdaShiftElements = 200;
/// A graded beam's junction lies so far behind the window that the front's
/// slowest-decaying wave falls by this factor over the way (docs/fem.md,
/// "Domain and grading").
inline constexpr double kJunctionAttenuation = 1e-2;
/// ... and at least this far [m] (docs/fem.md, "Measured basis of the
/// planner's constants").
inline constexpr double kJunctionMinMargin = 20.0;
/// The speed ratio β = v/c_shear above which the elements per wave grow as
/// 1/(1 − β²) (docs/fem.md, "Element order and size"; "Measured basis of the
/// planner's constants").
inline constexpr double kSpeedAnchor = 0.55;
/// The speed ratio above which the automatic element is the three-node one
/// (docs/fem.md, "The element order follows the speed").
inline constexpr double kOrderAnchor = 0.45;
/// The speed factor's bound, a guard for β → 1 (fem.work_limit refuses first).
inline constexpr double kMaxSpeedFactor = 16.0;
/// Order 1: automatic elements per shortest wave (docs/fem.md, "Measured
/// basis of the planner's constants").
inline constexpr double kElementsPerWave = 60.0;
/// Orders ≥ 2: automatic node spacings per shortest wave (docs/fem.md,
/// "Measured basis of the planner's constants").
inline constexpr double kNodeSpacingsPerWave = 36.0;
/// The automatic h is made finer, by at most this factor, so that a fitted
/// window of fem.periods load periods holds a whole number of element
/// crossings: every window then averages the same share of the crossing
/// ripple, and two windows' difference (the stop on evidence's checks) holds
/// none of it (docs/fem.md, "Element order and size").
inline constexpr double kMaxCrossingRefinement = 1.25;
/// Orders ≥ 2: the power of the speed factor their node spacings per wave take
/// (docs/fem.md, "Measured basis of the planner's constants").
inline constexpr double kHigherOrderSpeedExponent = 0.25;
/// Orders ≥ 2: the bound on the shortest wave's fixed-frame phase per step,
/// max|p| v dt (docs/fem.md, "Measured basis of the planner's constants").
inline constexpr double kPhasePerStep = 0.015;

/// The moving-frame window x1 = x1_min, x1_min + dx1, … ≤ x1_max (checked).
std::vector<double> window_points(const FemOptions& o);

/// The plan's size and a predicted wall time (sweeps, `--dry-run`, the
/// announcement before a run).
struct PlannedWork {
  double dofs = 0.0;
  double steps = 0.0;  ///< t_end / dt: Newmark's count, IDA's order of magnitude
  double predicted_seconds = 0.0;
};

/// The checks of the stop on evidence: at each start a window of the final
/// fit's length is fitted on the checked points; if it passes, the next
/// window is the final one. Empty: the run stops at its planned end.
struct SteadyChecks {
  std::vector<double> starts;  ///< check windows' starts t_k [s], whole steps, ascending
  int lag = kChecksPerLag;  ///< check k is judged against checks k − 1 … k − lag (lag ≥ 1)
  double decay_rate = 0.0;  ///< σ: the transient's envelope falls at least as e^{−σ t} [1/s]
  double window = 0.0;      ///< one fitted window, samples × sample_dt [s]
  double point_spacing = 0.0;       ///< the checked points at least this far apart [m]
  std::vector<std::size_t> points;  ///< the checked window points (indices into the window)
  double tol = kDefaultSteadyTol;   ///< fem.steady_tol, resolved
  /// No check whose window starts before this [s] passes: on a graded beam a
  /// start-up wave reflected at the junction returns to the window, at the
  /// beam's fastest wave speed, by then less a lag (docs/fem.md, "Stop on
  /// evidence"); 0 on a uniform beam.
  double earliest_pass = 0.0;
};

/// The resolved run: every automatic choice made, with the reason for each.
struct FemSetup {
  BeamLayout layout;
  double t_sample = 0.0;                    ///< sampling starts [s]
  double t_end = 0.0;                       ///< last sample [s]
  double sample_dt = 0.0;                   ///< between samples [s]
  int samples_per_period = 0;               ///< resolved
  double dt = 0.0;                          ///< Newmark step, a whole number per sample [s]
  double deflection_scale = 0.0;            ///< |F0| β/(2k_s) + |M0| β²/k_s [m]
  PlanLog log;                              ///< how each default was chosen, and the warnings
  std::vector<std::string> notes;           ///< log's notes' texts, in order
  std::vector<std::string> warnings;        ///< log's warnings' texts, in order
  PlannedWork work;                         ///< planned DOFs, steps and the predicted FE time
  Integrator integrator = Integrator::ida;  ///< the one that runs (never automatic)
  StopRule stop = StopRule::planned;        ///< the one that applies (never automatic)
  Start start = Start::rest;                ///< the one that applies (never automatic)
  SteadyChecks checks;                      ///< StopRule::evidence: the checks
  double travel_speed = 0.0;                ///< the run's load speed v [m/s]: travel = v t
  /// The planned end was brought within fem.work_limit (a stop on evidence
  /// whose travel rule asked for more): a run not steady on evidence by then
  /// cannot be judged (docs/fem.md, "Stop on evidence").
  bool work_capped = false;
  /// With work_capped, where the travel rule would have started sampling [s].
  double rule_t_sample = std::numeric_limits<double>::quiet_NaN();
  /// The decay buffers from the foremost load to the front layer and from the
  /// rearmost to the rear one [m], and the steady field's level at their ends
  /// (fem.buffer_level; docs/fem.md, "Buffers and layers").
  double buffer_front = 0.0, buffer_rear = 0.0, buffer_level = kBufferLevel;
  /// fem.buffer_level = auto on a moving beam: how far the taken buffers move
  /// the FE model's moving-frame steady state in the window from the
  /// kBufferLevel beam's (Phi, Psi, M, V, relative to its largest value; 0
  /// where the level is kBufferLevel); NaN where nothing was probed.
  std::array<double, 4> buffer_probe = {NAN, NAN, NAN, NAN};
};

/// The plan of the run of `options` on `model` under `load`. Throws InputError
/// naming the key that makes the run impossible or too large.
FemSetup plan(const Model& model, const MovingLoad& load, const FemOptions& options);
/// The same for a train of loads (core/train.hpp): every load on the beam
/// through its element's shape functions, the buffers sized from the
/// rearmost and foremost loads as well as the window, the checks clear of
/// every load. A single train is plan(model, load, options).
FemSetup plan(const Model& model, const MovingLoad& load, const FemOptions& options,
              const LoadTrain& train);

/// The plan's size and its predicted FE time to the planned end (tbeam/fem/cost.hpp).
PlannedWork planned_work(const FemSetup& setup, const FemOptions& options);

/// fem.defect_input must change the run: an input that is not 0, a factor
/// other than 1; fem.defect_factor needs fem.defect_input (InputError naming
/// the key). plan() checks it; so does resolving a case, for every command.
void check_input_error(const Model& model, const MovingLoad& load, const FemOptions& options);

/// Moving-frame wave numbers p (roots of the PDE's symbol) used to size the run.
std::vector<std::complex<double>> pde_wave_numbers(const Model& model, const MovingLoad& load);

}  // namespace tbeam::fem
