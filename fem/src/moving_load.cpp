// The run of a plan: the beam built, integrated through the plan's output
// times by the integrator it names, the steady state fitted and checked.
#include "tbeam/fem/moving_load.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <memory>

#include "drivers.hpp"
#include "observer.hpp"
#include "plan/time_rules.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::fem {
namespace {

/// A run that took no step or whose steady state is not finite is numerical
/// trouble, reported with context — never handed on as NaN.
void check_result(const FemResult& r, const MovingLoad& L) {
  const auto& st = r.stats;
  if (st.steps <= 0)
    throw NumericalError(fmt::format(
        "the FE run ({}, {} DOFs) took no time step up to t = {} s: nothing was integrated",
        to_string(st.integrator), st.dofs, r.setup.t_end));
  static const char* names[4] = {"Phi", "Psi", "M", "V"};
  for (const auto& p : r.points) {
    const std::complex<double> q[4] = {p.Phi, p.Psi, p.M, p.V};
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(q[k].real()) || !std::isfinite(q[k].imag()))
        throw NumericalError(fmt::format(
            "the FE steady state is not finite ({} = {}{:+}i at x1 = {} m) after {} {} steps "
            "(v = {} m/s, omega = {} rad/s, h = {} m, {} DOFs): the run overflowed",
            names[k], q[k].real(), q[k].imag(), p.x1, st.steps, to_string(st.integrator), L.v,
            L.omega, r.setup.layout.h, st.dofs));
  }
}

/// A run whose planned end was brought within fem.work_limit and that did
/// not stop on evidence by then: its steady state is not known to be one
/// (NotSteadyRun, with the run).
void check_steady_within_work_limit(FemResult& r, const FemOptions& o) {
  const FemSetup& s = r.setup;
  if (!s.work_capped || r.steady.on_evidence) return;
  const auto& b = r.steady.bound;
  const double v = s.travel_speed;
  std::string message = fmt::format(
      "fem.work_limit: the FE run was not steady on evidence by its end, brought within "
      "fem.work_limit = {:g} ({:.4g} m of travel to sampling, the travel rule's {:.4g} m): {} "
      "(fem.steady_tol {:g}); raise fem.work_limit to run further",
      o.work_limit, v * s.t_sample, v * s.rule_t_sample,
      r.steady.checks > 0
          ? fmt::format("the last of {} checks bounds the transient left at Phi {:.2g}, Psi "
                        "{:.2g}, M {:.2g}, V {:.2g}",
                        r.steady.checks, b[0], b[1], b[2], b[3])
          : std::string("no check was judged"),
      s.checks.tol);
  throw NotSteadyRun(message, std::move(r));
}

}  // namespace

FemResult run_moving_load(const Model& case_model, const MovingLoad& case_load, const FemOptions& o,
                          const FemSetup& planned, ProgressSink* sink) {
  FemResult res;
  res.setup = planned;
  const FemSetup& s = res.setup;
  // The whole run, its moving frame included, is of the case it is built from (FeCase).
  const FeCase fe = with_input_error(case_model, case_load, o);
  const Model& md = fe.model;
  const MovingLoad& L = fe.load;
  FeBeam beam(with_defect(md, o.defect), L, s.layout);
  res.stats.dofs = beam.dofs();
  res.stats.integrator = s.integrator;
  const std::vector<double> outputs = planning::output_times(o, s);
  Observer observe(md, L, o, s, beam, res.history);
  const auto start = std::chrono::steady_clock::now();
  if (sink) sink->begin(outputs.back());
  const Progress progress = [sink](double t) {
    if (sink) sink->report(t);
  };
  std::unique_ptr<InitialState> initial;  // null: from rest
  if (s.start == Start::moving_frame)
    initial = std::make_unique<InitialState>(moving_frame_start(beam));
  if (s.integrator == Integrator::newmark)
    run_newmark(beam, o, s, outputs, initial.get(), observe, progress, res.stats);
  else
    run_ida(beam, md, o, s, outputs, initial.get(), observe, progress, res.stats);
  if (sink) sink->end();
  res.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  res.points = observe.steady_state();
  res.steady = observe.stop();
  res.predicted =
      predicted_cost(s, o, res.steady.window_start, static_cast<double>(res.stats.steps));
  // The fit is of one whole window, the one reported: never of fewer samples, or of two.
  const std::size_t planned_samples =
      s.sample_dt > 0 ? static_cast<std::size_t>(o.periods) * s.samples_per_period : 1;
  if (observe.final_samples() != planned_samples)
    throw NumericalError(fmt::format(
        "the FE steady state was fitted from {} samples, not the window's {} (stop {}, window "
        "from {} s): the run's outputs did not fall as planned",
        observe.final_samples(), planned_samples,
        res.steady.on_evidence ? "on evidence" : "at the planned end", res.steady.window_start));
  check_result(res, L);
  check_steady_within_work_limit(res, o);
  return res;
}

FemResult run_moving_load(const Model& md, const MovingLoad& L, const FemOptions& o) {
  return run_moving_load(md, L, o, plan(md, L, o), nullptr);
}

}  // namespace tbeam::fem
