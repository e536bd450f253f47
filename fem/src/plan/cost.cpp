// The cost model of tbeam/fem/cost.hpp: each term counts the work the run
// does (observer.cpp, the drivers), priced by the measured constants.
#include "tbeam/fem/cost.hpp"

#include <algorithm>
#include <cmath>

#include "tbeam/fem/wave_filter.hpp"

namespace tbeam::fem {
namespace {

/// Field evaluations per sample of the window points `which` (all when
/// empty): the points the wave filter averages count its taps, the others one
/// (Observer::window_quantities, which the final fit and the checks use).
double evaluations_per_sample(const FemSetup& s, const FemOptions& o,
                              const std::vector<std::size_t>& which) {
  const auto x1 = window_points(o);
  const WaveFilter f = wave_filter(o.wave_filter * s.layout.h);
  const auto taps = [&](double x) {
    return f.applies_at(x) ? static_cast<double>(f.u.size()) : 1.0;
  };
  double n = 0.0;
  if (which.empty())
    for (const double x : x1) n += taps(x);
  for (const std::size_t j : which) n += taps(x1[j]);
  return n;
}

/// Newmark's cost per DOF of one step of order p elements.
double newmark_per_dof(int p) {
  return kNewmarkSecondsPerDofStep + kNewmarkSecondsPerNonzeroStep * nonzeros_per_dof(p);
}

/// One step's cost: Newmark's by DOFs and nonzeros; IDA's by DOFs.
double seconds_per_step(const FemSetup& s, double dofs) {
  if (s.integrator == Integrator::newmark) return dofs * newmark_per_dof(s.layout.element_order);
  return dofs * kIdaSecondsPerDofStep;
}

}  // namespace

CostTerms predicted_cost(const FemSetup& s, const FemOptions& o, double window_start,
                         double taken) {
  CostTerms c;
  const double dofs = 2.0 * static_cast<double>(layout_nodes(s.layout));
  const double samples =
      s.sample_dt > 0 ? static_cast<double>(o.periods) * s.samples_per_period : 1.0;
  const double t_last = window_start + std::max(samples - 1.0, 0.0) * s.sample_dt;
  const double steps = taken >= 0 ? taken : s.dt > 0 ? std::ceil(t_last / s.dt - 1e-9) : 0.0;
  const double field = kFieldSeconds[std::clamp(s.layout.element_order, 1, 3) - 1];
  c.steps = steps * seconds_per_step(s, dofs);
  c.fit = samples * evaluations_per_sample(s, o, {}) * field;
  const auto& k = s.checks;
  const double fitted =
      static_cast<double>(std::count_if(k.starts.begin(), k.starts.end(), [&](double t0) {
        return t0 < window_start - 1e-9 * s.dt;
      }));
  c.checks =
      k.points.empty() ? 0.0 : fitted * samples * evaluations_per_sample(s, o, k.points) * field;
  c.start = s.start == Start::moving_frame ? dofs * kStartSecondsPerDof : 0.0;
  return c;
}

}  // namespace tbeam::fem
