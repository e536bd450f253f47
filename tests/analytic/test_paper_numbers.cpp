// The paper's printed numbers (§7). Reference: the paper's printed values.
// With unrounded G = E/2.6 and J = m I/A they must round to the printed digits
// (|x − printed| ≤ half a unit of the last printed digit); with the printed,
// rounded G and J they agree to 5e-5 relative (the rounding of G and J moves
// them by ~2e-5).
#include <gtest/gtest.h>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {
constexpr double kHalfUnit = 0.005;             // printed to 2 decimals
constexpr double kPrintedDataTolerance = 5e-5;  // relative, rounded G and J

void check(double computed, double printed, bool rounded_data) {
  if (rounded_data)
    EXPECT_NEAR(computed / printed, 1.0, kPrintedDataTolerance)
        << computed << " vs printed " << printed;
  else
    EXPECT_NEAR(computed, printed, kHalfUnit) << computed << " vs printed " << printed;
}
}  // namespace

class PaperNumbers : public ::testing::TestWithParam<bool> {};

TEST_P(PaperNumbers, ConstantLoadCriticalVelocity) {
  const auto c = critical_velocities(test::rail(GetParam(), 1.6e7), 0.0);
  ASSERT_EQ(c.size(), 1u);
  check(c[0].v, 558.94, GetParam());
}

TEST_P(PaperNumbers, TwoCriticalVelocitiesAt400RadPerSecond) {
  // The paper's text says ω = 200 rad/s; the caption of Fig 8 (400 rad/s) is right.
  const auto c = critical_velocities(test::rail(GetParam(), 1.6e7), 400.0);
  ASSERT_EQ(c.size(), 2u);
  check(c[0].v, 189.77, GetParam());
  check(c[1].v, 821.40, GetParam());
}

TEST_P(PaperNumbers, ResonantFrequencyAt200MetresPerSecond) {
  const auto r = resonant_frequencies(test::rail(GetParam(), 1.6e7), 200.0, 1e4);
  ASSERT_EQ(r.size(), 1u);
  check(r[0].omega, 391.52, GetParam());
}

TEST_P(PaperNumbers, TwoCriticalVelocitiesUpTo407RadPerSecond) {
  // k_s = 1e7: "two values when ω ≤ 407.10 rad/s" — the v = 0 resonance √(k_s/m).
  const Model m = test::rail(GetParam(), 1e7);
  check(m.omega0(), 407.10, false);  // depends on k_s and m only
  EXPECT_EQ(critical_velocities(m, 407.09).size(), 2u);
  EXPECT_EQ(critical_velocities(m, 407.11).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Data, PaperNumbers, ::testing::Values(false, true),
                         [](const auto& i) { return i.param ? "printed_G_J" : "unrounded_G_J"; });
