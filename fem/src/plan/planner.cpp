// plan(): the sequence of the planner's choices, each a rule of fem/src/plan/
// that returns its value and what it says (docs/fem.md, "The planner's rules").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "buffer_probe.hpp"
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
    std::vector<double> offsets;
    for (const TrainLoad& l : b.train) offsets.push_back(l.offset);
    if (offsets.empty()) offsets.push_back(0.0);
    // a graded beam's junction behind the window's rear edge (or the rearmost load)
    const double rear = std::min(o.x1_min, *std::min_element(offsets.begin(), offsets.end()));
    const double junction =
        b.coarse_length > 0 && b.shift_elements > 0 ? b.x_start + rear - b.coarse_length : 0.0;
    auto checks =
        steady_checks(o, md, L, c, samples, grid, start.value == Start::moving_frame ? 0.0 : b.ramp,
                      b.h, offsets, junction);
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

namespace {

/// The train the FE runs: the case's, or (fem.defect, test only) with every
/// phase negated or its last load dropped; InputError naming fem.defect when
/// the defect would change nothing.
LoadTrain with_train_defect(Defect defect, const LoadTrain& train) {
  if (defect != Defect::train_phase_sign && defect != Defect::train_load_dropped) return train;
  LoadTrain t = train;
  if (defect == Defect::train_load_dropped) {
    if (t.loads.size() < 2)
      throw InputError(keys::kFemDefect,
                       "\"train_load_dropped\" needs a train of two loads or more (load.offsets)");
    t.loads.pop_back();
    return t;
  }
  bool changed = false;
  for (auto& l : t.loads) {
    changed = changed || l.phase != 0.0;
    l.phase = -l.phase;
  }
  if (!changed)
    throw InputError(keys::kFemDefect,
                     "\"train_phase_sign\" needs a train with a phase that is not 0 (load.phases)");
  return t;
}

/// Capping the planned end at fem.work_limit: at most this many re-plans,
/// each aiming this share of the limit (the DOFs move a little with the
/// travel, a moving domain's shift by whole elements).
constexpr int kWorkCapIterations = 6;
constexpr double kWorkCapMargin = 0.97;

/// What the plan fixes before the travel: the element, its size, the
/// lengths around the window and the absorbing layers.
struct Frame {
  int order = 1;
  double h = 0.0, hn = 0.0, front = 0.0, rear = 0.0, La = 0.0, a_max = 0.0;
};

/// A run planned for one travel: the setup, the beam's element count and
/// length (for the size check), and what the planner said.
struct Sized {
  FemSetup s;
  double elements = 0.0, length = 0.0;
  PlanLog log;
  std::string cap_refused;  ///< why the planned end could not be brought within fem.work_limit
};

/// The buffer behind (or ahead of) the window and a train's rearmost (or
/// foremost) load `extent` m from x1 = 0, to `level`: the window's, or the
/// load's own decay buffer beyond that load, whichever reaches further.
double train_buffer(double decay, double window_edge, double extent, const char* side, double level,
                    PlanLog& log) {
  const double window = take(buffer_length(decay, window_edge, side, level), log);
  if (!(extent > 0.0)) return window;
  PlanLog quiet;  // the same rule said once
  return std::max(window, extent + take(buffer_length(decay, 0.0, side, level), quiet));
}

/// Both buffers to `level`.
Buffers buffers_at(const FemOptions& o, const Scales& c, const LoadTrain& train, double level,
                   PlanLog& log) {
  return {level, train_buffer(c.decay_front, o.x1_max, train.max_offset(), "front", level, log),
          train_buffer(c.decay_rear, -o.x1_min, -train.min_offset(), "rear", level, log)};
}

Frame plan_frame(const FemOptions& o, const Scales& c, double T, double v, const LoadTrain& train,
                 PlanLog& log) {
  Frame f;
  f.order = take(element_order(o, c), log);
  f.h = take(element_size(o, c, f.order, o.periods * T * v), log);
  f.hn = f.h / f.order;  // the node spacing: what the load crosses
  const Buffers b =
      buffers_at(o, c, train, std::isnan(o.buffer_level) ? kBufferLevel : o.buffer_level, log);
  f.front = b.front;
  f.rear = b.rear;
  f.La = take(absorb_length(o, c), log);
  return f;
}

/// fem.buffer_level = auto on a moving beam: the buffers the probe takes
/// (buffer_probe.hpp) on `run`'s element, layers and loads, into `f`; noted.
ProbedBuffers probe_frame_buffers(const FemOptions& o, const Model& md, const Scales& c,
                                  const MovingLoad& L, const LoadTrain& train, const Sized& run,
                                  Frame& f, PlanLog& log) {
  PlanLog quiet;  // the buffers' own rule was said for the reference
  std::vector<Buffers> candidates;
  for (double level : kProbeLevels) candidates.push_back(buffers_at(o, c, train, level, quiet));
  const ProbedBuffers p = take(probe_buffers(with_defect(md, o.defect), L, o, run.s.layout,
                                             Buffers{kBufferLevel, f.front, f.rear}, candidates),
                               log);
  f.front = p.taken.front;
  f.rear = p.taken.rear;
  return p;
}

/// The run for a travel of `t_travel` [s]: its time grid, the beam (fixed or
/// moving, graded), when it stops and how it starts. `log` is what was said
/// before; the result's log adds this travel's entries.
Sized plan_travel(const FemOptions& o, const Model& md, const MovingLoad& L, const Scales& c,
                  double T, const Frame& f, const LoadTrain& train, double t_travel, PlanLog log) {
  const Sampling samples = take(sampling(o, L, f.hn, T), log);
  const double dt = take(time_step(o, md, L, c, f.order, f.hn, T), log);
  check_time_step(o, md, L.v, dt, t_travel, samples.window_time, T);
  const TimeGrid grid = take(time_grid(o, dt, t_travel, samples), log);
  check_ramp_and_export(o, f.hn, samples.samples, grid.t_sample);
  // The beam: fixed or moving (a moving one shifts by whole coarse elements), graded, its length.
  const double h = f.h;
  const double x_start = f.La + f.rear;
  // The coarse zone lies behind every load, not only behind the window.
  FemOptions behind = o;
  behind.x1_min = std::min(o.x1_min, train.min_offset());
  const Grading zone = graded_zone(behind, c, h, x_start);
  const int shift =
      take(domain_shift(o, L, h, L.v * grid.t_end, zone.length > 0 ? zone.factor : 1), log);
  const bool moving = shift > 0;
  const Grading graded = take(grading(behind, zone, moving, h, x_start), log);
  const double La_front = take(front_absorb_length(o, md, L, c, f.La, moving), log);
  // A moving beam carries the load across one shift length (plus one element:
  // Newmark shifts at the first step past the crossing, up to v dt late).
  const double run = moving ? (shift + 1) * h : L.v * grid.t_end;
  Sized out;
  out.length = beam_length(o, f.La, La_front, f.rear, f.front, run);
  out.elements = std::ceil(out.length / h - 1e-9);

  FemSetup& s = out.s;
  s.integrator = o.integrator;
  // a train's scale: its loads' together, Σ|s_i| the single load's (linear)
  double weight = train.single() ? 1.0 : 0.0;
  for (const TrainLoad& l : train.loads) weight += std::abs(l.scale);
  s.deflection_scale = train.single() ? deflection_scale(md, L) : weight * deflection_scale(md, L);
  s.samples_per_period = samples.samples_per_period;
  s.sample_dt = samples.sample_dt;
  s.dt = grid.dt;
  s.t_sample = grid.t_sample;
  s.t_end = grid.t_end;
  s.travel_speed = L.v;
  BeamLayout& b = s.layout;
  b.h = h;
  b.element_order = f.order;
  b.absorb_length = f.La;
  if (La_front < f.La) b.absorb_length_front = La_front;
  b.absorb_strength = f.a_max;
  b.ramp = ramp_time(o, t_travel);
  b.linear_load_split = o.defect == Defect::linear_load_split;
  b.load_snap = o.defect == Defect::load_at_rear_node      ? LoadSnap::rear_node
                : o.defect == Defect::load_at_nearest_node ? LoadSnap::nearest_node
                                                           : LoadSnap::none;
  b.x_start = x_start;
  b.train = train.loads;
  b.shift_elements = shift;
  b.coarse_factor = graded.factor;
  b.coarse_length = graded.length;
  b.length = out.elements * h;
  // When the run ends: on evidence of its checks, or at the planned end (the bound).
  resolve_stop_and_start(o, md, L, c, samples, grid, s, log);
  out.log = std::move(log);
  return out;
}

double work_of(const Sized& r) {
  return 2.0 * static_cast<double>(layout_nodes(r.s.layout)) * (r.s.t_end / r.s.dt);
}

/// A run that stops on evidence, planned past fem.work_limit by the travel
/// rule, has its planned end brought within the limit: the travel rule's
/// bound assumes a transient from rest, the stop on evidence ends when the
/// run is steady, and a run not steady by the capped end cannot be judged
/// (run_moving_load says so). Travel given (fem.travel), or no travel that
/// keeps a check within the limit: `full` as planned, refused by the size check.
Sized capped_to_work_limit(const FemOptions& o, const Model& md, const MovingLoad& L,
                           const Scales& c, double T, const Frame& f, const LoadTrain& train,
                           double t_travel, const PlanLog& before, Sized full) {
  if (full.s.stop != StopRule::evidence || !std::isnan(o.travel) || work_of(full) <= o.work_limit)
    return full;
  double t = t_travel, work = work_of(full);
  for (int i = 0; i < kWorkCapIterations; ++i) {
    // Steps grow with the travel, DOFs little with it: scale and check again.
    t *= kWorkCapMargin * o.work_limit / work;
    Sized next;
    try {
      next = plan_travel(o, md, L, c, T, f, train, t, before);
    } catch (const InputError&) {
      full.cap_refused = "a planned end within it is too short a travel to plan";
      return full;
    }
    if (next.s.stop != StopRule::evidence) {
      full.cap_refused = fmt::format(
          "a planned end within it ({:.4g} s) leaves the stop on evidence too few checks to "
          "judge (a stop needs three checks, {:.4g} s apart: an eighth of ln 2/sigma or a fitted "
          "window and a sample, whichever is longer{})",
          next.s.t_sample,
          least_check_spacing(full.s.checks, std::max(full.s.sample_dt, full.s.dt)),
          full.s.checks.earliest_pass > 0
              ? fmt::format("; and none passes before {:.4g} s, when a start-up wave reflected "
                            "at the graded beam's junction has come back and a lag passed",
                            full.s.checks.earliest_pass)
              : std::string());
      return full;
    }
    if (work_of(next) <= o.work_limit) {
      next.s.work_capped = true;
      next.s.rule_t_sample = full.s.t_sample;
      next.log.note(keys::kFemWorkLimit,
                    fmt::format("the planned end brought within fem.work_limit = {:g}: {:.4g} s "
                                "of the travel rule's {:.4g} s; a run not steady on evidence by "
                                "then cannot be judged",
                                o.work_limit, next.s.t_sample, full.s.t_sample));
      return next;
    }
    work = work_of(next);  // the next scaling from this one's work
  }
  return full;
}

/// The work [DOF-steps] of a run that stops at the first check that may
/// pass (the third, not before SteadyChecks::earliest_pass), to the end of
/// the final window after it; the planned work when there is none.
double earliest_stop_work(const Sized& r) {
  const SteadyChecks& k = r.s.checks;
  if (r.s.stop != StopRule::evidence || k.starts.size() < 3) return work_of(r);
  const auto first = std::find_if(k.starts.begin() + 2, k.starts.end(),
                                  [&k](double t0) { return t0 >= k.earliest_pass; });
  if (first == k.starts.end()) return work_of(r);
  return 2.0 * static_cast<double>(layout_nodes(r.s.layout)) * ((*first + 2 * k.window) / r.s.dt);
}

/// A graded beam's stop cannot pass before a start-up wave reflected at its
/// junction is back (SteadyChecks::earliest_pass); a uniform beam has no
/// junction. The automatic grading gives way to the uniform beam where that
/// one fits fem.work_limit and either the graded one cannot stop within it
/// or the uniform one's earliest stop takes less work (noted).
void graded_or_uniform(FemOptions& o, const Model& md, const MovingLoad& L, const Scales& c,
                       double T, const Frame& f, const LoadTrain& train, double t_travel,
                       const PlanLog& before, Sized& run) {
  FemOptions u = o;
  u.coarse_factor = 1;
  Sized uniform;
  try {
    uniform = capped_to_work_limit(u, md, L, c, T, f, train, t_travel, before,
                                   plan_travel(u, md, L, c, T, f, train, t_travel, before));
  } catch (const InputError&) {
    return;  // the graded plan stands
  }
  if (!uniform.cap_refused.empty() || uniform.s.stop != StopRule::evidence ||
      !(work_of(uniform) <= o.work_limit))
    return;
  const bool refused = !run.cap_refused.empty();
  const double share = earliest_stop_work(uniform) / earliest_stop_work(run);
  if (!refused && !(share < 1.0)) return;
  uniform.log.note(
      keys::kFemCoarseFactor,
      fmt::format("fem.coarse_factor = 1 (auto): graded, no check could pass before {:.4g} s, "
                  "when a start-up wave reflected at the junction is back and a lag passed; {}",
                  run.s.checks.earliest_pass,
                  refused ? std::string("that leaves too few checks within fem.work_limit, and "
                                        "a uniform beam has no junction")
                          : fmt::format("a uniform beam has no junction, and its earliest stop "
                                        "takes {:.2g} of the graded beam's work",
                                        share)));
  run = std::move(uniform);
  o = u;
}

}  // namespace

