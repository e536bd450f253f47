// The FE model under the moving harmonic load against the closed form.
// Reference: closed form (analytic module), corrected and as printed. The FE
// model knows nothing of it; agreement is the cross-validation of both.
#include <gtest/gtest.h>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/reference_data.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;

namespace {

// The acceptance bar set for the paper's rail (0.5 %), relative to max |Φ| on
// |x1| ≤ 5 m; measured 0.18–0.36 % (docs/fem.md).
constexpr double kPhiTolerance = 5e-3;

Model rail(double xi) {
  return uic60_rail(Moduli::printed, 1.6e7, xi);
}

MovingLoad load(double omega) {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  L.omega = omega;
  return L;
}

double omega_r() {
  Model m = rail(0.0);
  return analytic::lowest_resonant_frequency(m, 200.0);
}

double phi_error(const fem::FemResult& r, const Model& m, const MovingLoad& L,
                 analytic::Formulation f) {
  const analytic::MovingLoadSolution s(m, L, f);
  double num = 0, den = 0;
  for (const auto& p : r.points) {
    const auto a = s.at(p.x1);
    num = std::max(num, std::abs(a.Phi - p.Phi));
    den = std::max(den, std::abs(a.Phi));
  }
  return num / den;
}

/// `f` must throw InputError naming `field`.
template <class F>
void expect_input_error(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
  }
}

/// The integrator by its case-file name, through the declared table.
fem::FemOptions window5(const std::string& integrator) {
  fem::FemOptions o;
  fem::options_table().fill({{"fem.integrator", integrator}}, o);
  o.x1_min = -5;
  o.x1_max = 5;
  o.dx1 = 0.1;
  return o;
}

}  // namespace

struct MovingCase {
  const char* integrator;
  double omega_factor;  // ω / ω_r
};

class PaperRail : public ::testing::TestWithParam<MovingCase> {};

TEST_P(PaperRail, FeMatchesTheCorrectedClosedFormNotThePrintedOne) {
  const Model m = rail(0.1);
  const MovingLoad L = load(GetParam().omega_factor * omega_r());
  const auto r = fem::run_moving_load(m, L, window5(GetParam().integrator));
  const double e_corr = phi_error(r, m, L, analytic::Formulation::corrected);
  const double e_paper = phi_error(r, m, L, analytic::Formulation::paper);
  RecordProperty("phi_error_corrected", std::to_string(e_corr));
  RecordProperty("phi_error_paper", std::to_string(e_paper));
  EXPECT_LT(e_corr, kPhiTolerance);
  // The printed K is 2.04 % off at 200 m/s; the FE model must see that.
  EXPECT_GT(e_paper, 1.5e-2);
  EXPECT_GT(e_paper, 3 * e_corr);
}

INSTANTIATE_TEST_SUITE_P(Runs, PaperRail,
                         ::testing::Values(MovingCase{"newmark", 0.0}, MovingCase{"newmark", 1.0},
                                           MovingCase{"ida", 0.0}, MovingCase{"ida", 1.0}),
                         [](const auto& i) {
                           return std::string(i.param.integrator) +
                                  (i.param.omega_factor == 0 ? "_omega0" : "_omega_r");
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
