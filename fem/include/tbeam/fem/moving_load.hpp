// tbeam/fem/moving_load.hpp — run the FE beam under the moving harmonic load and
// extract the steady state in the moving frame.
//
// The load runs `travel` metres (transients decay like e^{−c_d t/2m} and radiate
// into the absorbing layers), then the response at x = x_L(t) + x1 is sampled
// over `periods` load periods and fitted by least squares to
//   q(x1, t) = A + Re(Q(x1) e^{iωt}) = A + Q_re cos ωt − Q_im sin ωt,
// giving Q = Φ, Ψ, M = EI θ', V = k'AG(θ − w') + N w' with the same meaning as
// the closed form (for ω = 0 the time average, Q_im = 0). The fit over whole
// periods removes the node-crossing ripple that raw snapshots carry. The run's
// every choice is its plan (tbeam/fem/plan.hpp).
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/cost.hpp"
#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"
#include "tbeam/fem/progress.hpp"
#include "tbeam/fem/wave_filter.hpp"

namespace tbeam::fem {

struct SteadyPoint {
  double x1;
  std::complex<double> Phi, Psi, M, V;
};

struct FemStats {
  Integrator integrator = Integrator::automatic;  ///< the one that ran (ida or newmark)
  std::string ida_linear_solver;                  ///< IDA only
  double rho_inf = 1.0;                           ///< Newmark only
  int dofs = 0;
  long steps = 0, residual_evals = 0, jacobian_evals = 0, linear_setups = 0, nonlinear_iters = 0,
       nonlinear_conv_fails = 0, error_test_fails = 0;
  double wall_seconds = 0.0;
};

/// How the run ended (docs/fem.md, "Stop on evidence").
struct SteadyStop {
  bool on_evidence = false;   ///< after a check that passed; false: at the planned end
  double window_start = 0.0;  ///< the fitted window's start [s]
  int checks = 0;             ///< checks judged
  /// What the last check judged bounds the transient left by, per quantity
  /// (Φ, Ψ, M, V), relative to its largest value over the checked points; NaN:
  /// no check judged.
  std::array<double, 4> bound{};
  double bound_time = std::numeric_limits<double>::quiet_NaN();  ///< that check's start [s]
  /// Every check judged: its start [s] and its bounds (Φ, Ψ, M, V).
  std::vector<std::array<double, 5>> judged;
};

struct History {
  std::vector<std::array<double, 4>> nodes;  ///< export_history: rows (t, x, w, θ)
  std::vector<double> t;
  std::vector<std::vector<double>> fixed;   ///< [point][sample] w at history_x
  std::vector<std::vector<double>> moving;  ///< [point][sample] w at x_L(t) + history_x1
};

struct FemResult {
  FemSetup setup;
  std::vector<SteadyPoint> points;
  FemStats stats;
  SteadyStop steady;
  /// The cost model (tbeam/fem/cost.hpp) over the work this run did: its
  /// steps to the final window's end, its checks, its fit and its start.
  CostTerms predicted;
  History history;
};

/// A run whose planned end was brought within fem.work_limit and that was not
/// steady on evidence by then (docs/fem.md, "Stop on evidence"): it cannot be
/// judged, and carries what it did — its plan, its checks' bounds, its stats —
/// for the report (its steady state is not known to be one).
class NotSteadyRun : public CannotJudge {
 public:
  NotSteadyRun(const std::string& message, FemResult result)
      : CannotJudge(message), result_(std::make_shared<const FemResult>(std::move(result))) {}
  const FemResult& result() const { return *result_; }

 private:
  std::shared_ptr<const FemResult> result_;
};

/// The run of `planned`, which must be plan(model, load, options): the plan
/// is not made again. Progress goes to `progress` (nullptr: none). Throws
/// NotSteadyRun for a capped run not steady by its end.
FemResult run_moving_load(const Model& model, const MovingLoad& load, const FemOptions& options,
                          const FemSetup& planned, ProgressSink* progress);

/// Plans and runs, reporting no progress (the form above takes a sink).
FemResult run_moving_load(const Model& model, const MovingLoad& load, const FemOptions& options);

}  // namespace tbeam::fem
