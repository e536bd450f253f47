// The physical inputs (core/physical_input.hpp): one list, its keys, and the
// field each input is scaled through.
#include <gtest/gtest.h>

#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/physical_input.hpp"

using namespace tbeam;

TEST(PhysicalInput, EachNameIsFoundAtItsPlaceAndUnknownNamesAreNot) {
  const auto& inputs = physical_inputs();
  ASSERT_EQ(inputs.size(), kPhysicalInputCount);
  for (std::size_t i = 0; i < inputs.size(); ++i)
    EXPECT_EQ(physical_input_index(inputs[i].name), i);
  EXPECT_FALSE(physical_input_index("xi"));  // c_d is the input; ξ follows from it
  EXPECT_STREQ(inputs[physical_input_index("EI").value()].key, keys::kBeamE);
}

TEST(PhysicalInput, ScalingChangesOnlyItsOwnProductOfTheModel) {
  Model md;
  md.E = 2e11, md.G = 8e10, md.A = 7e-3, md.I = 3e-5, md.kappa = 0.4, md.m = 60, md.J = 0.24;
  md.ks = 1e7, md.cd = 1e4;
  MovingLoad L{-1e4, 10.0, 200.0, 300.0};
  Model m = md;
  MovingLoad l = L;
  scale_physical_input(m, l, physical_input_index("k'AG").value(), 1.03);
  EXPECT_DOUBLE_EQ(m.kAG(), 1.03 * md.kAG());
  EXPECT_EQ(m.EI(), md.EI());
  EXPECT_EQ(physical_input_value(m, l, physical_input_index("k'AG").value()), m.kappa);
  scale_physical_input(m, l, physical_input_index("omega").value(), 2.0);
  EXPECT_EQ(l.omega, 600.0);
  EXPECT_EQ(l.v, L.v);
  EXPECT_THROW(scale_physical_input(m, l, kPhysicalInputCount, 2.0), std::out_of_range);
}
