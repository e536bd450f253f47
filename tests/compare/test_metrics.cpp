#include <gtest/gtest.h>

#include "tbeam/compare/gate.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam::compare;
using cplx = std::complex<double>;

namespace {
Series series(const std::vector<double>& x, double scale, double phase) {
  Series s;
  s.x1 = x;
  for (auto& q : s.q)
    for (double xi : x)
      q.push_back(scale * std::polar(1.0, phase) * cplx(std::exp(-xi * xi), 0.5 * xi));
  return s;
}
}  // namespace

TEST(Metrics, KnownScalingAndPhase) {
  std::vector<double> x;
  for (int i = -20; i <= 20; ++i) x.push_back(0.1 * i);
  const Series ref = series(x, 1.0, 0.0);
  const auto e = errors(series(x, 1.01, 0.0), ref, 0.0);  // uniformly 1 % too large
  EXPECT_NEAR(e.q[0].rel_l2, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].rel_max, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].amp_max, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].phase_max_deg, 0.0, 1e-12);
  const auto p = errors(series(x, 1.0, 0.02), ref, 0.0);  // rotated by 0.02 rad
  EXPECT_NEAR(p.q[1].phase_max_deg, 0.02 * 180 / M_PI, 1e-10);
  EXPECT_NEAR(p.q[1].rel_max, 2 * std::sin(0.01), 1e-12);
}

TEST(Metrics, ExcludedZoneAndGridCheck) {
  std::vector<double> x = {-1, -0.5, 0, 0.5, 1};
  Series ref = series(x, 1.0, 0.0), bad = ref;
  bad.q[0][2] *= 2.0;  // an error only at x1 = 0
  EXPECT_GT(errors(bad, ref, 0.0).q[0].rel_max, 0.5);
  EXPECT_EQ(errors(bad, ref, 0.3).q[0].rel_max, 0.0);
  EXPECT_EQ(errors(bad, ref, 0.3).points, 4u);
  Series shifted = ref;
  shifted.x1[1] += 0.01;
  EXPECT_THROW(errors(shifted, ref, 0.0), tbeam::InputError);
}

TEST(Gate, PassFailNaNAndAbsentQuantities) {
  std::vector<double> x = {-1, 0, 1};
  const Series ref = series(x, 1.0, 0.0);
  GateOptions g;
  Series s = series(x, 1.005, 0.0);
  auto e = errors(s, ref, 0.0);
  EXPECT_TRUE(apply_gate(e, e, s, g).pass);
  s = series(x, 1.02, 0.0);
  e = errors(s, ref, 0.0);
  EXPECT_FALSE(apply_gate(e, e, s, g).pass);
  s.q[0][0] = cplx(std::nan(""), 0);
  e = errors(s, ref, 0.0);
  EXPECT_FALSE(apply_gate(e, e, s, g).quantity_pass[0]);  // NaN never passes
  s = series(x, 1.0, 0.0);
  s.present = {true, true, false, false};
  s.q[2].assign(3, cplx(1e9, 0));  // garbage in an absent quantity is ignored
  e = errors(s, ref, 0.0);
  EXPECT_TRUE(apply_gate(e, e, s, g).pass);
  g.norm = "linf";
  EXPECT_THROW(check(g), tbeam::InputError);
}
