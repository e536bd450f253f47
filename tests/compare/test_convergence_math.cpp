// Observed order, least-squares slope, Richardson and GCI on manufactured data
// (closed-form references: e = C h^p and f = f* + C h^p exactly).
#include <gtest/gtest.h>

#include <cmath>

#include "tbeam/compare/convergence.hpp"

using namespace tbeam::compare;

TEST(Convergence, OrdersOfAPowerLaw) {
  const std::vector<double> h = {0.4, 0.2, 0.1, 0.05};
  std::vector<double> e;
  for (double x : h) e.push_back(3.0 * std::pow(x, 2.5));
  for (double p : observed_orders(h, e)) EXPECT_NEAR(p, 2.5, 1e-12);
  EXPECT_NEAR(fitted_order(h, e), 2.5, 1e-12);
}

TEST(Convergence, RichardsonRecoversTheLimitAndOrder) {
  // Unequal refinement ratios exercise the fixed-point iteration for p.
  const std::vector<double> h = {0.3, 0.17, 0.1};
  std::vector<double> f;
  for (double x : h) f.push_back(7.0 - 2.0 * std::pow(x, 2.0));
  const auto r = richardson(h, f);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->order, 2.0, 1e-9);
  EXPECT_NEAR(r->extrapolated, 7.0, 1e-12);
  // GCI_fine = 1.25 |ε21/f1| / (r^p − 1), Roache.
  const double f1 = f[2], f2 = f[1], r21 = 0.17 / 0.1;
  EXPECT_NEAR(r->gci_fine, 1.25 * std::abs((f2 - f1) / f1) / (r21 * r21 - 1.0), 1e-12);
  EXPECT_FALSE(r->oscillatory);
}

TEST(Convergence, DegenerateInputs) {
  EXPECT_FALSE(richardson({0.1, 0.2}, {1, 2}).has_value());
  EXPECT_FALSE(
      richardson({0.1, 0.2, 0.4}, {1, 1, 1}).has_value());  // no change: nothing to extrapolate
  EXPECT_TRUE(std::isnan(observed_orders({0.2, 0.1}, {0.0, 0.0})[0]));
}
