#include <gtest/gtest.h>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/core/reference_data.hpp"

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
