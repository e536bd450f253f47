// The case keys fem.*, each declared once: range, unit, help, default.
#include "tbeam/fem/options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "plan/buffer_probe.hpp"
#include "plan/layers.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem {
namespace {

const Interval kPositive = Interval::open(0, INFINITY);

/// The planner's constants as the reference states them.
std::string num(double x) {
  return option_number_text(x);
}
/// 1/kDecayLevel as a power of ten ("1e4").
std::string decay_factor() {
  return fmt::format("1e{}", std::lround(-std::log10(kDecayLevel)));
}

/// planning::kProbeLevels as the reference states them ("1, 0.3, 0.1, 0.01, 0.001").
std::string probe_levels() {
  std::string out;
  for (double level : planning::kProbeLevels) out += (out.empty() ? "" : ", ") + num(level);
  return out;
}

OptionTable<FemOptions> make_table() {
  OptionTable<FemOptions> t;
  using O = FemOptions;
  t.number(keys::kFemLength, &O::length, kPositive, "m", "beam length",
           "window + decay buffers + absorbing layers + travel (docs/fem.md)");
  t.number(keys::kFemH, &O::h, kPositive, "m", "element size",
           fmt::format("the shortest moving-frame wavelength or decay length / {} (docs/fem.md)",
                       num(kElementsPerWave)));
  t.number(
      keys::kFemElementsPerWave, &O::elements_per_wave, Interval::closed(10, 1000), "",
      std::string("the automatic fem.h: this many elements (of order 1; node spacings for orders "
                  "2 and ") +
          fmt::format("3) per shortest moving-frame wavelength or decay length 2 pi/max|p|, "
                      "times (1 - {0}^2)/(1 - (v/c_shear)^2) above v = {0} c_shear, where the "
                      "element's error grows (its fourth root for orders 2 and 3; docs/fem.md)",
                      num(kSpeedAnchor)),
      fmt::format("{} for order 1 (keeps Phi within 0.1 % on the rail), {} for orders 2 "
                  "and 3",
                  num(kElementsPerWave), num(kNodeSpacingsPerWave)));
  t.number(keys::kFemAbsorbLength, &O::absorb_length, kPositive, "m", "absorbing layer at each end",
           "from the longest moving-frame wavelength (docs/fem.md)");
  t.number(
      keys::kFemAbsorbStrength, &O::absorb_strength, kPositive, "1/s",
      fmt::format("peak damping rate of the absorbing layers; at most {} x the automatic value",
                  num(planning::kMaxAbsorbFactor)),
      "8 ln(1e6) c_shear / absorb_length");
  t.choice(keys::kFemIntegrator, &O::integrator, kIntegrators,
           "time integrator: SUNDIALS IDA (BDF order <= 2, KLU) or Newmark (average "
           "acceleration, or generalized-alpha with fem.rho_inf < 1); \"auto\": Newmark (a "
           "planned step count, the lower error per second measured; IDA is the independent "
           "check, docs/fem.md)");
  t.choice(keys::kFemIdaLinearSolver, &O::ida_linear_solver, kIdaLinearSolvers,
           "IDA's Newton systems: velocities eliminated (n x n KLU) or the 2n x 2n Jacobian "
           "(SUNLinSol_KLU); same answer to round-off, \"reduced\" is faster");
  t.number(keys::kFemRtol, &O::rtol, Interval::closed_open(1e-12, 1), "",
           "IDA relative tolerance (IDA's error test cannot be met below ~100 eps)");
  t.number(keys::kFemAtol, &O::atol, kPositive, "m", "IDA absolute tolerance on the deflection",
           "rtol x the static deflection scale");
  t.number(keys::kFemDt, &O::dt, kPositive, "s",
           std::string("Newmark time step; a step coarser than the sample spacing interpolates the "
                       "samples ") +
               fmt::format("(cubic Hermite); at most travel/10 and T/2, at most {} steps",
                           num(kMaxSteps)),
           "min(T/64, h/(4v)), a whole number of steps per sample");
  t.number(keys::kFemRhoInf, &O::rho_inf, Interval::closed(0, 1), "",
           "Newmark as generalized-alpha (Chung-Hulbert): spectral radius at omega dt -> inf; "
           "1 = average acceleration, no numerical damping");
  t.number(keys::kFemTravel, &O::travel, kPositive, "m", "distance the load runs before sampling",
           fmt::format("ln({}) / (c_d/2m) x v (transients decayed to {})", decay_factor(),
                       num(kDecayLevel)));
  t.number(keys::kFemRamp, &O::ramp, kPositive, "s",
           "smooth-start duration (must end before sampling)", "travel / v / 4");
  t.integer(keys::kFemPeriods, &O::periods, 1, 1000, "load periods fitted");
  t.number(keys::kFemWorkLimit, &O::work_limit, Interval::open_closed(0, 1e14), "DOF-steps",
           "the largest planned DOFs x time steps of a run (measured 15-50 ns per DOF-step; "
           "2e10 is ~5-15 min on 2 cores)");
  t.integer(keys::kFemSamplesPerPeriod, &O::samples_per_period, 8, 4096, "samples per load period",
            0, "automatic: max(32, 16 per element crossing)");
  t.number(keys::kFemX1Min, &O::x1_min, Interval::open_closed(-INFINITY, 0), "m",
           "moving-frame window start (the window contains the load at x1 = 0)");
  t.number(keys::kFemX1Max, &O::x1_max, Interval::closed_open(0, INFINITY), "m",
           "moving-frame window end, > x1_min");
  t.number(keys::kFemDx1, &O::dx1, kPositive, "m",
           "moving-frame window step: x1 = 0 a grid point, 5 ... 1e5 points");
  t.number(keys::kFemWaveFilter, &O::wave_filter, Interval::closed(0, 2), "h",
           "width sigma, in element sizes, of the x1 filter (Gaussian, exact to second order) "
           "that removes the mesh-scale wave trailing a fast load; points within 4 sigma of the "
           "load are not filtered; 0 = off (docs/fem.md)");
  t.choice(keys::kFemDomain, &O::domain, kDomains,
           "the mesh: \"moving\" follows the load (elements dropped behind it and added at rest "
           "ahead, so the beam is as long as the window, its buffers and layers), \"fixed\" is "
           "one beam the load crosses; \"auto\": moving, fixed when the load stands still, "
           "fixed-point histories are asked for or fem.length is given (docs/fem.md)");
  t.integer(keys::kFemCoarseFactor, &O::coarse_factor, 1, 64,
            "a moving beam's rear zone (its rear buffer and layer, behind the window, where "
            "only the rear's longer waves live) in elements this many times fem.h; 1: one "
            "element size throughout",
            0,
            "automatic: the rear waves' fem.elements_per_wave size over the window's, rounded "
            "down (1 at low speed; docs/fem.md)");
  t.integer(
      keys::kFemElementOrder, &O::element_order, 1, 3,
      "the element: 1 = two-node Friedman-Kosmatka (exact static stiffness; error falls "
      "as h^2), 2 or 3 = three- or four-node Lagrange (error falls as h^4 or h^6); fem.h "
      "is the element's length, which spans element_order node spacings",
      0,
      fmt::format("automatic: 2 above v = {} c_shear, 1 below (docs/fem.md)", num(kOrderAnchor)));
  t.choice(keys::kFemDefect, &O::defect, kDefects,
           "test only: a deliberate FE error that the gate must catch");
  t.choice(keys::kFemDefectInput, &O::defect_input, kDefectInputs,
           "test only: the physical input the FE run (or the exported deck) is given "
           "fem.defect_factor times its value, the rest of the case unchanged (EI through E, "
           "k'AG through k'; an input that is 0 is refused; docs/verification.md, \"What a "
           "case can detect\")");
  t.number(keys::kFemDefectFactor, &O::defect_factor, Interval::closed(0.5, 2.0), "",
           "test only: the factor of fem.defect_input's error (not 1; only with "
           "fem.defect_input)");
  t.choice(keys::kFemStop, &O::stop, kStopRules,
           "when the run ends: \"evidence\" checks the moving window as the load travels and "
           "ends one fitted window after the transient left is bounded below fem.steady_tol; "
           "\"planned\" runs the planned travel (the bound either way); \"auto\": evidence, "
           "planned when fem.travel or histories are given and in convergence studies of "
           "tbeam's own runs (docs/fem.md, \"Stop on evidence\")");
  t.number(keys::kFemSteadyTol, &O::steady_tol, Interval::closed(1e-8, 0.1), "",
           fmt::format("the stop on evidence: the bound on the start-up transient left in Phi and "
                       "Psi, relative to their largest value over the window (M, V: {} x)",
                       num(kForceSteadyFactor)),
           "1e-4; in verify a hundredth of the smallest tolerance gated");
  t.choice(keys::kFemStart, &O::start, kStarts,
           "how the run starts: \"rest\" from rest under a load ramped over fem.ramp; "
           "\"moving_frame\" from the FE model's own moving-frame steady state (finite "
           "differences in x on its mesh, nothing from the closed form) under the full load; "
           "\"auto\": moving_frame when the run stops on evidence, rest when it runs a "
           "planned travel (docs/fem.md, \"The start\")");
  t.number(keys::kFemBufferLevel, &O::buffer_level, Interval::closed(1e-12, 1.0), "",
           "the steady field's level, at its slowest decay, at the ends of the decay buffers "
           "between the loads and the absorbing layers (a buffer is ln(1/level) decay lengths)",
           fmt::format("a moving beam's probed: the shortest of {} whose FE moving-frame "
                       "steady state in the window is within the stop's bound of the {} beam's; "
                       "{} otherwise (docs/fem.md)",
                       probe_levels(), num(kBufferLevel), num(kBufferLevel)));
  return t;
}

}  // namespace

FeCase with_input_error(const Model& md, const MovingLoad& L, const FemOptions& o) {
  FeCase fe{md, L};
  if (o.defect_input >= 0)
    scale_physical_input(fe.model, fe.load, static_cast<std::size_t>(o.defect_input),
                         o.defect_factor);
  return fe;
}

Model with_defect(Model model, Defect defect) {
  if (defect == Defect::foundation_damping_sign) model.cd = -model.cd;  // test only: a wrong sign
  if (defect == Defect::foundation_stiffness) model.ks *= kDefectStiffnessFactor;
  return model;
}

const OptionTable<FemOptions>& options_table() {
  static const OptionTable<FemOptions> table = make_table();
  return table;
}

}  // namespace tbeam::fem
