// The FE model under the moving harmonic load against the closed form.
// Reference: closed form (analytic module), corrected and as printed. The FE
// model knows nothing of it; agreement is the cross-validation of both.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "input_errors.hpp"
#include "rail_runs.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

using test::expect_input_error;

}  // namespace

struct MovingCase {
  const char* integrator;
  double omega_factor;    // ω / ω_r
  int element_order = 0;  // 0: automatic (1 at this speed)
};

class PaperRail : public ::testing::TestWithParam<MovingCase> {};

TEST_P(PaperRail, FeMatchesTheCorrectedClosedFormNotThePrintedOne) {
  const Model m = rail(0.1);
  const MovingLoad L = load(GetParam().omega_factor * omega_r());
  fem::FemOptions o = window5(GetParam().integrator);
  o.element_order = GetParam().element_order;
  const auto r = fem::run_moving_load(m, L, o);
  if (o.element_order > 0) {
    EXPECT_EQ(r.setup.layout.element_order, o.element_order);
  }
  const double e_corr = phi_error(r, m, L, analytic::Formulation::corrected);
  const double e_paper = phi_error(r, m, L, analytic::Formulation::paper);
  RecordProperty("phi_error_corrected", std::to_string(e_corr));
  RecordProperty("phi_error_paper", std::to_string(e_paper));
  EXPECT_LT(e_corr, kPhiTolerance);
  // The printed K is 2.04 % off at 200 m/s; the FE model must see that, with
  // every element (orders 2 and 3 forced at this speed, under both integrators
  // for order 2: the element-generic residual, shift and field).
  EXPECT_GT(e_paper, 1.5e-2);
  EXPECT_GT(e_paper, 3 * e_corr);
}

INSTANTIATE_TEST_SUITE_P(
    Runs, PaperRail,
    ::testing::Values(MovingCase{"newmark", 0.0}, MovingCase{"newmark", 1.0},
                      MovingCase{"ida", 0.0}, MovingCase{"ida", 1.0}, MovingCase{"newmark", 1.0, 2},
                      MovingCase{"ida", 1.0, 2}, MovingCase{"newmark", 1.0, 3}),
    [](const auto& i) {
      return std::string(i.param.integrator) +
             (i.param.omega_factor == 0 ? "_omega0" : "_omega_r") +
             (i.param.element_order > 0 ? "_order" + std::to_string(i.param.element_order) : "");
    });

TEST(AbsorbingEnds, ReflectionIsSmallAgainstAMuchLongerBeam) {
  // Same case twice: default layers, and layers 3× as long with 4 La + 120 m
  // more beam (plan() puts the extra length ahead of the load; behind it the
  // longer layer alone absorbs more). The difference bounds the reflection seen
  // in the window.
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  const auto a = fem::run_moving_load(m, L, window5("newmark"));
  auto o = window5("newmark");
  o.absorb_length = 3 * a.setup.layout.absorb_length;
  o.length = a.setup.layout.length + 2 * (2 * a.setup.layout.absorb_length + 60.0);
  const auto b = fem::run_moving_load(m, L, o);
  double num = 0, den = 0;
  for (std::size_t j = 0; j < a.points.size(); ++j) {
    num = std::max(num, std::abs(a.points[j].Phi - b.points[j].Phi));
    den = std::max(den, std::abs(b.points[j].Phi));
  }
  RecordProperty("reflection", std::to_string(num / den));
  EXPECT_LT(num / den, 1e-3);  // well below the 0.5 % accuracy bar
}

TEST(FemInput, BadSettingsAreRefusedWithTheKeyNamed) {
  const Model m = rail(0.1);
  const MovingLoad L = load(0.0);
  auto o = window5("newmark");
  o.h = 6.0;  // too coarse for the shortest wave
  expect_input_error([&] { fem::plan(m, L, o); }, "fem.h");
  o = window5("newmark");
  o.length = 50.0;  // too short for the travel
  expect_input_error([&] { fem::plan(m, L, o); }, "fem.length");
  expect_input_error([&] { window5("rk4"); }, "fem.integrator");
  o = window5("newmark");
  o.rho_inf = 1.5;
  expect_input_error([&] { fem::plan(m, L, o); }, "fem.rho_inf");
  o = window5("ida");
  expect_input_error(
      [&] {
        fem::options_table().fill({{"fem.ida_linear_solver", "lu"}}, o);
      },
      "fem.ida_linear_solver");
}

// The planner's rules and their stated properties (elements per shortest
// wave, phase per step, decay over buffers and layers, the time grid) are
// tests/fem/test_plan_rules.cpp and test_plan_properties.cpp (unit).
TEST(FemPlan, CoarseNewmarkStepIsHonouredAndSaysSo) {
  // A fem.dt coarser than the sample spacing is kept (Newmark interpolates the
  // samples), with a note; the automatic step and finer user steps still divide
  // the sample spacing.
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  auto o = window5("newmark");
  const auto base = fem::plan(m, L, o);
  ASSERT_GT(base.sample_dt, 0.0);
  EXPECT_NEAR(base.sample_dt / base.dt, std::round(base.sample_dt / base.dt), 1e-9);
  o.dt = 4.0 * base.sample_dt;
  const auto coarse = fem::plan(m, L, o);
  EXPECT_DOUBLE_EQ(coarse.dt, o.dt);
  bool noted = false;
  for (const auto& n : coarse.notes) noted = noted || n.find("interpolates") != std::string::npos;
  EXPECT_TRUE(noted);
  o.dt = 0.3 * base.sample_dt;  // rounded down to a whole number of steps per sample
  const auto fine = fem::plan(m, L, o);
  EXPECT_NEAR(fine.sample_dt / fine.dt, 4.0, 1e-9);
}

