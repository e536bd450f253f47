#include <gtest/gtest.h>

#include "tbeam/core/error.hpp"
#include "tbeam/core/range.hpp"

TEST(Range, InclusiveGridWithoutAccumulation) {
  const auto r = tbeam::parse_range("-20:20:0.1", "--x1");
  ASSERT_EQ(r.size(), 401u);
  EXPECT_EQ(r.front(), -20.0);
  EXPECT_DOUBLE_EQ(r.back(), 20.0);
  EXPECT_EQ(r[200], -20.0 + 200 * 0.1);
}

TEST(Range, SingleValue) {
  EXPECT_EQ(tbeam::parse_range("3.5", "--v"), std::vector<double>{3.5});
}

TEST(Range, BadInputNamesTheField) {
  for (const char* bad : {"1:2", "a:2:1", "0:1:0", "2:1:0.1", "0:1:-1", ""}) {
    try {
      tbeam::parse_range(bad, "--omega");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const tbeam::InputError& e) {
      EXPECT_EQ(e.field(), "--omega");
    }
  }
}

TEST(ValueList, ItemsAreNumbersOrRangesInOrderAndErrorsNameTheField) {
  EXPECT_EQ(tbeam::parse_value_list("0.4,0.1:0.3:0.1", "--h"),
            (std::vector<double>{0.4, 0.1, 0.2, 0.3}));
  try {
    tbeam::parse_value_list("0.4,x", "--h");
    FAIL() << "a list with a word in it was read";
  } catch (const tbeam::InputError& e) {
    EXPECT_EQ(e.field(), "--h");
  }
}
