#include "drivers.hpp"
#include "tbeam/fem/newmark.hpp"

namespace tbeam::fem {

void run_newmark(FeBeam& beam, const FemOptions& o, const FemSetup& s,
                 const std::vector<double>& outputs, const InitialState* start, Observer& observe,
                 const Progress& progress, FemStats& stats) {
  double due = beam.next_shift_time(0.0);
  // fem.defect = "load_one_step_late" (test only): the step's load is the one before's.
  const double late = o.defect == Defect::load_one_step_late ? s.dt : 0.0;
  const NewmarkProblem problem{beam.M(),
                               beam.C(),
                               beam.K(),
                               [&](double t, Vector& out) { beam.load_vector(t - late, out); },
                               [&](double t, Vector& u, Vector& v, Vector& a) {
                                 return shift_if_due(beam, t, due, {u.data(), v.data(), a.data()});
                               },
                               [&](double) { return observe.done(); },
                               start ? &start->u : nullptr,
                               start ? &start->v : nullptr};
  const auto st = integrate_newmark(
      problem, {s.dt, outputs.back(), o.rho_inf}, outputs,
      [&](double t, const Vector& u, const Vector&) { observe(t, u.data()); }, progress);
  stats.rho_inf = o.rho_inf;
  stats.steps = st.steps;
  stats.residual_evals = st.load_evals;
}

}  // namespace tbeam::fem
