#include <gtest/gtest.h>

#include <random>

#include "rail.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::analytic;
using test::rel_diff;

namespace {
// K is a handful of operations on polished roots: relative round-off ~1e-15.
// Comparisons of algebraically identical forms use 1e-12 (three decades of margin).
constexpr double kIdentityTolerance = 1e-12;

struct Point {
  double v, omega, xi, N;
};
std::vector<Point> random_points(int n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> v(0, 1300), w(0, 3000), xi(0.01, 0.8), N(-2e6, 2e6);
  std::vector<Point> out;
  for (int i = 0; i < n; ++i) out.push_back({v(rng), w(rng), xi(rng), N(rng)});
  return out;
}
Model with(const Point& p) {
  Model m = test::rail(true, 1.6e7, p.xi);
  m.N = p.N;
  return m;
}
}  // namespace

TEST(Stiffness, SymmetricFormEqualsPrintedEquations21And22) {
  // The confluence-safe form (header of stiffness.hpp) is algebraically eqs (21)–(22).
  for (const auto& p : random_points(300)) {
    const auto w = wave_numbers(with(p), p.v, p.omega);
    EXPECT_LT(rel_diff(stiffness_front(w.coef, w.p2, w.p4, Formulation::paper),
                       paper_eq21_verbatim(w.coef, w.p2, w.p4)),
              1e-10)
        << "v=" << p.v << " w=" << p.omega;
    EXPECT_LT(rel_diff(stiffness_rear(w.coef, w.p1, w.p3, Formulation::paper),
                       paper_eq22_verbatim(w.coef, w.p1, w.p3)),
              1e-10);
  }
}

TEST(Stiffness, SwappingRootsWithinASideLeavesKUnchanged) {
  for (const auto& p : random_points(200)) {
    const auto w = wave_numbers(with(p), p.v, p.omega);
    for (auto f : {Formulation::corrected, Formulation::paper}) {
      EXPECT_LT(
          rel_diff(stiffness_front(w.coef, w.p2, w.p4, f), stiffness_front(w.coef, w.p4, w.p2, f)),
          kIdentityTolerance);
      EXPECT_LT(
          rel_diff(stiffness_rear(w.coef, w.p1, w.p3, f), stiffness_rear(w.coef, w.p3, w.p1, f)),
          kIdentityTolerance);
    }
    // The printed formulas, too (they are symmetric in the pair, with g_j).
    EXPECT_LT(
        rel_diff(paper_eq21_verbatim(w.coef, w.p2, w.p4), paper_eq21_verbatim(w.coef, w.p4, w.p2)),
        1e-10);
    EXPECT_LT(
        rel_diff(paper_eq22_verbatim(w.coef, w.p1, w.p3), paper_eq22_verbatim(w.coef, w.p3, w.p1)),
        1e-10);
  }
}

TEST(Stiffness, RearMatrixIsNotARelabelledFrontMatrix) {
  // Trap 3: eq (22) is −(eq 21 with 2→1, 4→3). At v = 0 the rear half-beam is the
  // mirror image of the front one: x1 → −x1 keeps Φ and flips Ψ, so K⁻ has the
  // diagonal of K⁺ and the opposite off-diagonal, and K = K⁺ + K⁻ is diagonal.
  const Model m = test::rail(true, 1.6e7, 0.1);
  for (double w : {0.0, 300.0, 800.0}) {
    const auto wn = wave_numbers(m, 0.0, w);
    const auto K = stiffness(wn, Formulation::corrected);
    const Matrix2c relabelled = paper_eq21_verbatim(wn.coef, wn.p1, wn.p3);
    EXPECT_LT(rel_diff(relabelled, -paper_eq22_verbatim(wn.coef, wn.p1, wn.p3)), 1e-10);
    EXPECT_LT(std::abs(K.minus(0, 0) - K.plus(0, 0)), kIdentityTolerance * std::abs(K.plus(0, 0)));
    EXPECT_LT(std::abs(K.minus(1, 1) - K.plus(1, 1)), kIdentityTolerance * std::abs(K.plus(1, 1)));
    EXPECT_LT(std::abs(K.minus(0, 1) + K.plus(0, 1)), kIdentityTolerance * std::abs(K.plus(0, 1)));
    // Below √(k_s/m) the half-beam is stiffness-controlled: pushed up, it pushes
    // back (above it inertia dominates and Re K11 < 0 is physical).
    if (w < m.omega0()) {
      EXPECT_GT(K.plus(0, 0).real(), 0.0) << "w = " << w;
    }
  }
}

