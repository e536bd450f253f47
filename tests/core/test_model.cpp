#include <gtest/gtest.h>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model.hpp"
#include "uic60_rail.hpp"

namespace {
tbeam::Model rail() {
  return tbeam::uic60_rail();
}
std::string field_of(const tbeam::Model& m, const tbeam::MovingLoad& L) {
  try {
    tbeam::validate(m, L);
  } catch (const tbeam::InputError& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(Model, DerivedSpeeds) {
  const auto m = rail();
  EXPECT_DOUBLE_EQ(m.shear_wave_speed(), std::sqrt(0.2 * 7.686e-3 * 7.69e10 / 60.34));
  EXPECT_DOUBLE_EQ(m.bar_speed(), std::sqrt(2e11 * 3.06e-5 / 0.241));
  EXPECT_DOUBLE_EQ(m.xi(), 0.0);
  EXPECT_DOUBLE_EQ(m.cd_for_xi(0.1) / (2.0 * std::sqrt(m.m * m.ks)), 0.1);
}

TEST(Model, ValidationNamesTheField) {
  tbeam::MovingLoad L;
  L.F0 = -1e4;
  L.v = 100;
  auto m = rail();
  EXPECT_EQ(field_of(m, L), "");
  m.ks = -1.0;
  EXPECT_EQ(field_of(m, L), "foundation.ks");
  m = rail();
  m.N = m.kAG();
  EXPECT_EQ(field_of(m, L), "beam.N");
  m = rail();
  L.v = m.shear_wave_speed();
  EXPECT_EQ(field_of(m, L), "load.v");  // trap 5: k'AG - N - m v^2 = 0
  L.v = -1.0;
  EXPECT_EQ(field_of(m, L), "load.v");
}

namespace {
std::string message_of(const tbeam::Model& m) {
  try {
    tbeam::validate(m);
  } catch (const tbeam::InputError& e) {
    return e.field() + ": " + e.what();
  }
  return "";
}
}  // namespace

TEST(Model, DerivedSpeedsAndFrequencyMustBeFiniteAndPositive) {
  // Issue reproducers: beam.m = 1e-308 (subnormal, > 0) passed every product
  // check, but (k'AG - N)/m overflows, so summary printed a shear-wave speed of
  // inf and a critical velocity of 0.00 and exited 0; beam.J = 1e-308 gave a
  // bar speed of inf. Each is refused, naming the key and the quantity.
  auto m = rail();
  EXPECT_EQ(message_of(m), "");
  m.m = 1e-308;
  EXPECT_EQ(message_of(m).rfind("beam.m: ", 0), 0u) << message_of(m);
  EXPECT_NE(message_of(m).find("shear-wave speed"), std::string::npos) << message_of(m);
  EXPECT_NE(message_of(m).find("overflows"), std::string::npos) << message_of(m);
  m = rail();
  m.J = 1e-308;
  EXPECT_EQ(message_of(m).rfind("beam.J: ", 0), 0u) << message_of(m);
  EXPECT_NE(message_of(m).find("bar speed"), std::string::npos) << message_of(m);
  // J = 0 (no rotary inertia): the bar speed is infinite by definition, allowed.
  m = rail();
  m.J = 0.0;
  EXPECT_EQ(message_of(m), "");
  // k_s/m overflows while m k_s and the rest stay in range.
  m = rail();
  m.m = 1e-300;
  m.ks = 1e10;
  EXPECT_EQ(message_of(m).rfind("beam.m: ", 0), 0u) << message_of(m);
  // A tension N so large that (k'AG - N)/m overflows names N.
  m = rail();
  m.N = -1.7e308;
  m.m = 1e-3;
  EXPECT_EQ(message_of(m).rfind("beam.N: ", 0), 0u) << message_of(m);
}
