#include <gtest/gtest.h>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {
// The EB limit rail keeps k'AG×1e6: its shear flexibility changes the response by
// O(EI β² / k'AG) ≈ 4e-8 relative. 1e-6 bounds that with margin.
constexpr double kEulerBernoulliLimitTolerance = 1e-6;

MovingLoad load(double F0, double v, double w, double M0 = 0.0) {
  MovingLoad L;
  L.F0 = F0;
  L.M0 = M0;
  L.v = v;
  L.omega = w;
  return L;
}
}  // namespace

TEST(Limits, StaticEulerBernoulliOnWinkler) {
  // Closed-form limit: w(0) = P β/(2 k_s), |M(0)| = P/(4β), β = (k_s/(4EI))^¼.
  // An upward load bends the beam concave-down under it: M = EI Ψ' < 0.
  const Model m = test::euler_bernoulli_rail();
  const double P = 1e4, beta = std::pow(m.ks / (4.0 * m.EI()), 0.25);
  const MovingLoadSolution s(m, load(P, 0.0, 0.0), Formulation::corrected);
  const auto r = s.at(0.0);
  EXPECT_NEAR(r.Phi.real() / (P * beta / (2.0 * m.ks)), 1.0, kEulerBernoulliLimitTolerance);
  EXPECT_NEAR(r.M.real() / (-P / (4.0 * beta)), 1.0, kEulerBernoulliLimitTolerance);
  EXPECT_NEAR(r.Phi.imag(), 0.0, 1e-14 * std::abs(r.Phi));  // real to round-off at ω = 0
  // Far field: w(x) = (Pβ/2k) e^{−βx}(cos βx + sin βx).
  for (double x : {-3.0, 1.0, 2.5, 6.0}) {
    const double ax = std::abs(x);
    const double ref =
        P * beta / (2 * m.ks) * std::exp(-beta * ax) * (std::cos(beta * ax) + std::sin(beta * ax));
    EXPECT_NEAR(s.at(x).Phi.real(), ref, kEulerBernoulliLimitTolerance * P * beta / (2 * m.ks))
        << x;
  }
}

TEST(Limits, TimoshenkoRailIsSofterThanEulerBernoulli) {
  // About 6 % for UIC60 with k' = 0.2 (measured 5.9 %): a measured fact of the data
  // (Timoshenko shear flexibility), bounded here to [5 %, 7 %].
  const Model t = test::rail(true), eb = test::euler_bernoulli_rail();
  const double wt = MovingLoadSolution(t, load(1e4, 0, 0), Formulation::corrected).at(0).Phi.real();
  const double we =
      MovingLoadSolution(eb, load(1e4, 0, 0), Formulation::corrected).at(0).Phi.real();
  EXPECT_GT(wt / we - 1.0, 0.05);
  EXPECT_LT(wt / we - 1.0, 0.07);
}

TEST(Limits, EulerBernoulliCriticalVelocity) {
  const Model m = test::euler_bernoulli_rail();
  const double vcr = std::pow(4.0 * m.ks * m.EI() / (m.m * m.m), 0.25);
  const auto c = critical_velocities(m, 0.0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].v / vcr, 1.0, kEulerBernoulliLimitTolerance);
}

TEST(Limits, UndampedSubcriticalConstantLoadScaling) {
  // Euler–Bernoulli, undamped, constant load below v_cr: w(0, v) = w(0, 0)/√(1 − (v/v_cr)²).
  const Model m = test::euler_bernoulli_rail();
  const double vcr = std::pow(4.0 * m.ks * m.EI() / (m.m * m.m), 0.25);
  const double w0 = MovingLoadSolution(m, load(1e4, 0, 0), Formulation::corrected).at(0).Phi.real();
  for (double a : {0.3, 0.6, 0.9, 0.99}) {
    const double w =
        MovingLoadSolution(m, load(1e4, a * vcr, 0), Formulation::corrected).at(0).Phi.real();
    // The residual shear flexibility shifts v_cr by O(4e-8); 1/√(1 − a²) amplifies
    // a relative shift of v_cr by a²/(1 − a²), so the bound grows like 1/(1 − a²).
    EXPECT_NEAR(w / w0 * std::sqrt(1 - a * a), 1.0, kEulerBernoulliLimitTolerance / (1 - a * a))
        << "v/vcr=" << a;
  }
}

