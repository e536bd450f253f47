// The cost model (tbeam/fem/cost.hpp): each term counts the work the run
// does, so the prediction of a shorter run, a filter off or fewer samples
// moves as that work does. Its constants are measured by `bench_fem cost`,
// which prints measured against predicted (docs/benchmarks.md); no timing here.
#include <gtest/gtest.h>

#include <cmath>

#include "plan_cases.hpp"
#include "small_beam.hpp"
#include "tbeam/fem/cost.hpp"
#include "tbeam/fem/plan.hpp"

using namespace tbeam;
using namespace tbeam::fem;

namespace {

/// Relative round-off of sums of a few thousand products.
constexpr double kSumRoundoff = 1e-12;

/// A low-damping run above the critical speed of no concern: ξ = 0.02, 300 m/s, ω = 0.
FemSetup evidence_plan(FemOptions& o) {
  o.stop = StopRule::evidence;
  return plan(test::plan_rail(1.6e7, 0.02), test::plan_load(300, 0), o);
}

}  // namespace

TEST(CostModel, ThePlansPredictionIsItsRunToThePlannedEnd) {
  FemOptions o;
  const FemSetup s = evidence_plan(o);
  ASSERT_FALSE(s.checks.starts.empty());
  EXPECT_EQ(s.work.predicted_seconds, planned_cost(s, o).total());
  const CostTerms c = planned_cost(s, o);
  // Every planned step, every check, the start: Newmark by DOFs and nonzeros.
  const double dofs = s.work.dofs,
               steps = std::ceil(
                   (s.t_sample + (o.periods * s.samples_per_period - 1) * s.sample_dt) / s.dt -
                   1e-9);
  EXPECT_NEAR(c.steps,
              steps * dofs * (kNewmarkSecondsPerDofStep + 6.0 * kNewmarkSecondsPerNonzeroStep),
              kSumRoundoff * c.steps);
  EXPECT_EQ(s.start, Start::moving_frame);
  EXPECT_DOUBLE_EQ(c.start, dofs * kStartSecondsPerDof);
  // The checks take the fit's quantities: the filter's 17 taps (offsets −4σ … 4σ
  // by σ/2) at a checked point beyond its reach 4σ, one evaluation nearer.
  const auto x1 = window_points(o);
  const double sigma = o.wave_filter * s.layout.h;
  double evaluations = 0.0;
  for (const std::size_t j : s.checks.points) evaluations += std::abs(x1[j]) >= 4 * sigma ? 17 : 1;
  ASSERT_GT(sigma, 0.0);
  EXPECT_GT(evaluations, static_cast<double>(s.checks.points.size()));  // some are filtered
  EXPECT_NEAR(c.checks,
              static_cast<double>(s.checks.starts.size()) * o.periods * s.samples_per_period *
                  evaluations * kFieldSeconds[0],
              kSumRoundoff * c.checks);
}

TEST(CostModel, AnEarlierStopCostsFewerStepsAndChecksAndTheSameFit) {
  FemOptions o;
  const FemSetup s = evidence_plan(o);
  const auto& t = s.checks.starts;
  ASSERT_GE(t.size(), 4u);
  const double early = t[t.size() / 2] + s.checks.window;
  const CostTerms full = planned_cost(s, o), part = predicted_cost(s, o, early);
  EXPECT_LT(part.steps, full.steps);
  EXPECT_LT(part.checks, full.checks);
  EXPECT_EQ(part.fit, full.fit);
  EXPECT_EQ(part.start, full.start);
  // The checks fitted are those whose windows start before the final one.
  EXPECT_NEAR(part.checks / full.checks,
              static_cast<double>(t.size() / 2 + 1) / static_cast<double>(t.size()), kSumRoundoff);
  // The steps the run took, when given, replace the count to the window's end.
  EXPECT_DOUBLE_EQ(
      predicted_cost(s, o, early, 1000.0).steps,
      1000.0 * s.work.dofs * (kNewmarkSecondsPerDofStep + 6.0 * kNewmarkSecondsPerNonzeroStep));
}

TEST(CostModel, TheFitCountsTheFiltersTapsAndTheSamples) {
  FemOptions o;
  o.stop = StopRule::planned;
  const Model m = test::plan_rail();
  const MovingLoad L = test::plan_load(200, 0);
  const FemSetup s = plan(m, L, o);
  const double points = static_cast<double>(window_points(o).size());
  const double samples = o.periods * s.samples_per_period;
  FemOptions off = o;
  off.wave_filter = 0.0;
  const FemSetup s0 = plan(m, L, off);
  EXPECT_NEAR(planned_cost(s0, off).fit, samples * points * kFieldSeconds[0],
              kSumRoundoff * planned_cost(s0, off).fit);
  // Filtered: every point beyond the kernel's reach evaluates 17 taps.
  const double fit = planned_cost(s, o).fit / (samples * kFieldSeconds[0]);
  EXPECT_GT(fit, 0.9 * 17.0 * points);
  EXPECT_LT(fit, 17.0 * points);
  EXPECT_EQ(planned_cost(s, o).checks, 0.0);
  EXPECT_EQ(planned_cost(s, o).start, 0.0);
  FemOptions twice = o;
  twice.periods = 2 * o.periods;
  const FemSetup s2 = plan(m, L, twice);
  EXPECT_NEAR(planned_cost(s2, twice).fit, 2.0 * planned_cost(s, o).fit,
              kSumRoundoff * planned_cost(s2, twice).fit);
}

TEST(CostModel, TheNonzerosPerDofAreTheAssembledMatrixs) {
  // E elements of order p: E blocks of (2p + 2)², the E − 1 shared nodes' 2×2
  // blocks counted once; per DOF 2p + 4 as E grows.
  const int E = 400;
  for (int p = 1; p <= 3; ++p) {
    const auto beam = test::finite_beam(test::rail_beam(1.6e7), 40.0, E, p);
    const double nnz = static_cast<double>(beam.K().nonZeros()), dofs = beam.dofs();
    EXPECT_EQ(nnz, E * (2.0 * p + 2) * (2.0 * p + 2) - 4.0 * (E - 1)) << "order " << p;
    EXPECT_NEAR(nnz / dofs, nonzeros_per_dof(p), nonzeros_per_dof(p) * 2.0 / E) << "order " << p;
  }
}

TEST(CostModel, IdaPaysPerDofAndStepAndOrdersPayTheirFieldEvaluations) {
  FemOptions o;
  o.stop = StopRule::planned;
  o.integrator = Integrator::ida;
  const Model m = test::plan_rail();
  const MovingLoad L = test::plan_load(200, 0);
  const FemSetup s = plan(m, L, o);
  EXPECT_DOUBLE_EQ(predicted_cost(s, o, s.t_sample, 1000.0).steps,
                   1000.0 * s.work.dofs * kIdaSecondsPerDofStep);
  for (int p = 2; p <= 3; ++p) {
    FemOptions op = o;
    op.integrator = Integrator::newmark;
    op.element_order = p;
    const FemSetup sp = plan(m, L, op);
    EXPECT_DOUBLE_EQ(
        predicted_cost(sp, op, sp.t_sample, 1000.0).steps,
        1000.0 * sp.work.dofs *
            (kNewmarkSecondsPerDofStep + (2.0 * p + 4) * kNewmarkSecondsPerNonzeroStep));
    // whole field evaluations, each at the order's cost
    const double evals = planned_cost(sp, op).fit / kFieldSeconds[p - 1];
    EXPECT_NEAR(evals, std::round(evals), 1e-6 * evals) << "order " << p;
  }
}
