#include <gtest/gtest.h>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/wave_numbers.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {
/// Roots of eq (13) on the imaginary axis (|Re p| < 1e-9 scale) — through the
/// quartic solver, independent of the dispersion-branch scan of critical.cpp.
int imaginary_roots(const Model& m, double v, double w) {
  const auto k = coefficients(m, v, w);
  const auto q = wave_numbers(k);  // the split needs two and two; count separately
  int n = 0;
  for (cplx p : {q.p1, q.p2, q.p3, q.p4}) n += std::abs(p.real()) < 1e-9 * q.scale;
  return n;
}
// The issue asks the root finder for ≤ 1e-9 relative. A double root splits like
// √(δv/v): at δ = 1e-9 the two roots leave the axis by ~3e-5 of the scale, far
// above their round-off (~1e-8 for a near-double root), so the count is reliable.
constexpr double kCriticalRelTolerance = 1e-9;
}  // namespace

TEST(Critical, EachCriticalVelocityIsAModeCountChangeWithin1e9) {
  for (bool printed : {true, false})
    for (double ks : {1e7, 1.6e7, 1e8})
      for (double w : {0.0, 100.0, 400.0, 1500.0}) {
        const Model m = test::rail(printed, ks);
        for (const auto& c : critical_velocities(m, w)) {
          const int below = imaginary_roots(m, c.v * (1 - kCriticalRelTolerance), w);
          const int above = imaginary_roots(m, c.v * (1 + kCriticalRelTolerance), w);
          EXPECT_NE(below, above) << "ks=" << ks << " w=" << w << " vcr=" << c.v;
          EXPECT_EQ(std::abs(below - above),
                    w == 0.0 ? 4 : 2);  // ω = 0: biquadratic, two pairs at once
        }
      }
}

TEST(Critical, BranchCountFollowsTheFoundationFrequency) {
  // One critical velocity at ω = 0, two for 0 < ω < √(k_s/m), one above it
  // (the lower branch reaches v = 0 at ω = √(k_s/m): the paper's "407.10", docs/theory.md).
  const Model m = test::rail(true, 1e7);
  EXPECT_EQ(critical_velocities(m, 0.0).size(), 1u);
  EXPECT_EQ(critical_velocities(m, 200.0).size(), 2u);
  EXPECT_EQ(critical_velocities(m, 0.999 * m.omega0()).size(), 2u);
  EXPECT_EQ(critical_velocities(m, 1.001 * m.omega0()).size(), 1u);
  const auto near = critical_velocities(m, (1 - 1e-6) * m.omega0());
  ASSERT_EQ(near.size(), 2u);
  EXPECT_LT(near[0].v, 1.0);  // → 0 as ω → √(k_s/m)
  // The two branches separate from the ω = 0 value as ω grows (paper §7, conclusion 4).
  const double v0 = critical_velocities(m, 0.0)[0].v;
  const auto c = critical_velocities(m, 200.0);
  EXPECT_LT(c[0].v, v0);
  EXPECT_GT(c[1].v, v0);
}

TEST(Critical, ResonantFrequencyAndCriticalVelocityAreTheSameCondition) {
  // ω_r(v) and v_cr(ω) are one curve read two ways: round trip to 1e-9.
  const Model m = test::rail(true, 1.6e7);
  for (double v : {50.0, 200.0, 400.0, 700.0}) {
    for (const auto& r : resonant_frequencies(m, v, 5000.0)) {
      bool found = false;
      for (const auto& c : critical_velocities(m, r.omega)) found |= std::abs(c.v - v) < 1e-9 * v;
      EXPECT_TRUE(found) << "v=" << v << " omega_r=" << r.omega;
    }
  }
}

TEST(Critical, DampingIsIgnoredAndBadInputRefused) {
  EXPECT_EQ(critical_velocities(test::rail(true, 1.6e7, 0.3), 0.0)[0].v,
            critical_velocities(test::rail(true, 1.6e7, 0.0), 0.0)[0].v);
  EXPECT_THROW(critical_velocities(test::rail(), -1.0), InputError);
}
