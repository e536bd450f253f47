// The stop on evidence (fem.stop, docs/fem.md "Stop on evidence"): the run
// ends one window after a check bounds the transient left below
// fem.steady_tol, and that bound must hold. Reference: the same run carried
// to its planned end, whose own transient is smaller by e^{−σ Δt} over the
// travel between the two stops (≤ 1e-2 of the bound on these cases), so the
// difference of the two runs is what the early stop left.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "input_errors.hpp"
#include "rail_runs.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

/// The planned run's own transient, as a share of the early stop's bound: at
/// most e^{−σ Δt} with Δt the travel between the two stops (≥ 3/σ on these
/// cases, so ≤ 5e-2), plus the difference of two fits of the same steady state
/// at other crossing phases (below 1e-6 of the scale, measured).
constexpr double kPlannedRunsShare = 0.1;

/// max |Q_a − Q_b| / max |Q_b| of quantity k over the points at least
/// kSteadyCheckExclude elements from the load, where the checks look.
double away_difference(const fem::FemResult& a, const fem::FemResult& b, int k) {
  const double exclude = fem::kSteadyCheckExclude * b.setup.layout.h;
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < a.points.size(); ++j) {
    if (std::abs(a.points[j].x1) < exclude) continue;
    const std::complex<double> qa[4] = {a.points[j].Phi, a.points[j].Psi, a.points[j].M,
                                        a.points[j].V};
    const std::complex<double> qb[4] = {b.points[j].Phi, b.points[j].Psi, b.points[j].M,
                                        b.points[j].V};
    num = std::max(num, std::abs(qa[k] - qb[k]));
    den = std::max(den, std::abs(qb[k]));
  }
  return num / den;
}

/// Two IDA runs with other output times take other steps: they differ by
/// IDA's own time error as well (measured 1.8e-4 between two such runs at
/// rtol 1e-5, MovingDomain.IdaRestartsAtEachShiftAndStaysRight). Newmark's
/// two runs take the same steps, so what differs is the transient alone.
constexpr double kIdaRunToRun = 2e-4;

/// The early stop against the planned end: it stopped on evidence, sooner,
/// and what it left is within its bound (plus `slack` for a run-to-run
/// difference that is not the transient's).
void expect_the_bound_holds(const Model& m, const MovingLoad& L, fem::FemOptions o,
                            double max_share, double slack = 0.0) {
  o.stop = fem::StopRule::evidence;
  const auto early = fem::run_moving_load(m, L, o);
  o.stop = fem::StopRule::planned;
  const auto planned = fem::run_moving_load(m, L, o);
  ASSERT_TRUE(early.steady.on_evidence);
  EXPECT_FALSE(planned.steady.on_evidence);
  EXPECT_EQ(planned.steady.checks, 0);
  EXPECT_EQ(planned.steady.window_start, planned.setup.t_sample);
  const double share = early.steady.window_start / planned.setup.t_sample;
  EXPECT_LT(share, max_share);
  EXPECT_LT(early.stats.steps, planned.stats.steps);
  ::testing::Test::RecordProperty("travel_share", sci(share));
  for (int k = 0; k < 4; ++k) {
    const double bound = early.steady.bound[static_cast<std::size_t>(k)];
    const double tol = early.setup.checks.tol * (k < 2 ? 1.0 : fem::kForceSteadyFactor);
    EXPECT_LE(bound, tol) << k;
    const double d = away_difference(early, planned, k);
    ::testing::Test::RecordProperty("left_" + std::to_string(k), sci(d));
    ::testing::Test::RecordProperty("bound_" + std::to_string(k), sci(bound));
    EXPECT_LE(d, bound * (1 + kPlannedRunsShare) + slack) << k;
  }
}

}  // namespace

// The subcritical point the travel rule over-serves: ξ = 0.02, v = 300 m/s,
// ω = 0 (measured: both integrators stop at 0.42–0.44 of the planned travel;
// what IDA's early stop left, 2.4e-5 of Φ against the bound 6.6e-5).
TEST(SteadyStop, SubcriticalRunStopsEarlyAndTheBoundHolds) {
  MovingLoad L = load(0.0);
  L.v = 300;
  {
    SCOPED_TRACE("newmark");
    expect_the_bound_holds(rail(0.02), L, window5("newmark"), 0.6);
  }
  SCOPED_TRACE("ida");
  expect_the_bound_holds(rail(0.02), L, window5("ida"), 0.6, kIdaRunToRun);
}

// Above the critical speed the start-up transient is of the order of the
// response itself and decays only at σ: the bound is tight there (measured:
// what is left 0.62–0.72 of the bound at fem.steady_tol = 1e-3, stopping at
// 0.77 of the planned travel).
TEST(SteadyStop, SupercriticalTransientIsBoundedWhereItIsLarge) {
  Model m = rail(0.1);
  m.kappa = 1.0;
  MovingLoad L = load(0.0);
  L.v = 600;
  fem::FemOptions o = window5("newmark");
  o.steady_tol = 1e-3;
  expect_the_bound_holds(m, L, o, 0.9);
}

TEST(SteadyStop, AutoRunsThePlannedTravelWhereItCannotApply) {
  const MovingLoad L = load(0.0);
  fem::FemOptions o = window5("newmark");
  o.travel = 30.0;  // a given travel is run
  EXPECT_EQ(fem::plan(rail(0.1), L, o).stop, fem::StopRule::planned);
  o = window5("newmark");
  o.history_x1 = {0.0};  // histories run to the planned end
  EXPECT_EQ(fem::plan(rail(0.1), L, o).stop, fem::StopRule::planned);
  o.stop = fem::StopRule::evidence;
  test::expect_input_error([&] { fem::plan(rail(0.1), L, o); }, "fem.stop");
  o = window5("newmark");
  o.stop = fem::StopRule::evidence;
  const auto undamped = fem::plan(rail(0.0), L, o);  // no decay to judge by
  EXPECT_EQ(undamped.stop, fem::StopRule::planned);
  EXPECT_TRUE(undamped.checks.starts.empty());
  o = window5("newmark");
  const auto damped = fem::plan(rail(0.1), L, o);
  EXPECT_EQ(damped.stop, fem::StopRule::evidence);
  EXPECT_FALSE(damped.checks.starts.empty());
  EXPECT_LT(damped.checks.starts.back() + 2 * damped.checks.window, damped.t_sample * (1 + 1e-12));
}
