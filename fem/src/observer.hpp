// fem/src/observer.hpp — what the integrators call at each output time: the
// histories, the exported nodal history, the checks of the stop on evidence
// (steady_monitor.hpp), and the moving-frame least-squares fit of Φ, Ψ, M, V
// over whole load periods of the final window (moving_load.hpp; docs/fem.md,
// "Steady state and the wave filter").
#pragma once

#include <vector>

#include "steady_monitor.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/core/period_fit.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/moving_load.hpp"

namespace tbeam::fem {

class Observer {
 public:
  Observer(const Model& md, const MovingLoad& L, const FemOptions& o, const FemSetup& s,
           const FeBeam& beam, History& history);

  /// The state u (beam.dofs() values) at time t.
  void operator()(double t, const double* u);

  /// The fitted Φ, Ψ, M, V at each window point.
  std::vector<SteadyPoint> steady_state() const;

  /// The final window is complete: the run may stop (the stop on evidence).
  bool done() const { return done_; }
  /// How the run ended.
  SteadyStop stop() const { return monitor_.result(); }
  /// The samples the final fit holds.
  std::size_t final_samples() const { return fit_.samples(); }

 private:
  /// Φ, Ψ, M, V at x from the nodal vector.
  void quantities(double x, double* q) const;
  /// Φ, Ψ, M, V at window point j, filtered (fem.wave_filter) off the load.
  void window_quantities(std::size_t j, double xl, double* q) const;
  void record_histories(double t);
  void check_sample(double t);
  void final_sample(double t);
  void export_nodes(double t, double xl);

  const Model& md_;
  const FemOptions& o_;
  const FemSetup& s_;
  const FeBeam& beam_;
  History& history_;
  const std::vector<double> x1_;
  std::vector<double> offsets_;  ///< the loads' moving-frame positions (0 alone: one load)
  PeriodFit<4> fit_;
  Vector u_;
  WaveFilter filter_;
  SteadyMonitor monitor_;
  bool done_ = false;
};

}  // namespace tbeam::fem