TEST(Limits, NaturalFrequenciesAtRest) {
  // v = 0: D(p) = p⁴ + a p² + b, double roots where b = c h = 0 (c = 0: the
  // spring–mass frequency √(k_s/m), the paper's ω_n, p = 0) or where a² = 4b
  // (p² double and negative: a zero-group-velocity wave at κ* ≠ 0). For a
  // Timoshenko beam the flexural branch dips below √(k_s/m) near κ = 0
  // (dΩ²/dκ² = J k'AG k_s / (m (J k_s − m k'AG)) < 0), so the lowest resonance is
  // slightly below ω_n: by 1.6e-6 … 3.3e-5 relative for the rail (measured).
  for (double ks : {5e6, 1e7, 1.6e7, 1e8}) {
    const Model m = test::rail(true, ks);
    const auto r = resonant_frequencies(m, 0.0, 1e4);
    ASSERT_EQ(r.size(), 2u) << ks;
    EXPECT_NEAR(r[1].omega / m.omega0(), 1.0, 1e-12);  // closed form √(k_s/m), round-off
    EXPECT_LT(r[0].omega, m.omega0());
    EXPECT_GT(r[0].omega, (1 - 1e-4) * m.omega0());
    const auto k = coefficients(m, 0.0, r[0].omega);  // eq (9) at the lower one: a² = 4b
    EXPECT_LT(std::abs(k.a * k.a - 4.0 * k.b), 1e-8 * std::abs(k.a * k.a));
    EXPECT_GT(k.a.real(), 0.0);  // p² = −a/2 < 0: a propagating wave
    // At either one K is singular (eq 28) and the solver says so.
    for (const auto& res : r)
      EXPECT_THROW(MovingLoadSolution(m, load(1e4, 0.0, res.omega), Formulation::corrected),
                   NumericalError);
  }
}

TEST(Limits, JumpConditionsOfTheMovingFrameEquations) {
  // Integrating eqs (5)–(6) across x1 = 0: −S [Φ'] = F0, −B [Ψ'] = M0 (trap 1).
  // The printed K instead satisfies −(k'AG − N)[Φ'] = F0, −EI [Ψ'] = M0.
  Model m = test::rail(true, 1.6e7, 0.1);
  m.N = 3e5;
  const double v = 400, w = 250, F0 = -1e4, M0 = 2e3;
  const double S = m.kAG() - m.N - m.m * v * v, B = m.EI() - v * v * m.J;
  for (auto f : {Formulation::corrected, Formulation::paper}) {
    const MovingLoadSolution s(m, load(F0, v, w, M0), f);
    const auto sp = s.shape_functions(0.0), sm = s.shape_functions(-0.0 - 1e-300);
    const auto& d = s.nodal_displacements();
    const cplx jphi = (sp.dphi1 - sm.dphi1) * d(0) + (sp.dphi2 - sm.dphi2) * d(1);
    const cplx jpsi = (sp.dpsi1 - sm.dpsi1) * d(0) + (sp.dpsi2 - sm.dpsi2) * d(1);
    const double a = f == Formulation::corrected ? S : m.kAG() - m.N;
    const double b = f == Formulation::corrected ? B : m.EI();
    EXPECT_NEAR(std::abs(-a * jphi - F0) / std::abs(F0), 0.0, 1e-12) << to_string(f);
    EXPECT_NEAR(std::abs(-b * jpsi - M0) / std::abs(M0), 0.0, 1e-12) << to_string(f);
  }
}

TEST(Limits, ShapeFunctionsInterpolateTheNodalDisplacements) {
  // Eq (27) at x1 = 0: φ1 = ψ2 = 1, φ2 = ψ1 = 0 from both sides.
  const MovingLoadSolution s(test::rail(true, 1.6e7, 0.1), load(1e4, 200, 300),
                             Formulation::corrected);
  for (double x : {0.0, -1e-300}) {
    const auto sf = s.shape_functions(x);
    EXPECT_NEAR(std::abs(sf.phi1 - 1.0), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(sf.psi2 - 1.0), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(sf.phi2), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(sf.psi1), 0.0, 1e-15);
  }
}

