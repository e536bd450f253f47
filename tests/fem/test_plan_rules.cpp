// The planner's rules (fem/src/plan/) one at a time: each a pure function from
// its inputs to a value and what it says (docs/fem.md, "The planner's rules").
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "input_errors.hpp"
#include "plan/layers.hpp"
#include "plan/mesh.hpp"
#include "plan/scales.hpp"
#include "plan/time_rules.hpp"
#include "plan_cases.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/fem/plan.hpp"

using namespace tbeam;
using namespace tbeam::fem::planning;

namespace {

using test::expect_input_error;

/// The undamped beam's lower-branch ω(k), from the 2 × 2 eigenproblem
/// K(k) x = ω² M x of eqs 1–2 for e^{i(kx − ωt)}.
double lower_omega(const Model& m, double k) {
  Eigen::Matrix2cd K;
  const double S = m.kAG() - m.N;
  K << S * k * k + m.ks, std::complex<double>(0, m.kAG() * k),
      std::complex<double>(0, -m.kAG() * k), m.EI() * k * k + m.kAG();
  Eigen::Matrix2cd Minv_half = Eigen::Matrix2cd::Zero();
  Minv_half(0, 0) = 1 / std::sqrt(m.m);
  Minv_half(1, 1) = 1 / std::sqrt(m.J);
  const Eigen::Matrix2cd A = Minv_half * K * Minv_half;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd> es(A);
  return std::sqrt(es.eigenvalues()(0));
}

double group_velocity(const Model& m, double k) {
  const double dk = 1e-5 * k;
  return (lower_omega(m, k + dk) - lower_omega(m, k - dk)) / (2 * dk);
}

}  // namespace

TEST(PlanRules, TheSpeedFactorIsOneBelowTheAnchorAndGrowsAboveIt) {
  EXPECT_EQ(speed_factor(0.0), 1.0);
  EXPECT_EQ(speed_factor(fem::kSpeedAnchor), 1.0);  // continuous at the anchor
  EXPECT_NEAR(speed_factor(fem::kSpeedAnchor + 1e-9), 1.0, 1e-7);
  double previous = 1.0;
  for (double beta = 0.6; beta < 0.99; beta += 0.05) {
    const double f = speed_factor(beta);
    EXPECT_GT(f, previous) << beta;
    // holds (1 − β²) × factor at its value at the anchor
    EXPECT_NEAR((1 - beta * beta) * f, 1 - fem::kSpeedAnchor * fem::kSpeedAnchor, 1e-12);
    previous = f;
  }
  EXPECT_EQ(speed_factor(1.0), fem::kMaxSpeedFactor);  // bounded at the shear-wave speed
}

TEST(PlanRules, TheOutrunningWaveIsTheFirstWhoseGroupVelocityReachesTheLoad) {
  const Model m = test::plan_rail(1.6e7, 0.0);
  for (double v : {200.0, 700.0, 1000.0}) {
    const double k = outrunning_wavenumber(m, v);
    EXPECT_LT(group_velocity(m, k), v) << v;                // the scan's last wave short of v
    EXPECT_GE(group_velocity(m, k * 1.01 * 1.01), v) << v;  // within one step past it
  }
  EXPECT_EQ(outrunning_wavenumber(m, 2 * m.bar_speed()), 1e4);  // none outruns
}

TEST(PlanRules, ABufferReachesTheDecayLevelAndTheWindowEdge) {
  const auto d = buffer_length(0.05, 20.0, "rear");
  EXPECT_LE(std::exp(-0.05 * d.value), fem::kBufferLevel * (1 + 1e-12));
  ASSERT_EQ(d.log.entries().size(), 1u);  // the length and its decay, noted
  EXPECT_EQ(d.log.entries()[0].kind, fem::PlanEntryKind::note);
  const auto at_1e2 = buffer_length(0.05, 20.0, "rear", 1e-2);  // a given level
  EXPECT_NEAR(std::exp(-0.05 * at_1e2.value), 1e-2, 1e-14);
  EXPECT_EQ(buffer_length(10.0, 20.0, "front").value, 22.0);  // fast decay: the edge + 2 m
  const auto undamped = buffer_length(0.0, 20.0, "front");
  EXPECT_EQ(undamped.value, 30.0);
  ASSERT_EQ(undamped.log.entries().size(), 1u);
  EXPECT_EQ(undamped.log.entries()[0].kind, fem::PlanEntryKind::warning);
  EXPECT_EQ(undamped.log.entries()[0].key, "foundation.xi");
}

