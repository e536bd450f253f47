// tbeam/fem/options.hpp — the options of an FE run: the case keys fem.*, each
// declared once in options_table() (fem/src/options.cpp) with its range, unit,
// help and default; plus the fields that are not case keys (set by commands).
#pragma once

#include <string>
#include <vector>

#include "tbeam/core/model.hpp"
#include "tbeam/core/options.hpp"
#include "tbeam/core/physical_input.hpp"

/// The [fem] case keys, each named here once: the table (fem/src/options.cpp)
/// declares them under these names, and the planner's notes and refusals name
/// them through these constants (as core/model_keys.hpp does for the model's).
namespace tbeam::keys {
inline constexpr const char* kFemLength = "fem.length";
inline constexpr const char* kFemH = "fem.h";
inline constexpr const char* kFemElementsPerWave = "fem.elements_per_wave";
inline constexpr const char* kFemAbsorbLength = "fem.absorb_length";
inline constexpr const char* kFemAbsorbStrength = "fem.absorb_strength";
inline constexpr const char* kFemIntegrator = "fem.integrator";
inline constexpr const char* kFemIdaLinearSolver = "fem.ida_linear_solver";
inline constexpr const char* kFemRtol = "fem.rtol";
inline constexpr const char* kFemAtol = "fem.atol";
inline constexpr const char* kFemDt = "fem.dt";
inline constexpr const char* kFemRhoInf = "fem.rho_inf";
inline constexpr const char* kFemTravel = "fem.travel";
inline constexpr const char* kFemRamp = "fem.ramp";
inline constexpr const char* kFemPeriods = "fem.periods";
inline constexpr const char* kFemWorkLimit = "fem.work_limit";
inline constexpr const char* kFemSamplesPerPeriod = "fem.samples_per_period";
inline constexpr const char* kFemX1Min = "fem.x1_min";
inline constexpr const char* kFemX1Max = "fem.x1_max";
inline constexpr const char* kFemDx1 = "fem.dx1";
inline constexpr const char* kFemWaveFilter = "fem.wave_filter";
inline constexpr const char* kFemDomain = "fem.domain";
inline constexpr const char* kFemCoarseFactor = "fem.coarse_factor";
inline constexpr const char* kFemElementOrder = "fem.element_order";
inline constexpr const char* kFemDefect = "fem.defect";
inline constexpr const char* kFemDefectInput = "fem.defect_input";
inline constexpr const char* kFemDefectFactor = "fem.defect_factor";
inline constexpr const char* kFemStop = "fem.stop";
inline constexpr const char* kFemSteadyTol = "fem.steady_tol";
inline constexpr const char* kFemStart = "fem.start";
inline constexpr const char* kFemBufferLevel = "fem.buffer_level";
/// The keys that only one integrator reads: given under fem.integrator =
/// "auto", they choose it (verify/resolved_case.cpp).
inline constexpr const char* kIdaOnlyKeys[] = {kFemRtol, kFemAtol, kFemIdaLinearSolver};
inline constexpr const char* kNewmarkOnlyKeys[] = {kFemDt, kFemRhoInf};
}  // namespace tbeam::keys