TEST(Limits, ShearForceStaysRightAsKappaGrows) {
  // A large k' is how users approach the Euler–Bernoulli limit. Closed-form
  // limit: V = EI w''' = (P/2) e^{−β|x|} cos βx · sign(x) (static EB beam on
  // Winkler, V = k'AG(Ψ − Φ') → EI Φ'''). Eq (16) evaluated literally loses
  // digits like k'AG |Φ'|/|V|: measured 20 % off at k' = 1e12 and 3.2e13 N
  // (against 5e3 N) at 1e24 before V was taken from eq (6).
  for (double kappa : {1e6, 1e12, 1e24}) {
    Model m = test::rail(true);
    m.kappa = kappa;
    const double P = 1e4, beta = std::pow(m.ks / (4.0 * m.EI()), 0.25);
    const MovingLoadSolution s(m, load(P, 0.0, 0.0), Formulation::corrected);
    for (double x : {0.0, 0.3, 1.0, 2.5, -1.0, -2.5}) {
      const double ax = std::abs(x);
      const double ref =
          (x < 0 ? -1.0 : 1.0) * 0.5 * P * std::exp(-beta * ax) * std::cos(beta * ax);
      EXPECT_NEAR(s.at(x).V.real(), ref, kEulerBernoulliLimitTolerance * P) << kappa << " " << x;
      EXPECT_NEAR(s.at(x).V.imag(), 0.0, kEulerBernoulliLimitTolerance * P) << kappa << " " << x;
    }
  }
}

TEST(Limits, BucklingLoadOnTheFoundation) {
  // N_cr = 2√(k_s EI) − k_s EI/(k'AG) (core/model.hpp): the Euler–Bernoulli
  // limit 2√(k_s EI) for k'AG → ∞, and refused at and above it.
  const Model t = test::rail(true), eb = test::euler_bernoulli_rail();
  const double eb_limit = 2.0 * std::sqrt(eb.ks * eb.EI());
  EXPECT_NEAR(eb.buckling_load() / eb_limit, 1.0, 1e-6);
  EXPECT_LT(t.buckling_load(), 2.0 * std::sqrt(t.ks * t.EI()));  // shear makes it softer
  // Independent check through the dispersion branches: the constant-load
  // critical velocity goes to zero like √(N_cr − N) as N → N_cr (a static
  // neutral equilibrium), measured from the undamped critical speeds.
  auto vcr = [&](double eps) {
    Model m = t;
    m.N = t.buckling_load() * (1.0 - eps);
    const auto c = critical_velocities(m, 0.0);
    return c.empty() ? std::nan("") : c.front().v;
  };
  const double v0 = critical_velocities(t, 0.0).front().v;
  const double v4 = vcr(1e-4), v6 = vcr(1e-6);
  EXPECT_LT(v4, 0.05 * v0);
  EXPECT_NEAR(v4 / v6, 10.0, 0.5);  // √(1e-4/1e-6)
  Model over = t;
  over.N = t.buckling_load() * (1.0 + 1e-9);
  try {
    validate(over);
    FAIL() << "N above buckling accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "beam.N");
  }
}

TEST(Limits, DegenerateBandBelowTheShearWaveSpeed) {
  // With S = k'AG − N − m v², S/(k'AG − N) below kDegenerateBand is refused
  // (measured: eq 26 breaks down below 1e-8, e.g. Φ(0) ×1200 with imaginary
  // parts at ω = 0). Inside the accepted band Φ(0) must follow its smooth
  // (linear in S) approach to the limit: three points collinear to 1e-9.
  const Model m = test::rail(true, 1.6e7, 0.1);
  const double vs = m.shear_wave_speed();
  auto phi0 = [&](double s_rel) {
    return MovingLoadSolution(m, load(-1e4, vs * std::sqrt(1.0 - s_rel), 0.0),
                              Formulation::corrected)
        .at(0.0)
        .Phi;
  };
  const double s1 = 4e-6, s2 = 2e-6, s3 = 1.001 * kDegenerateBand;
  const auto p1 = phi0(s1), p2 = phi0(s2), p3 = phi0(s3);
  const auto predicted = p2 + (p2 - p1) * (s3 - s2) / (s2 - s1);
  EXPECT_LT(std::abs(p3 - predicted), 1e-9 * std::abs(p3));
  EXPECT_LT(std::abs(p3.imag()), 1e-12 * std::abs(p3));  // real at ω = 0
  try {
    validate(m, load(-1e4, vs * std::sqrt(1.0 - 0.5 * kDegenerateBand), 0.0));
    FAIL() << "a speed inside the degenerate band accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "load.v");
    EXPECT_NE(std::string(e.what()).find("just below"), std::string::npos) << e.what();
  }
}