// fem.wave_filter's stencil: exact for quadratics (Σw = 1, Σw u² = 0), so a
// physical wave keeps its amplitude to O((kσ)⁴), while the mesh-scale wave
// that trails a fast load (wavelength 1.44 h measured, kσ = 3.05 at σ = 0.7 h)
// keeps 5 % of it. The bounds: 4e-6 for 60 elements per wavelength (3.5e-6
// computed), 0.06 at kσ = 3.05 (0.054 computed).
TEST(WaveFilter, KeepsPhysicalWavesAndCutsTheMeshWave) {
  const auto f = fem::wave_filter(1.0);
  double w0 = 0, w2 = 0;
  for (std::size_t i = 0; i < f.u.size(); ++i) w0 += f.w[i], w2 += f.w[i] * f.u[i] * f.u[i];
  EXPECT_NEAR(w0, 1.0, 1e-14);
  EXPECT_NEAR(w2, 0.0, 1e-14);
  auto response = [&](double k_sigma) {
    std::complex<double> H = 0;
    for (std::size_t i = 0; i < f.u.size(); ++i)
      H += f.w[i] * std::exp(std::complex<double>(0, k_sigma * f.u[i]));
    return std::abs(H);
  };
  const double physical = 2 * M_PI / 60 * 0.7;  // 60 elements per wavelength, σ = 0.7 h
  EXPECT_LT(1.0 - response(physical), 4e-6);
  EXPECT_LT(response(2 * M_PI / 1.44 * 0.7), 0.06);
  EXPECT_TRUE(fem::wave_filter(0.0).u.empty());  // off
}

// The trust map's point v = 700 m/s, ω = 4 ω_r(700), ξ = 0.3 (defaults,
// Newmark): V behind the load carried a mesh-scale wave (wavelength 1.44 h)
// at 1.44e-2 of its away maximum, over the 1 % gate; with fem.wave_filter
// it is 1.31e-3 (measured, docs/fem.md). Measured here on |x1| ≥ 3 h, |x1| ≤ 5 m.
TEST(WaveFilter, RemovesTheMeshWaveBehindAFastLoad) {
  const Model m = rail(0.3);
  MovingLoad L = load(0.0);
  L.v = 700;
  L.omega = 4 * analytic::lowest_resonant_frequency(rail(0.0), 700.0);
  auto v_error = [&](double filter) {
    fem::FemOptions o = window5("auto");
    o.wave_filter = filter;
    const auto r = fem::run_moving_load(m, L, o);
    const analytic::MovingLoadSolution s(m, L, analytic::Formulation::corrected);
    double num = 0, den = 0;
    for (const auto& p : r.points) {
      if (std::abs(p.x1) < 3 * r.setup.layout.h) continue;  // the gate's away window
      const auto a = s.at(p.x1);
      num = std::max(num, std::abs(a.V - p.V));
      den = std::max(den, std::abs(a.V));
    }
    return num / den;
  };
  const double unfiltered = v_error(0.0), filtered = v_error(0.7);
  RecordProperty("V_unfiltered", std::to_string(unfiltered));
  RecordProperty("V_filtered", std::to_string(filtered));
  EXPECT_GT(unfiltered, 1e-2);  // the defect this filter exists for (else the test is moot)
  EXPECT_LT(filtered, 0.5e-2);  // with margin: half the gate
}

TEST(FemInputError, TheRunIsTheRunOfTheCaseWithThatInputWrong) {
  const Model m = rail(0.1);
  const MovingLoad L = load(300.0);
  fem::FemOptions wrong = window5("newmark");
  wrong.defect_input = static_cast<int>(physical_input_index("v").value());
  MovingLoad fast = L;
  fast.v *= fem::kDefaultDefectFactor;
  const auto a = fem::run_moving_load(m, L, wrong);
  const auto b = fem::run_moving_load(m, fast, window5("newmark"));
  EXPECT_EQ(a.setup.t_end, b.setup.t_end);
  EXPECT_EQ(largest_difference(a, b), 0.0);  // the same arithmetic: bit for bit
}

TEST(FemInputError, IdaOnTheMovingDomainRunsTheCaseWithThatInputWrong) {
  const Model m = rail(0.1);
  const MovingLoad L = load(300.0);
  fem::FemOptions wrong = on_domain(window5("ida"), fem::Domain::moving);
  wrong.defect_input = static_cast<int>(physical_input_index("k_s").value());
  Model stiff = m;
  stiff.ks *= fem::kDefaultDefectFactor;
  const auto a = fem::run_moving_load(m, L, wrong);
  const auto b = fem::run_moving_load(stiff, L, on_domain(window5("ida"), fem::Domain::moving));
  EXPECT_GT(a.setup.layout.shift_elements, 0);
  EXPECT_EQ(largest_difference(a, b), 0.0);
}

TEST(FemInputError, AForceWrongBy3PercentScalesTheResponseBy1_03) {
  const Model m = rail(0.1);
  const MovingLoad L = load(300.0);
  fem::FemOptions wrong = window5("newmark");
  wrong.defect_input = static_cast<int>(physical_input_index("F0").value());
  const auto right = fem::run_moving_load(m, L, window5("newmark"));
  const auto scaled = fem::run_moving_load(m, L, wrong);
  // The model is linear in F0 and Newmark's step is a linear map of the
  // load: q(1.03 F0) = 1.03 q(F0) to round-off.
  constexpr double kLinearityTolerance = 1e-9;
  for (std::size_t j = 0; j < right.points.size(); ++j)
    EXPECT_LT(std::abs(scaled.points[j].Phi - fem::kDefaultDefectFactor * right.points[j].Phi),
              kLinearityTolerance * std::abs(right.points[j].Phi) + 1e-15)
        << "x1 = " << right.points[j].x1;
}
