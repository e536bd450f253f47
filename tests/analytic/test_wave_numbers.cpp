#include <gtest/gtest.h>

#include "rail.hpp"
#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/wave_numbers.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::analytic;

namespace {
// Residual of eq (13) at a polished root relative to the size of its terms
// (|p|⁴ + |A1||p|³ + ... ): a few ulp; 1e-13 leaves margin.
constexpr double kRootResidualTolerance = 1e-13;

double residual(const Coefficients& k, cplx p) {
  const double a = std::abs(p);
  const double size = a * a * a * a + std::abs(k.A1) * a * a * a + std::abs(k.a) * a * a +
                      std::abs(k.A2) * a + std::abs(k.b);
  return std::abs(k.characteristic(p)) / size;
}
}  // namespace

TEST(WaveNumbers, DampedRootsSplitBySignOfRealPart) {
  const Model m = test::rail(true, 1.6e7, 0.1);
  for (double v : {0.0, 100.0, 200.0, 600.0, 900.0, 1300.0})
    for (double w : {0.0, 200.0, 391.5, 1000.0}) {
      const auto wn = wave_numbers(m, v, w);
      EXPECT_GT(wn.p1.real(), 0.0);
      EXPECT_GT(wn.p3.real(), 0.0);
      EXPECT_LT(wn.p2.real(), 0.0);
      EXPECT_LT(wn.p4.real(), 0.0);
      EXPECT_EQ(wn.limiting_absorption, 0);
      for (cplx p : {wn.p1, wn.p2, wn.p3, wn.p4})
        EXPECT_LT(residual(wn.coef, p), kRootResidualTolerance);
    }
}

TEST(WaveNumbers, LimitingAbsorptionAgreesWithVanishingDamping) {
  // Undamped above a critical speed some roots sit on the imaginary axis. Each
  // must go to the side where the same root lies for a small positive damping.
  for (auto [v, w] : {std::pair{600.0, 0.0}, std::pair{900.0, 0.0}, std::pair{300.0, 400.0},
                      std::pair{900.0, 400.0}, std::pair{0.0, 600.0}, std::pair{100.0, 2000.0}}) {
    const auto w0 = wave_numbers(test::rail(true, 1.6e7, 0.0), v, w);
    const auto we = wave_numbers(test::rail(true, 1.6e7, 1e-6), v, w);
    EXPECT_GT(w0.limiting_absorption, 0) << "v=" << v << " w=" << w;
    auto nearest_side = [&](cplx p) {  // +1 rear, -1 front, in the damped set
      double best = 1e300;
      int side = 0;
      for (auto [q, s] :
           {std::pair{we.p1, 1}, std::pair{we.p3, 1}, std::pair{we.p2, -1}, std::pair{we.p4, -1}})
        if (std::abs(q - p) < best) best = std::abs(q - p), side = s;
      return side;
    };
    EXPECT_EQ(nearest_side(w0.p1), 1);
    EXPECT_EQ(nearest_side(w0.p3), 1);
    EXPECT_EQ(nearest_side(w0.p2), -1);
    EXPECT_EQ(nearest_side(w0.p4), -1);
  }
}

TEST(WaveNumbers, CriticalPointIsReportedNotReturned) {
  // v = 0, ω = √(k_s/m), undamped: c = 0, b = 0, p = 0 is a double root shared by
  // front and rear (eq 28 resonance). Must throw with context, not return garbage.
  const Model m = test::rail(true, 1.6e7, 0.0);
  try {
    wave_numbers(m, 0.0, m.omega0());
    FAIL() << "no error at the v = 0 resonance";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("critical"), std::string::npos) << e.what();
  }
  const auto vcr = critical_velocities(m, 0.0);
  ASSERT_EQ(vcr.size(), 1u);
  EXPECT_THROW(wave_numbers(m, vcr[0].v, 0.0), NumericalError);
}

TEST(WaveNumbers, DegenerateSpeedsAreRefused) {
  const Model m = test::rail(true, 1.6e7, 0.1);
  EXPECT_THROW(wave_numbers(m, m.shear_wave_speed(), 0.0), InputError);  // trap 5
  EXPECT_THROW(wave_numbers(m, 1.0001 * m.shear_wave_speed(), 0.0), InputError);
}