TEST(PlanRules, TheLayerIsThreeLongestWavesAndAttenuatesByOneInAMillion) {
  Scales c;
  c.kmin = 2 * M_PI / 20.0;  // the longest wave 20 m
  fem::FemOptions o;
  const auto La = absorb_length(o, c);
  EXPECT_NEAR(La.value, 60.0, 1e-12);
  ASSERT_NE(La.log.find(fem::PlanEntryKind::note, "fem.absorb_length"), nullptr);
  c.kmin = 2 * M_PI / 100.0;
  EXPECT_EQ(absorb_length(o, c).value, 200.0);  // within [10, 200] m
  o.absorb_length = 33.0;
  EXPECT_EQ(absorb_length(o, c).value, 33.0);
  EXPECT_TRUE(absorb_length(o, c).log.entries().empty());
  const Model m = test::plan_rail();
  fem::FemOptions automatic;
  const double a = absorb_strength(automatic, m, 60.0).value;
  EXPECT_NEAR(std::exp(-a * 60.0 / (8 * m.shear_wave_speed())), 1e-6, 1e-18);
  fem::FemOptions strong;
  strong.absorb_strength = 1.01 * kMaxAbsorbFactor * a;
  expect_input_error([&] { absorb_strength(strong, m, 60.0); }, "fem.absorb_strength");
}

TEST(PlanRules, SamplingTakesWholePeriodsAndSixteenSamplesPerCrossing) {
  fem::FemOptions o;
  const double T = 0.02, hn = 0.05;
  const auto slow = sampling(o, test::plan_load(1.0, 2 * M_PI / T), hn, T).value;
  EXPECT_EQ(slow.samples_per_period, 32);
  const auto fast = sampling(o, test::plan_load(400.0, 2 * M_PI / T), hn, T);
  EXPECT_GE(400.0 * fast.value.sample_dt, 0.0);
  EXPECT_LE(400.0 * fast.value.sample_dt, hn / 16 * (1 + 1e-12));
  EXPECT_NEAR(fast.value.samples_per_period * fast.value.sample_dt, T, 1e-15);
  EXPECT_EQ(fast.value.samples, o.periods * fast.value.samples_per_period);
  EXPECT_NE(fast.log.find(fem::PlanEntryKind::note, "fem.samples_per_period"), nullptr);
  EXPECT_EQ(sampling(o, test::plan_load(1e5, 1.0), hn, 2 * M_PI).value.samples_per_period, 4096);
  const auto still = sampling(o, test::plan_load(100.0, 0.0), hn, 0.0).value;  // ω = 0
  EXPECT_NEAR(still.window_time, 4 * hn / 100.0, 1e-15);                       // four crossings
}

TEST(PlanRules, TheGridHasWholeStepsPerSampleUnlessACoarserStepIsGiven) {
  Sampling s;
  s.samples_per_period = 32;
  s.samples = 64;
  s.sample_dt = 1e-3;
  fem::FemOptions o;
  const auto fine = time_grid(o, 0.3e-3, 0.1234, s).value;
  EXPECT_NEAR(s.sample_dt / fine.dt, 4.0, 1e-12);  // 0.3e-3 rounded down to a quarter sample
  EXPECT_GE(fine.t_sample, 0.1234);
  EXPECT_NEAR(fine.t_sample / fine.dt, std::round(fine.t_sample / fine.dt), 1e-9);
  EXPECT_NEAR(fine.t_end, fine.t_sample + 63 * s.sample_dt, 1e-15);
  o.dt = 4e-3;
  o.integrator = fem::Integrator::newmark;
  const auto coarse = time_grid(o, o.dt, 0.1234, s);
  EXPECT_EQ(coarse.value.dt, 4e-3);  // kept: Newmark interpolates the samples, and says so
  const auto* note = coarse.log.find(fem::PlanEntryKind::note, "fem.dt");
  ASSERT_NE(note, nullptr);
  EXPECT_NE(note->text.find("interpolates"), std::string::npos);
}

