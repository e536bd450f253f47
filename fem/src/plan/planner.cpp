// plan(): the sequence of the planner's choices, each a rule of fem/src/plan/
// that returns its value and what it says (docs/fem.md, "The planner's rules").
#include <fmt/format.h>

#include <cmath>

#include "layers.hpp"
#include "limits.hpp"
#include "mesh.hpp"
#include "scales.hpp"
#include "tbeam/fem/cost.hpp"
#include "tbeam/fem/plan.hpp"
#include "time_rules.hpp"

namespace tbeam::fem {

using namespace planning;

namespace {

/// The integrator that runs: the one asked for, or for "auto" Newmark (noted;
/// docs/fem.md, "Integrator").
Decided<Integrator> chosen_integrator(const FemOptions& o) {
  if (o.integrator != Integrator::automatic) return {o.integrator, {}};
  Decided<Integrator> d{Integrator::newmark, {}};
  d.log.note(keys::kFemIntegrator,
             "fem.integrator = \"newmark\" (auto): a planned step count, the moving domain's "
             "shift at no cost, and the lower error per second on the paper's rail (docs/fem.md)");
  return d;
}

/// The warning of a run predicted longer than kLongRunSeconds.
PlanLog long_run_warning(const FemSetup& s) {
  PlanLog log;
  const PlannedWork& work = s.work;
  if (work.predicted_seconds > kLongRunSeconds)
    log.warn(
        keys::kFemWorkLimit,
        fmt::format(
            "a long run: predicted ~{:.0f} s of FE time to the planned end ({:.0f} "
            "DOFs × ~{:.3g} steps, {}; the cost model of docs/fem.md){}",
            work.predicted_seconds, work.dofs, work.steps, to_string(s.integrator),
            s.stop == StopRule::evidence ? ", the bound of a run that stops on evidence" : ""));
  return log;
}

/// The case with fem.defect_input wrong must still be one tbeam can run:
/// InputError naming fem.defect_factor otherwise.
void validate_input_error(const Model& md, const MovingLoad& L) {
  try {
    validate(md, L);
  } catch (const InputError& e) {
    throw InputError(keys::kFemDefectFactor,
                     fmt::format("the case with fem.defect_input wrong is not one tbeam can run "
                                 "({})",
                                 e.what()));
  }
}

/// When the run ends and how it starts (the start follows the stop, the
/// checks follow the start's ramp): a stop on evidence with no check to
/// judge is the planned end, and the start is then resolved for it.
void resolve_stop_and_start(const FemOptions& o, const Model& md, const MovingLoad& L,
                            const Scales& c, const Sampling& samples, const TimeGrid& grid,
                            FemSetup& s, PlanLog& log) {
  BeamLayout& b = s.layout;
  s.stop = take(stop_rule(o, md, samples), log);
  if (s.stop == StopRule::evidence) {
    auto start = start_rule(o, s.stop);
    auto checks = steady_checks(o, md, L, c, samples, grid,
                                start.value == Start::moving_frame ? 0.0 : b.ramp, b.h);
    if (!checks.value.starts.empty()) {
      s.start = take(std::move(start), log);
      if (s.start == Start::moving_frame) b.ramp = 0.0;  // the full load from the steady start
      s.checks = take(std::move(checks), log);
      return;
    }
    log.append(checks.log);  // why there is none
    s.stop = StopRule::planned;
  }
  s.start = take(start_rule(o, s.stop), log);
  if (s.start == Start::moving_frame) b.ramp = 0.0;
}

}  // namespace

void check_input_error(const Model& md, const MovingLoad& L, const FemOptions& o) {
  if (o.defect_input < 0) {
    if (o.defect_factor != kDefaultDefectFactor)
      throw InputError(keys::kFemDefectFactor,
                       "is the factor of fem.defect_input's error: give fem.defect_input too");
    return;
  }
  const auto i = static_cast<std::size_t>(o.defect_input);
  if (physical_input_value(md, L, i) == 0.0)
    throw InputError(keys::kFemDefectInput,
                     fmt::format("\"{}\" is 0 in this case: it has no relative error (allowed: "
                                 "an input that is not 0, or \"none\")",
                                 physical_inputs()[i].name));
  if (o.defect_factor == 1.0)
    throw InputError(keys::kFemDefectFactor,
                     "1 makes no error: allowed [0.5, 2] but not 1 (or fem.defect_input = "
                     "\"none\")");
}

FemSetup plan(const Model& case_model, const MovingLoad& case_load, const FemOptions& options) {
  validate(case_model, case_load);
  check(options);
  check_input_error(case_model, case_load, options);
  // The run is planned for the case it is built from (fem.defect_input: the case with one input
  // wrong).
  const FeCase fe = with_input_error(case_model, case_load, options);
  const Model& md = fe.model;
  const MovingLoad& L = fe.load;
  if (options.defect_input >= 0) validate_input_error(md, L);
  PlanLog log;
  FemOptions o = options;
  o.integrator = take(chosen_integrator(options), log);
  if (o.defect == Defect::load_one_step_late && o.integrator != Integrator::newmark)
    throw InputError(keys::kFemDefect,
                     "\"load_one_step_late\" delays Newmark's load by one "
                     "step: it needs fem.integrator = \"newmark\"");
  const Scales c = wave_scales(md, L);
  const double deflection = deflection_scale(md, L);
  const double T = L.omega > 0 ? 2 * M_PI / L.omega : 0.0;
  // The mesh and the lengths around the window.
  const int order = take(element_order(o, c), log);
  const double h = take(element_size(o, c, order, o.periods * T * L.v), log);
  const double hn = h / order;  // the node spacing: what the load crosses
  const double front = take(buffer_length(c.decay_front, o.x1_max, "front"), log);
  const double rear = take(buffer_length(c.decay_rear, -o.x1_min, "rear"), log);
  const double La = take(absorb_length(o, c), log);
  const double a_max = take(absorb_strength(o, md, La), log);
  // The time grid.
  const double t_travel = take(travel_time(o, md, L), log);
  const Sampling samples = take(sampling(o, L, hn, T), log);
  const double dt = take(time_step(o, md, L, c, order, hn, T), log);
  check_time_step(o, md, L.v, dt, t_travel, samples.window_time, T);
  const TimeGrid grid = take(time_grid(o, dt, t_travel, samples), log);
  check_ramp_and_export(o, hn, samples.samples, grid.t_sample);
  // The beam: fixed or moving (a moving one shifts by whole coarse elements), graded, its length.
  const double x_start = La + rear;
  const Grading zone = graded_zone(o, c, h, x_start);
  const int shift =
      take(domain_shift(o, L, h, L.v * grid.t_end, zone.length > 0 ? zone.factor : 1), log);
  const bool moving = shift > 0;
  const Grading graded = take(grading(o, zone, moving, h, x_start), log);
  const double La_front = take(front_absorb_length(o, md, L, c, La, moving), log);
  // A moving beam carries the load across one shift length (plus one element:
  // Newmark shifts at the first step past the crossing, up to v dt late).
  const double run = moving ? (shift + 1) * h : L.v * grid.t_end;
  const double length = beam_length(o, La, La_front, rear, front, run);
  const double elements = std::ceil(length / h - 1e-9);

  FemSetup s;
  s.integrator = o.integrator;
  s.deflection_scale = deflection;
  s.samples_per_period = samples.samples_per_period;
  s.sample_dt = samples.sample_dt;
  s.dt = grid.dt;
  s.t_sample = grid.t_sample;
  s.t_end = grid.t_end;
  s.travel_speed = L.v;
  BeamLayout& b = s.layout;
  b.h = h;
  b.element_order = order;
  b.absorb_length = La;
  if (La_front < La) b.absorb_length_front = La_front;
  b.absorb_strength = a_max;
  b.ramp = ramp_time(o, t_travel);
  b.linear_load_split = o.defect == Defect::linear_load_split;
  b.load_snap = o.defect == Defect::load_at_rear_node      ? LoadSnap::rear_node
                : o.defect == Defect::load_at_nearest_node ? LoadSnap::nearest_node
                                                           : LoadSnap::none;
  b.x_start = x_start;
  b.shift_elements = shift;
  b.coarse_factor = graded.factor;
  b.coarse_length = graded.length;
  b.length = elements * h;
  // When the run ends: on evidence of its checks, or at the planned end (the bound).
  resolve_stop_and_start(o, md, L, c, samples, grid, s, log);
  check_size_and_work(o, elements, length, b, s.t_end, s.dt);
  s.work = planned_work(s, o);
  log.append(long_run_warning(s));
  s.notes = log.texts(PlanEntryKind::note);
  s.warnings = log.texts(PlanEntryKind::warning);
  s.log = std::move(log);
  return s;
}

PlannedWork planned_work(const FemSetup& s, const FemOptions& o) {
  PlannedWork w;
  w.dofs = 2.0 * static_cast<double>(layout_nodes(s.layout));
  w.steps = s.dt > 0 ? s.t_end / s.dt : 0.0;
  w.predicted_seconds = planned_cost(s, o).total();
  return w;
}

}  // namespace tbeam::fem
