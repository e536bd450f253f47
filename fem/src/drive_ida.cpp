#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "drivers.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/first_order.hpp"
#include "tbeam/fem/ida_solver.hpp"

namespace tbeam::fem {
namespace {

/// y = (u, u̇) and y' = (u̇, ü) at t = 0 from `start`: ü = M⁻¹ (f(0) − C u̇ − K u).
void consistent_start(const FeBeam& beam, const InitialState& start, std::vector<double>& y,
                      std::vector<double>& yp) {
  const int n = beam.dofs();
  Vector f;
  beam.load_vector(0.0, f);
  const Eigen::SimplicialLDLT<SparseMatrix> mass(beam.M());
  const Vector a = mass.solve(f - beam.C() * start.v - beam.K() * start.u);
  std::copy(start.u.data(), start.u.data() + n, y.begin());
  std::copy(start.v.data(), start.v.data() + n, y.begin() + n);
  std::copy(start.v.data(), start.v.data() + n, yp.begin());
  std::copy(a.data(), a.data() + n, yp.begin() + n);
}

/// IDA from rest (or `start`) over `outputs`. A moving beam is integrated shift by shift:
/// IDA stops at each shift time, the state (u, u̇ and their derivatives) is
/// shifted, and IDA restarts there (IDAReInit, order 1, the last step size).
void integrate_ida(IdaSolver& solver, FeBeam& beam, const std::vector<double>& outputs,
                   const InitialState* start, Observer& observe, const Progress& progress,
                   FemStats& stats) {
  const int n = beam.dofs();
  std::vector<double> y(2 * static_cast<std::size_t>(n), 0.0), yp(y.size(), 0.0), segment;
  if (start) consistent_start(beam, *start, y, yp);
  double t0 = 0.0, step = 0.0;
  std::size_t next = 0;
  while (next < outputs.size()) {
    double due = beam.next_shift_time(t0);
    segment.clear();
    while (next < outputs.size() && outputs[next] <= due * (1 + 1e-12))
      segment.push_back(outputs[next++]);
    const bool shifts = next < outputs.size();  // the run goes on past this shift
    const std::size_t observed = segment.size();
    if (shifts && (segment.empty() || segment.back() < due)) segment.push_back(due);
    std::size_t k = 0;
    const IdaStats st = solver.solve(
        t0, y, yp, segment,
        [&](double t, const double* yt, const double* ypt) {
          if (k++ < observed) observe(t, yt);
          progress(t);
          if (k == segment.size()) {
            std::copy(yt, yt + y.size(), y.begin());
            std::copy(ypt, ypt + yp.size(), yp.begin());
          }
        },
        step, [&] { return observe.done(); });
    stats.steps += st.steps;
    stats.residual_evals += st.residual_evals;
    stats.jacobian_evals += st.jacobian_evals;
    stats.linear_setups += st.linear_setups;
    stats.nonlinear_iters += st.nonlinear_iters;
    stats.nonlinear_conv_fails += st.nonlinear_conv_fails;
    stats.error_test_fails += st.error_test_fails;
    if (!shifts || observe.done()) break;
    step = st.last_step;
    t0 = segment.back();
    shift_if_due(beam, t0, due, {y.data(), y.data() + n, yp.data(), yp.data() + n});
  }
}

/// IDA's error weights: constant global scales (not |y_i|), computed once;
/// zero on the velocities (no error test there). WRMS over 2n components
/// dilutes a local error by √(window DOFs/2n): the weights are scaled back so
/// the norm is an RMS over the x1 window, whatever the beam length.
std::vector<double> ida_weights(const Model& md, const FemOptions& o, const FemSetup& s, int n) {
  const double atol = std::isnan(o.atol) ? o.rtol * s.deflection_scale : o.atol;
  const double theta_scale = std::pow(md.ks / (4 * md.EI()), 0.25);  // rad per m of deflection
  const double window_dofs = 2.0 * (o.x1_max - o.x1_min) / s.layout.h;
  const double dilution = std::sqrt(2.0 * n / std::max(window_dofs, 1.0));
  std::vector<double> ewt(2 * static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const double scale = (i % 2 == 0) ? s.deflection_scale : s.deflection_scale * theta_scale;
    const double tol = (i % 2 == 0) ? atol : atol * theta_scale;
    ewt[static_cast<std::size_t>(i)] = dilution / (o.rtol * scale + tol);
  }
  return ewt;
}

/// IDA's options for a beam of n DOFs. No output falls in the travel, so the
/// step limit between outputs is the run's: the work the plan allows
/// (fem.work_limit DOF-steps over n, within [1e5, kMaxSteps]), not IDA's
/// default 500 (docs/fem.md, "Integrators"). No max step: outputs are
/// interpolated (IDA_NORMAL), so dense sampling does not force small steps.
IdaOptions ida_options(const FemOptions& o, int n) {
  IdaOptions io;
  io.rtol = o.rtol;
  io.max_steps_between_outputs =
      static_cast<long>(std::clamp(o.work_limit / static_cast<double>(n), 1e5, kMaxSteps));
  io.fast_vector_ops = o.ida_fast_vector_ops;
  return io;
}

/// IDA_TOO_MUCH_WORK with the key that raises the limit, or the cap reached.
std::string too_much_work(const NumericalError& e, const IdaOptions& io, const FemOptions& o,
                          int n) {
  const bool at_cap = io.max_steps_between_outputs >= static_cast<long>(kMaxSteps);
  return fmt::format(
      "{} — IDA took more than {} steps before the next output ({}): {}try fem.integrator = "
      "\"newmark\", whose step count is planned, or a coarser plan",
      e.what(), io.max_steps_between_outputs,
      at_cap ? fmt::format("the cap of {:g} steps", kMaxSteps)
             : fmt::format("fem.work_limit = {:g} DOF-steps over {} DOFs", o.work_limit, n),
      at_cap ? "" : "raise fem.work_limit, or ");
}

}  // namespace

void run_ida(FeBeam& beam, const Model& md, const FemOptions& o, const FemSetup& s,
             const std::vector<double>& outputs, const InitialState* start, Observer& observe,
             const Progress& progress, FemStats& stats) {
  const FirstOrderBeam dae(beam);
  const int n = beam.dofs();
  // Progress from the residual's time: IDA reports through the travel too
  // (no output falls there), and the outputs — which set IDA's first step —
  // stay the run's own, so reporting never changes the result.
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    dae.residual(t, y, yp, r);
    progress(t);
  };
  auto jacobian = [&](double, double cj, const double*, const double*, double* values) {
    dae.jacobian(cj, values);
  };
  const std::vector<double> ewt_const = ida_weights(md, o, s, n);
  auto weights = [&](const double*, double* ewt) {
    std::copy(ewt_const.begin(), ewt_const.end(), ewt);
  };
  const IdaOptions io = ida_options(o, n);
  std::unique_ptr<FirstOrderBeam::ReducedSolver> reduced;
  std::unique_ptr<IdaSolver> solver;
  if (o.ida_linear_solver == IdaLinearSolver::reduced) {
    reduced = std::make_unique<FirstOrderBeam::ReducedSolver>(dae);
    IdaSolver::LinearSolver linear{[&](double, double cj) { reduced->setup(cj); },
                                   [&](const double* b, double* x) { reduced->solve(b, x); }};
    solver = std::make_unique<IdaSolver>(dae.size(), residual, linear, weights, io);
  } else {
    solver = std::make_unique<IdaSolver>(dae.pattern(), residual, jacobian, weights, io);
  }
  stats.ida_linear_solver = to_string(o.ida_linear_solver);
  try {
    integrate_ida(*solver, beam, outputs, start, observe, progress, stats);
  } catch (const NumericalError& e) {
    if (std::string(e.what()).find("IDA_TOO_MUCH_WORK") == std::string::npos) throw;
    throw NumericalError(too_much_work(e, io, o, n));
  }
}

}  // namespace tbeam::fem
