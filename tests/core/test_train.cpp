// A train's checks (core/train.hpp): what make_train refuses, naming the key,
// and the single load it keeps as today's.
#include <gtest/gtest.h>

#include <cmath>

#include "input_errors.hpp"
#include "tbeam/core/train.hpp"

using namespace tbeam;

TEST(Train, OneLoadAtTheOriginIsTheSingleLoad) {
  EXPECT_TRUE(make_train({0.0}, {}, {}).single());
  EXPECT_TRUE(make_train({0.0}, {1.0}, {0.0}).single());
  EXPECT_FALSE(make_train({0.5}, {}, {}).single());     // off the origin
  EXPECT_FALSE(make_train({0.0}, {2.0}, {}).single());  // scaled
  EXPECT_FALSE(make_train({0.0}, {}, {0.1}).single());  // phased
  const auto t = make_train({0.0, -2.5}, {}, {});
  ASSERT_EQ(t.loads.size(), 2u);
  EXPECT_EQ(t.loads[1].offset, -2.5);
  EXPECT_EQ(t.loads[1].scale, 1.0);  // defaults: all 1, all 0
  EXPECT_EQ(t.loads[1].phase, 0.0);
  EXPECT_EQ(t.min_offset(), -2.5);
  EXPECT_EQ(t.max_offset(), 0.0);
  EXPECT_EQ(LoadTrain{}.members().size(), 1u);
}

TEST(Train, BadTrainsNameTheirKey) {
  using test::expect_input_error;
  expect_input_error([] { make_train({}, {}, {}); }, "load.offsets");
  expect_input_error([] { make_train({0.0, 1.0}, {1.0}, {}); }, "load.scales");
  expect_input_error([] { make_train({0.0, 1.0}, {}, {0.0, 1.0, 2.0}); }, "load.phases");
  expect_input_error([] { make_train({0.0, NAN}, {}, {}); }, "load.offsets");
  expect_input_error([] { make_train({0.0, 1.0}, {1.0, INFINITY}, {}); }, "load.scales");
  expect_input_error([] { make_train({0.0, 1.0}, {}, {0.0, NAN}); }, "load.phases");
  expect_input_error([] { make_train({0.0, 2e4}, {}, {}); }, "load.offsets");
  expect_input_error([] { make_train({0.0, -2.5, 5e-7}, {}, {}); }, "load.offsets");  // coincident
  expect_input_error([] { make_train(std::vector<double>(kMaxTrainLoads + 1, 0.0), {}, {}); },
                     "load.offsets");
  std::vector<double> many;
  for (std::size_t i = 0; i < kMaxTrainLoads; ++i) many.push_back(-2.5 * static_cast<double>(i));
  EXPECT_EQ(make_train(many, {}, {}).loads.size(), kMaxTrainLoads);
}

// φ_i = ω o_i / v: a wheel o_i behind the reference (o_i < 0) reaches the
// same point of the rail, and so the same irregularity, −o_i / v later: its
// force lags by ω (−o_i / v), i.e. its phase is ω o_i / v < 0.
TEST(Train, IrregularityPhasesLagBehind) {
  EXPECT_DOUBLE_EQ(irregularity_phase(-2.5, 100.0, 50.0), -5.0);
  EXPECT_DOUBLE_EQ(irregularity_phase(2.5, 100.0, 50.0), 5.0);
  EXPECT_EQ(irregularity_phase(0.0, 100.0, 50.0), 0.0);
}