namespace tbeam::fem {

inline constexpr double kAuto = kAutomatic;  ///< "choose from the case"

/// `automatic` ("auto") is Newmark, for the reasons docs/fem.md ("Integrator")
/// states, reported in the run's notes; the run itself is always IDA or Newmark.
enum class Integrator { automatic, ida, newmark };
inline constexpr Choice<Integrator> kIntegrators[] = {
    {"auto", Integrator::automatic}, {"ida", Integrator::ida}, {"newmark", Integrator::newmark}};

/// IDA's Newton systems: `reduced` eliminates the velocities (KLU on
/// cj² M + cj C + K, n × n); `full` runs SUNLinSol_KLU on the 2n × 2n
/// Jacobian. Same answer to round-off; `reduced` is faster.
enum class IdaLinearSolver { reduced, full };
inline constexpr Choice<IdaLinearSolver> kIdaLinearSolvers[] = {
    {"reduced", IdaLinearSolver::reduced}, {"full", IdaLinearSolver::full}};

/// The mesh: `fixed` is one beam as long as the whole run (the load crosses
/// it); `moving` keeps only the window's buffers and layers and follows the
/// load, dropping elements behind it and adding them, at rest, ahead (whole
/// elements at a time, so the matrices never change; docs/fem.md);
/// `auto` is `moving` unless the load stands still, fixed-point histories
/// (FemOptions::history_x) are asked for, or fem.length is given.
enum class Domain { automatic, moving, fixed };
inline constexpr Choice<Domain> kDomains[] = {
    {"auto", Domain::automatic}, {"moving", Domain::moving}, {"fixed", Domain::fixed}};

/// When the run ends: `evidence` checks the moving window while the load
/// travels and ends one fitted window after the transient left in it is
/// bounded below fem.steady_tol (docs/fem.md, "Stop on evidence"); `planned`
/// runs the planned travel; `auto` is `evidence` unless fem.travel or
/// histories are given, or a convergence study of tbeam's own runs it.
/// The planned travel is the bound either way.
enum class StopRule { automatic, evidence, planned };
inline constexpr Choice<StopRule> kStopRules[] = {{"auto", StopRule::automatic},
                                                  {"evidence", StopRule::evidence},
                                                  {"planned", StopRule::planned}};

/// How the run starts: `rest` from rest under a load ramped over fem.ramp;
/// `moving_frame` from the FE model's own moving-frame steady state
/// (moving_frame_start.hpp) under the full load; `auto` is `moving_frame`
/// when the run stops on evidence, which bounds what the start leaves, and
/// `rest` when it runs a planned travel (docs/fem.md, "The start").
enum class Start { automatic, rest, moving_frame };
inline constexpr Choice<Start> kStarts[] = {
    {"auto", Start::automatic}, {"rest", Start::rest}, {"moving_frame", Start::moving_frame}};

/// Test only: `linear_load_split` distributes the force linearly onto the
/// deflection DOFs; `load_at_rear_node` applies the whole force (and couple)
/// at the element's rear end node (the node behind the load: a position
/// truncated to the mesh, an O(h) bias that a tolerance at one mesh misses and
/// an order study catches); `load_at_nearest_node` at the nearer end node (a
/// load rounded to the mesh: its position error averages out over each
/// crossing, docs/verification.md, "Order verification"); `load_one_step_late`
/// gives Newmark's step the load of the step before (an integrator that lost
/// an order: an O(dt) delay; Newmark only); `foundation_damping_sign`
/// flips c_d in the FE model; `foundation_stiffness` makes k_s
/// kDefectStiffnessFactor times too stiff (a plausible input slip: Φ moves by
/// ~3/4 of it); `train_phase_sign` runs a train with every phase φ_i
/// negated, `train_load_dropped` without its last load (core/train.hpp; both
/// need a train they change). All exist to show that the gates catch real
/// errors; the CalculiX deck honours all but linear_load_split and the train's.
enum class Defect {
  none,
  linear_load_split,
  load_at_rear_node,
  load_at_nearest_node,
  load_one_step_late,
  foundation_damping_sign,
  foundation_stiffness,
  train_phase_sign,
  train_load_dropped
};
inline constexpr Choice<Defect> kDefects[] = {
    {"none", Defect::none},
    {"linear_load_split", Defect::linear_load_split},
    {"load_at_rear_node", Defect::load_at_rear_node},
    {"load_at_nearest_node", Defect::load_at_nearest_node},
    {"load_one_step_late", Defect::load_one_step_late},
    {"foundation_damping_sign", Defect::foundation_damping_sign},
    {"foundation_stiffness", Defect::foundation_stiffness},
    {"train_phase_sign", Defect::train_phase_sign},
    {"train_load_dropped", Defect::train_load_dropped}};
/// Defect::foundation_stiffness: k_s × 1.03.
inline constexpr double kDefectStiffnessFactor = kInputErrorFactor;

/// fem.defect_input (test only): the physical input (physical_input.hpp) the
/// FE run or the deck is given wrong, fem.defect_factor times its value; -1:
/// none. The names are the physical inputs' own.
inline constexpr Choice<int> kDefectInputs[] = {{"none", -1},
                                                {kPhysicalInputNames[0], 0},
                                                {kPhysicalInputNames[1], 1},
                                                {kPhysicalInputNames[2], 2},
                                                {kPhysicalInputNames[3], 3},
                                                {kPhysicalInputNames[4], 4},
                                                {kPhysicalInputNames[5], 5},
                                                {kPhysicalInputNames[6], 6},
                                                {kPhysicalInputNames[7], 7},
                                                {kPhysicalInputNames[8], 8},
                                                {kPhysicalInputNames[9], 9},
                                                {kPhysicalInputNames[10], 10}};
static_assert(std::size(kDefectInputs) == kPhysicalInputCount + 1);
/// fem.defect_factor's default: the error a case is asked to detect
/// (core/physical_input.hpp).
inline constexpr double kDefaultDefectFactor = kInputErrorFactor;

/// The case an FE run (or an exported deck) is built from: the case with
/// fem.defect_input times fem.defect_factor (the whole run is of that case:
/// plan, load, beam and moving frame); the case itself when it is "none".
struct FeCase {
  Model model;
  MovingLoad load;
};

/// The model an FE run (or an exported deck) is built from under `defect`:
/// c_d negated or k_s × kDefectStiffnessFactor; the model itself otherwise
/// (linear_load_split is in the load, not the model).
Model with_defect(Model model, Defect defect);

inline const char* to_string(Integrator x) {
  return choice_name(kIntegrators, x);
}
inline const char* to_string(IdaLinearSolver x) {
  return choice_name(kIdaLinearSolvers, x);
}
inline const char* to_string(Domain x) {
  return choice_name(kDomains, x);
}
inline const char* to_string(StopRule x) {
  return choice_name(kStopRules, x);
}
inline const char* to_string(Start x) {
  return choice_name(kStarts, x);
}
inline const char* to_string(Defect x) {
  return choice_name(kDefects, x);
}

/// Options of the FE run. The case keys' meaning, range and default are
/// declared in options_table(); NaN (kAuto) means "choose from the case".
struct FemOptions {
  double length = kAuto;
  double h = kAuto;
  double elements_per_wave = kAuto;  ///< 60 (order 1), kNodeSpacingsPerWave (orders ≥ 2)
  double absorb_length = kAuto;
  double absorb_strength = kAuto;
  Integrator integrator = Integrator::automatic;
  IdaLinearSolver ida_linear_solver = IdaLinearSolver::reduced;
  double rtol = 1e-5;
  double atol = kAuto;
  double dt = kAuto;
  double rho_inf = 1.0;
  double travel = kAuto;
  double ramp = kAuto;
  int periods = 2;
  /// The largest planned DOFs × steps of a run (docs/fem.md, "Measured basis
  /// of the planner's constants", gives what it costs and what the cases plan).
  double work_limit = 2e10;
  /// Samples must not be synchronous with node crossing (period h/v): if they
  /// are, the crossing ripple aliases into a bias of the fit (docs/fem.md,
  /// "Measured basis of the planner's constants").
  int samples_per_period = 0;
  double x1_min = -20.0, x1_max = 20.0, dx1 = 0.1;
  /// Width σ (in element sizes h) of the moving-frame filter that removes the
  /// mesh-scale wave trailing a fast load (wave_filter.hpp); 0: off.
  double wave_filter = 0.7;
  Domain domain = Domain::automatic;
  /// A moving beam's rear zone (behind the window: rear buffer and layer) in
  /// elements this many times fem.h; 0: automatic (the rear waves' element size
  /// over the window's, plan.hpp), 1: one element size throughout.
  int coarse_factor = 0;
  /// The element (tbeam/fem/element.hpp): 1 Friedman–Kosmatka (2 nodes), 2 or
  /// 3 Lagrange (3 or 4 nodes); 0: automatic (plan.hpp).
  int element_order = 0;
  Defect defect = Defect::none;
  int defect_input = -1;  ///< an index of physical_inputs(); -1: none
  double defect_factor = kDefaultDefectFactor;
  StopRule stop = StopRule::automatic;
  /// The stop on evidence: the bound on the transient left in Φ and Ψ,
  /// relative to their largest value over the checked points (M and V:
  /// kForceSteadyFactor times it); NaN: kDefaultSteadyTol, or in verify a
  /// hundredth of the smallest tolerance gated.
  double steady_tol = kAuto;
  Start start = Start::automatic;
  /// The steady field's level at the decay buffers' ends (docs/fem.md,
  /// "Buffers and layers"); NaN: probed on a moving beam (the shortest of
  /// 1e-1, 1e-2, 1e-3 whose window steady state is within the stop's bound of
  /// the kBufferLevel beam's; plan/buffer_probe.hpp), kBufferLevel otherwise.
  double buffer_level = kAuto;

  // Not case keys: set by commands.
  std::vector<double> history_x;   ///< fixed points whose w(t) is recorded
  std::vector<double> history_x1;  ///< moving-frame points whose w(t) is recorded
  /// Bench only: false runs IDA on SUNDIALS' own serial vector kernels
  /// instead of tbeam's compiled ones (nvector_kernels.hpp).
  bool ida_fast_vector_ops = true;
  /// Record (t, x, w, θ) of the nodes around the window at every sample time,
  /// in the FE-history format of interop/fe_history.hpp.
  bool export_history = false;
};

/// The case the FE run or the deck of options `o` is built from (FeCase).
FeCase with_input_error(const Model& md, const MovingLoad& L, const FemOptions& o);

/// The case keys fem.*: the one declaration of each.
const OptionTable<FemOptions>& options_table();

/// Throws InputError naming the first bad field ("fem.h", …) and its range:
/// each field against its declared range, then the rules that tie fields
/// together (the window).
void check(const FemOptions& o);

}  // namespace tbeam::fem