TEST(PlanRules, TheTravelDecaysTransientsAndCarriesTheWindowIn) {
  fem::FemOptions o;
  const Model m = test::plan_rail(1.6e7, 0.1);
  const auto t = travel_time(o, m, test::plan_load(200.0, 0.0));
  EXPECT_NEAR(std::exp(-m.cd / (2 * m.m) * t.value), fem::kDecayLevel, 1e-15);
  EXPECT_NE(t.log.find(fem::PlanEntryKind::note, "fem.travel"), nullptr);
  EXPECT_GE(travel_time(o, m, test::plan_load(1.0, 0.0)).value, 20.0);  // the rear edge, 20 m in
  const auto undamped = travel_time(o, test::plan_rail(1.6e7, 0.0), test::plan_load(200, 0));
  EXPECT_NE(undamped.log.find(fem::PlanEntryKind::warning, "fem.travel"), nullptr);
  o.travel = 50.0;
  EXPECT_EQ(travel_time(o, m, test::plan_load(200.0, 0.0)).value, 0.25);
}

TEST(PlanRules, TheElementSizeRefusesAMeshThatCannotHoldTheShortestWave) {
  Scales c;
  c.pmax = 2 * M_PI / 1.0;  // the shortest wave 1 m
  fem::FemOptions o;
  o.h = 0.3;  // 3.3 elements per wave
  expect_input_error([&] { element_size(o, c, 1, 0.0); }, "fem.h");
  o.h = 0.2;  // 5: allowed, warned
  const auto coarse = element_size(o, c, 1, 0.0);
  EXPECT_EQ(coarse.value, 0.2);
  EXPECT_NE(coarse.log.find(fem::PlanEntryKind::warning, "fem.h"), nullptr);
  EXPECT_TRUE(element_size(o, c, 2, 0.0).log.entries().empty());  // 10 node spacings of order 2
  fem::FemOptions automatic;
  const auto h = element_size(automatic, c, 1, 0.0);
  EXPECT_NEAR(1.0 / h.value, 60.0, 1e-9);  // 60 per wave, noted
  EXPECT_NE(h.log.find(fem::PlanEntryKind::note, "fem.h"), nullptr);
}

TEST(PlanRules, TheAutomaticElementSizeHoldsWholeCrossingsPerFittedWindow) {
  Scales c;
  c.pmax = 2 * M_PI / 1.0;  // the automatic h: 1/60 m
  fem::FemOptions automatic;
  const double h0 = element_size(automatic, c, 1, 0.0).value;
  // 23.7 crossings per window: made finer to 24 (by 1.3 %), and noted
  const auto h = element_size(automatic, c, 1, 23.7 * h0);
  EXPECT_NEAR(23.7 * h0 / h.value, 24.0, 1e-12);
  EXPECT_LT(h.value, h0);
  EXPECT_EQ(h.log.entries().size(), 2u);  // the size's note and the rounding's
  // 1.1 crossings: 2 would be 1.8 × finer, past kMaxCrossingRefinement: unchanged
  EXPECT_EQ(element_size(automatic, c, 1, 1.1 * h0).value, h0);
  EXPECT_EQ(element_size(automatic, c, 1, 0.5 * h0).value, h0);  // less than one crossing
  // whole to round-off, either side: unchanged, never made coarser
  EXPECT_EQ(element_size(automatic, c, 1, (24 + 1e-12) * h0).value, h0);
  EXPECT_EQ(element_size(automatic, c, 1, (24 - 1e-12) * h0).value, h0);
  fem::FemOptions given;
  given.h = 0.05;  // a given h is the user's: never changed
  EXPECT_EQ(element_size(given, c, 1, 23.7 * 0.05).value, 0.05);
}

