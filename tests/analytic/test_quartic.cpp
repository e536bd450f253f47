#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tbeam/analytic/quartic.hpp"

using tbeam::analytic::solve_quartic;
using cplx = std::complex<double>;

namespace {

// Polishing brings simple roots to a few ulp of the root scale; 1e-13 leaves margin
// for well-separated roots. Random sets contain close pairs, whose roots are
// ill-conditioned: there the bound is the first-order forward error
// |δr| ≤ c ε Σ|c_k||r|^k / |P'(r)| with c = 64.
constexpr double kSimpleRootTolerance = 1e-13;
constexpr double kForwardErrorFactor = 64.0;

/// Max over true roots of the distance to the nearest computed root, relative to max |root|.
double match(const std::array<cplx, 4>& truth, const std::array<cplx, 4>& got) {
  double scale = 0, worst = 0;
  for (auto r : truth) scale = std::max(scale, std::abs(r));
  for (auto r : truth) {
    double best = 1e300;
    for (auto g : got) best = std::min(best, std::abs(g - r));
    worst = std::max(worst, best);
  }
  return worst / scale;
}

tbeam::analytic::QuarticRoots from_roots(const std::array<cplx, 4>& r) {
  const cplx e1 = r[0] + r[1] + r[2] + r[3];
  const cplx e2 = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
  const cplx e3 = r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3];
  const cplx e4 = r[0] * r[1] * r[2] * r[3];
  return solve_quartic(-e1, e2, -e3, e4);
}

}  // namespace

TEST(Quartic, RandomSimpleRootsToTheirConditioning) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int t = 0; t < 2000; ++t) {
    const double scale = std::pow(10.0, u(rng));
    std::array<cplx, 4> r;
    for (auto& x : r) {  // one draw a statement: a call's argument order is unspecified
      const double im = u(rng);
      const double re = u(rng);
      x = scale * cplx(re, im);
    }
    const auto got = from_roots(r).roots;
    for (std::size_t i = 0; i < 4; ++i) {
      // |P'(r_i)| = Π_{j≠i} |r_i − r_j|; Σ|c_k||r|^k ≤ Π_j (|r_i| + |r_j|)
      double dP = 1, size = std::abs(r[i]);
      for (std::size_t j = 0; j < 4; ++j)
        if (j != i) dP *= std::abs(r[i] - r[j]), size *= std::abs(r[i]) + std::abs(r[j]);
      double best = 1e300;
      for (auto g : got) best = std::min(best, std::abs(g - r[i]));
      EXPECT_LE(best, kForwardErrorFactor * 2.2e-16 * size / dP + 1e-300) << "trial " << t;
    }
  }
}

TEST(Quartic, WellSeparatedRootsToRoundOff) {
  const std::array<cplx, 4> r = {cplx(0.33, -0.56), cplx(0.94, 0.79), cplx(-0.26, -1.12),
                                 cplx(-1.03, 0.80)};
  for (double s : {1e-3, 1.0, 1e3}) {
    std::array<cplx, 4> rs;
    for (std::size_t i = 0; i < 4; ++i) rs[i] = s * r[i];
    EXPECT_LT(match(rs, from_roots(rs).roots), kSimpleRootTolerance);
  }
}

TEST(Quartic, BiquadraticAndPurelyImaginaryRoots) {
  // The undamped ω = 0 case: p⁴ + a p² + b with roots ±iκ1, ±iκ2.
  const std::array<cplx, 4> r = {cplx(0, 0.7), cplx(0, -0.7), cplx(0, 1.9), cplx(0, -1.9)};
  const auto q = from_roots(r);
  EXPECT_LT(match(r, q.roots), kSimpleRootTolerance);
  for (auto p : q.roots) EXPECT_LT(std::abs(p.real()), 1e-15);
}

TEST(Quartic, DoubleRootsAreFoundToSqrtEpsilon) {
  // A double root is ill-conditioned: perturbations of ε in the coefficients
  // move it by √ε ≈ 1.5e-8. Both copies must be returned (no lost root).
  const std::array<cplx, 4> r = {cplx(-0.3, 1.1), cplx(-0.3, 1.1), cplx(0.5, -0.2), cplx(2.0, 0.4)};
  const auto q = from_roots(r);
  EXPECT_LT(match(r, q.roots), 1e-7);
  int near = 0;
  for (auto p : q.roots) near += std::abs(p - r[0]) < 1e-6;
  EXPECT_EQ(near, 2);
}