FemSetup plan(const Model& case_model, const MovingLoad& case_load, const FemOptions& options) {
  return plan(case_model, case_load, options, LoadTrain{});
}

FemSetup plan(const Model& case_model, const MovingLoad& case_load, const FemOptions& options,
              const LoadTrain& train) {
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
  const double T = L.omega > 0 ? 2 * M_PI / L.omega : 0.0;
  const LoadTrain fe_train = with_train_defect(o.defect, train);
  Frame f = plan_frame(o, c, T, L.v, fe_train, log);
  f.a_max = take(absorb_strength(o, md, f.La), log);
  const double t_travel = take(travel_time(o, md, L), log);
  Sized run = capped_to_work_limit(o, md, L, c, T, f, fe_train, t_travel, log,
                                   plan_travel(o, md, L, c, T, f, fe_train, t_travel, log));
  ProbedBuffers buffers{
      {std::isnan(o.buffer_level) ? kBufferLevel : o.buffer_level, f.front, f.rear},
      {NAN, NAN, NAN, NAN}};
  if (std::isnan(o.buffer_level) && run.s.layout.shift_elements > 0) {
    buffers = probe_frame_buffers(o, md, c, L, fe_train, run, f, log);
    run = capped_to_work_limit(o, md, L, c, T, f, fe_train, t_travel, log,
                               plan_travel(o, md, L, c, T, f, fe_train, t_travel, log));
  }
  if (run.s.checks.earliest_pass > 0 && o.coarse_factor == 0)
    graded_or_uniform(o, md, L, c, T, f, fe_train, t_travel, log, run);
  FemSetup s = std::move(run.s);
  s.buffer_front = f.front;
  s.buffer_rear = f.rear;
  s.buffer_level = buffers.taken.level;
  s.buffer_probe = buffers.difference;
  check_size_and_work(o, run.elements, run.length, s.layout, s.t_end, s.dt, run.cap_refused);
  s.work = planned_work(s, o);
  run.log.append(long_run_warning(s));
  s.notes = run.log.texts(PlanEntryKind::note);
  s.warnings = run.log.texts(PlanEntryKind::warning);
  s.log = std::move(run.log);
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