TEST(Stiffness, DiagonalAtRestAndHalfBeamsSymmetric) {
  const Model m = test::rail(true, 1.6e7, 0.1);
  for (double w : {0.0, 250.0, 700.0, 3000.0}) {
    const auto K = stiffness(m, 0.0, w, Formulation::corrected);
    const double s = K.total.cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(K.total(0, 1)), kIdentityTolerance * s);
    EXPECT_LT(std::abs(K.total(1, 0)), kIdentityTolerance * s);
    EXPECT_LT(std::abs(K.plus(0, 1) - K.plus(1, 0)), kIdentityTolerance * s);  // reciprocity
    EXPECT_LT(std::abs(K.minus(0, 1) - K.minus(1, 0)), kIdentityTolerance * s);
  }
}

TEST(Stiffness, RealAtZeroFrequency) {
  // ω = 0: every coefficient of eq (9) is real (c_d enters only through f = c_d v/S),
  // so the quartic is real, the roots come in conjugate pairs and K is real — with
  // or without damping (the paper: "very small and can be neglected").
  for (double xi : {0.0, 0.1})
    for (double v : {0.0, 150.0, 400.0, 550.0}) {
      const auto K = stiffness(test::rail(true, 1.6e7, xi), v, 0.0, Formulation::corrected);
      EXPECT_LT(K.total.imag().cwiseAbs().maxCoeff(),
                kIdentityTolerance * K.total.cwiseAbs().maxCoeff())
          << "xi=" << xi << " v=" << v;
    }
}

TEST(Stiffness, PrintedMatrixIsTheCorrectedOneWithScaledRows) {
  // K_paper = diag((k'AG − N)/S, EI/B) K_corrected (the k'AG Ψ(0) terms cancel in
  // K⁺ + K⁻). So det K = 0 at the same (v, ω): critical speeds are not affected.
  for (const auto& p : random_points(100)) {
    const Model m = with(p);
    const auto Kc = stiffness(m, p.v, p.omega, Formulation::corrected);
    const auto Kp = stiffness(m, p.v, p.omega, Formulation::paper);
    const double S = m.kAG() - m.N - m.m * p.v * p.v, B = m.EI() - p.v * p.v * m.J;
    Matrix2c D = Matrix2c::Zero();
    D(0, 0) = (m.kAG() - m.N) / S;
    D(1, 1) = m.EI() / B;
    EXPECT_LT(rel_diff(Kp.total, D * Kc.total), kIdentityTolerance);
  }
}

TEST(Stiffness, ContinuousAsDampingVanishesThroughTheUndampedLimit) {
  // K is analytic in c_d away from critical points, so K(ξ) − K(0) = O(ξ): the
  // observed order between ξ = 1e-5 and 1e-6 must be 1 (band 0.9–1.1), and the
  // ξ = 1e-7 difference small. Speeds below and above the critical ones.
  for (auto [v, w] : {std::pair{200.0, 0.0}, std::pair{600.0, 0.0}, std::pair{900.0, 0.0},
                      std::pair{100.0, 400.0}, std::pair{400.0, 400.0}, std::pair{1000.0, 400.0},
                      std::pair{0.0, 700.0}}) {
    auto K = [v = v, w = w](double xi) {  // C++17 lambdas cannot capture structured bindings
      return stiffness(test::rail(true, 1.6e7, xi), v, w, Formulation::corrected).total;
    };
    const Matrix2c K0 = K(0.0);
    const double d5 = rel_diff(K(1e-5), K0), d6 = rel_diff(K(1e-6), K0), d7 = rel_diff(K(1e-7), K0);
    EXPECT_LT(d7, 1e-4) << "v=" << v << " w=" << w;
    const double order = std::log10(d5 / d6);
    EXPECT_GT(order, 0.9) << "v=" << v << " w=" << w << " d5=" << d5 << " d6=" << d6;
    EXPECT_LT(order, 1.1) << "v=" << v << " w=" << w;
  }
}

TEST(Stiffness, ConfluentRootsGiveAFiniteContinuousK) {
  // Trap 7. Static (v = ω = 0) Timoshenko beam with k_s = 4 (k'AG)²/EI: the
  // biquadratic p⁴ + a p² + b has a² = 4b, so p2 = p4 (and p1 = p3). Eq (21)
  // divides by g4 − g2 → 0; the symmetric form must be finite and continuous.
  Model m = test::rail(true);
  const double ksc = 4.0 * m.kAG() * m.kAG() / m.EI();
  m.ks = ksc;
  const auto w = wave_numbers(m, 0.0, 0.0);
  EXPECT_LT(w.front_separation, 1e-6);  // confluent to √ε
  const auto K = stiffness(w, Formulation::corrected).total;
  ASSERT_TRUE(K.allFinite());
  for (double eps : {1e-4, -1e-4}) {
    Model n = m;
    n.ks = ksc * (1.0 + eps);
    const auto Kn = stiffness(n, 0.0, 0.0, Formulation::corrected).total;
    EXPECT_LT(rel_diff(K, Kn), 10 * std::abs(eps));  // Lipschitz in k_s, no jump
  }
}
