// The closed form (roots + K) against the independent wavenumber integral of
// eqs (5)–(6) (no roots, no K). Reference: independent method.
#include <gtest/gtest.h>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/wavenumber_integral.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {

constexpr double kAgreement = test::kIntegralAgreement;  // rail.hpp

struct Case {
  const char* name;
  double v, omega_or_ratio, xi, N, F0, M0;
  bool ratio = false;  // omega given as ω/ω_r
};

const Case kCases[] = {
    {"static", 0, 0, 0.1, 0, -1e4, 0},
    {"constant load 200 m/s", 200, 0, 0.1, 0, -1e4, 0},
    {"paper Fig 12 resonance", 200, 1.0, 0.1, 0, -1e4, 0, true},
    {"2.5 omega_r", 200, 2.5, 0.1, 0, -1e4, 0, true},
    {"v = 600 m/s above v_cr", 600, 0, 0.1, 0, -1e4, 0},
    {"v = 900 m/s, omega = 400", 900, 400, 0.1, 0, -1e4, 0},
    {"v = 400, low damping 0.02", 400, 300, 0.02, 0, -1e4, 0},
    {"compression N = 5e5", 200, 200, 0.1, 5e5, -1e4, 0},
    {"tension N = -1e6", 300, 100, 0.1, -1e6, -1e4, 0},
    {"point moment only", 200, 391, 0.1, 0, 0, 1e3},
    {"force + moment, 600 m/s", 600, 100, 0.1, 0, -1e4, 2e3},
    {"low damping 0.01 at resonance", 200, 1.0, 0.01, 0, -1e4, 0, true},
    {"near shear-wave speed 1300 m/s", 1300, 50, 0.1, 0, -1e4, 0},
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

struct Errors {
  double q[4];
  double max() const { return std::max({q[0], q[1], q[2], q[3]}); }
};

Errors compare(const std::vector<ResponsePoint>& a, const std::vector<ResponsePoint>& b) {
  double num[4] = {0, 0, 0, 0}, den[4] = {0, 0, 0, 0};
  for (std::size_t j = 0; j < a.size(); ++j) {
    const cplx av[4] = {a[j].Phi, a[j].Psi, a[j].M, a[j].V},
               bv[4] = {b[j].Phi, b[j].Psi, b[j].M, b[j].V};
    for (int q = 0; q < 4; ++q) {
      num[q] = std::max(num[q], std::abs(av[q] - bv[q]));
      den[q] = std::max(den[q], std::abs(bv[q]));
    }
  }
  Errors e;
  for (int q = 0; q < 4; ++q) e.q[q] = num[q] / den[q];
  return e;
}

std::pair<Model, MovingLoad> setup(const Case& c) {
  Model m = test::rail(true, 1.6e7, c.xi);
  m.N = c.N;
  MovingLoad L;
  L.F0 = c.F0;
  L.M0 = c.M0;
  L.v = c.v;
  Model und = m;
  und.cd = 0;
  L.omega = c.ratio ? c.omega_or_ratio * lowest_resonant_frequency(und, c.v) : c.omega_or_ratio;
  return {m, L};
}

std::vector<double> window() {
  std::vector<double> x;
  for (int i = -150; i <= 150; ++i) x.push_back(0.1 * i);  // includes x1 = 0 (front limit 0⁺)
  return x;
}

}  // namespace

class AgainstWavenumberIntegral : public ::testing::TestWithParam<Case> {};

TEST_P(AgainstWavenumberIntegral, CorrectedClosedFormAgrees) {
  const auto [m, L] = setup(GetParam());
  const auto x = window();
  const auto wi = wavenumber_integral(m, L, x);
  const auto cf = MovingLoadSolution(m, L, Formulation::corrected).sample(x);
  const Errors e = compare(cf, wi.points);
  for (int q = 0; q < 4; ++q) {
    // Every case excites all four quantities, so a NaN here is a defect (it fails).
    EXPECT_LT(e.q[q], kAgreement) << GetParam().name << " quantity " << q;
  }
  RecordProperty("max_rel_error", std::to_string(e.max()));
}

INSTANTIATE_TEST_SUITE_P(DampedCases, AgainstWavenumberIntegral, ::testing::ValuesIn(kCases),
                         [](const auto& param_info) {
                           std::string s = param_info.param.name;
                           for (auto& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

TEST(PrintedFormulation, IsOffByTheConvectiveFactor) {
  // Trap 1: for a transverse load the printed K gives the corrected response times
  // (1 − m v²/(k'AG − N)); for a point moment, times (1 − v² J/EI). Exactly
  // (round-off: 1e-12). Combined loads have no single factor and are left out.
  for (const Case& c : kCases) {
    if (c.F0 != 0 && c.M0 != 0) continue;
    const auto [m, L] = setup(c);
    const auto x = window();
    const auto pc = MovingLoadSolution(m, L, Formulation::corrected).sample(x);
    const auto pp = MovingLoadSolution(m, L, Formulation::paper).sample(x);
    const double factor =
        c.M0 == 0 ? 1.0 - m.m * L.v * L.v / (m.kAG() - m.N) : 1.0 - L.v * L.v * m.J / m.EI();
    for (std::size_t j = 0; j < x.size(); ++j)
      EXPECT_LT(std::abs(pp[j].Phi - factor * pc[j].Phi), 1e-12 * std::abs(pc[j].Phi) + 1e-22)
          << c.name << " x1=" << x[j];
    if (L.v >= 200) {
      // and the independent method sees the difference: far above its accuracy
      const auto wi = wavenumber_integral(m, L, x);
      EXPECT_GT(compare(pp, wi.points).q[0], 0.5 * (1.0 - factor)) << c.name;
    }
  }
}

TEST(WavenumberIntegral, ConfluentRootsCaseAgrees) {
  // Trap 7 (k_s = 4 (k'AG)²/EI at rest: p2 = p4): closed form vs independent method.
  Model m = test::rail(true, 1.6e7, 0.1);
  m.ks = 4.0 * m.kAG() * m.kAG() / m.EI();
  m.cd = 1.0;  // any c_d > 0: at v = ω = 0 damping does not enter eqs (5)–(6)
  MovingLoad L;
  L.F0 = -1e4;
  std::vector<double> x;
  for (int i = -40; i <= 40; ++i) x.push_back(0.01 * i);
  const auto wi = wavenumber_integral(m, L, x);
  const auto cf = MovingLoadSolution(m, L, Formulation::corrected).sample(x);
  EXPECT_LT(compare(cf, wi.points).q[0], kAgreement);
  EXPECT_LT(compare(cf, wi.points).q[2], kAgreement);
}

TEST(WavenumberIntegral, RefusesUndampedCases) {
  MovingLoad L;
  L.F0 = 1;
  EXPECT_THROW(wavenumber_integral(test::rail(true, 1.6e7, 0.0), L, {0.0}), InputError);
}