TEST(PlanRules, AMovingBeamShiftsOneElementUnderNewmarkAndManyUnderIda) {
  fem::FemOptions o;
  o.integrator = fem::Integrator::newmark;
  const MovingLoad L = test::plan_load(200.0, 0.0);
  const auto newmark = domain_shift(o, L, 0.05, 40.0, 1);
  EXPECT_EQ(newmark.value, 1);
  EXPECT_NE(newmark.log.find(fem::PlanEntryKind::note, "fem.domain"), nullptr);
  EXPECT_EQ(domain_shift(o, L, 0.05, 40.0, 3).value, 3);  // whole coarse elements
  o.integrator = fem::Integrator::ida;
  EXPECT_EQ(domain_shift(o, L, 0.05, 40.0, 3).value, 3 * 67);
  EXPECT_EQ(domain_shift(o, L, 0.05, 5.0, 1).value, 0);  // the run is shorter than one shift
  o.history_x = {1.0};
  EXPECT_EQ(domain_shift(o, L, 0.05, 40.0, 1).value, 0);  // auto: fixed for fixed points
  o.domain = fem::Domain::moving;
  expect_input_error([&] { domain_shift(o, L, 0.05, 40.0, 1); }, "fem.domain");
}

TEST(PlanRules, TheJunctionLiesWhereTheFrontsWavesHaveFallenByTheStatedFactor) {
  Scales c;
  c.pmax = 10.0;
  c.pmax_rear = 2.0;  // the rear's waves five times longer
  c.decay_front = 0.1;
  fem::FemOptions o;
  const double h = 0.01, x_start = 200.0;
  const Grading g = graded_zone(o, c, h, x_start);
  EXPECT_EQ(g.factor, 5);
  ASSERT_GT(g.length, 0.0);
  const double behind = x_start + o.x1_min - g.length;  // from the window's rear edge
  EXPECT_LE(std::exp(-c.decay_front * behind), fem::kJunctionAttenuation * (1 + 1e-12));
  EXPECT_GE(behind, fem::kJunctionMinMargin);
  const double coarse_elements = g.length / (g.factor * h);
  EXPECT_NEAR(coarse_elements, std::round(coarse_elements), 1e-9 * coarse_elements);
  EXPECT_EQ(grading(o, g, false, h, x_start).value.length, 0.0);  // a fixed beam keeps none
  const auto kept = grading(o, g, true, h, x_start);
  EXPECT_EQ(kept.value.factor, 5);
  EXPECT_NE(kept.log.find(fem::PlanEntryKind::note, "fem.coarse_factor"), nullptr);
}

TEST(PlanRules, AJunctionReflectionReturnsAtTheFastestWaveSpeed) {
  // Out at c + v, back at c − v relative to the load, c the faster of
  // √(EI/J) and √(k'AG/m) (the rail: the first, ~5 km/s); never back when c ≤ v.
  const Model m = test::plan_rail();
  const double c = std::max(m.bar_speed(), m.shear_wave_speed());
  EXPECT_EQ(c, m.bar_speed());
  EXPECT_NEAR(junction_return(m, 900.0, 449.3), 449.3 / (c + 900) + 449.3 / (c - 900), 1e-15);
  EXPECT_TRUE(std::isinf(junction_return(m, 1.01 * c, 100.0)));
  Model no_j = m;
  no_j.J = 0.0;  // no rotary inertia: the shear branch is the fastest
  const double cs = m.shear_wave_speed();
  EXPECT_NEAR(junction_return(no_j, 900.0, 100.0), 100 / (cs + 900) + 100 / (cs - 900), 1e-15);
}

TEST(PlanLog, KeepsTheOrderAndFindsByKey) {
  fem::PlanLog log;
  log.note("fem.h", "a");
  log.warn("fem.h", "b");
  log.note("fem.dt", "c");
  EXPECT_EQ(log.texts(fem::PlanEntryKind::note), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(log.texts(fem::PlanEntryKind::warning), (std::vector<std::string>{"b"}));
  ASSERT_NE(log.find(fem::PlanEntryKind::note, "fem.dt"), nullptr);
  EXPECT_EQ(log.find(fem::PlanEntryKind::note, "fem.dt")->text, "c");
  EXPECT_EQ(log.find(fem::PlanEntryKind::warning, "fem.dt"), nullptr);
}
