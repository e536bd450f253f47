// What a case can detect: the closed form's change under a wrong input,
// against exact facts (the response is linear in F0 and M0) and against the
// detectability a new user measured with ccx (docs/verification.md, "What a
// case can detect"): density 3 % high passed the gate on the CI case (ω = 0,
// ξ = 0.3) and failed it at ω = 300 rad/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tbeam/compare/sensitivity.hpp"
#include "tbeam/compare/verify.hpp"

using namespace tbeam;
using namespace tbeam::compare;

namespace {

/// The CI case of the CalculiX tests: the paper's rail with k' = 1, ξ = 0.3, ω = 0.
Model ccx_fast_rail() {
  Model md;
  md.E = 2.0e11, md.G = 7.69e10, md.A = 7.686e-3, md.I = 3.06e-5, md.kappa = 1.0;
  md.m = 60.34, md.J = 0.240231, md.N = 0.0, md.ks = 1.6e7;
  md.cd = md.cd_for_xi(0.3);
  return md;
}

std::vector<double> window() {
  std::vector<double> x1;
  for (int i = -80; i <= 80; ++i) x1.push_back(0.1 * i);  // |x1| ≤ 8 m as the CI case
  return x1;
}

const InputSensitivity& of(const CaseSensitivity& s, const std::string& name) {
  return *std::find_if(s.inputs.begin(), s.inputs.end(),
                       [&](const InputSensitivity& i) { return i.input.name == name; });
}

}  // namespace

TEST(Sensitivity, TheResponseIsLinearInTheLoad) {
  const MovingLoad L{-1e4, 0.0, 200.0, 0.0};
  const auto s = case_sensitivity(ccx_fast_rail(), L, analytic::Formulation::corrected, window(),
                                  0.6, GateOptions{}, {true, true, true, true});
  // q(1.03 F0) − q(F0) = 0.03 q exactly: rel_max 0.03 up to round-off.
  for (int k = 0; k < kQuantities; ++k) EXPECT_NEAR(of(s, "F0").at_detect[k], 0.03, 1e-12);
  EXPECT_TRUE(of(s, "F0").detectable);
  EXPECT_TRUE(of(s, "M0").zero);  // no couple: no relative error of it exists
  EXPECT_FALSE(std::count(s.undetectable.begin(), s.undetectable.end(), "M0"));
  // the margin: Δ − tol = 0.03 − 0.01, the largest over the gated quantities
  EXPECT_NEAR(of(s, "F0").margin, 0.02, 1e-12);
  EXPECT_TRUE(std::isnan(of(s, "M0").margin));  // no error of a zero input exists
  ASSERT_GE(s.smallest_margin, 0);
  const auto& least = s.inputs[static_cast<std::size_t>(s.smallest_margin)];
  for (const auto& i : s.inputs)
    if (i.detectable) {
      EXPECT_LE(least.margin, i.margin) << i.input.name;
    }
}

TEST(Sensitivity, DensityIsInvisibleAtOmegaZeroAndSeenAtOmega300) {
  const auto gated = std::array<bool, kQuantities>{true, false, false, false};  // ccx: Φ only
  const auto still =
      case_sensitivity(ccx_fast_rail(), {-1e4, 0.0, 200.0, 0.0}, analytic::Formulation::corrected,
                       window(), 0.6, GateOptions{}, gated);
  EXPECT_FALSE(of(still, "m").detectable) << of(still, "m").at_detect[0];
  EXPECT_TRUE(std::count(still.undetectable.begin(), still.undetectable.end(), "m"));
  const auto moving =
      case_sensitivity(ccx_fast_rail(), {-1e4, 0.0, 200.0, 300.0}, analytic::Formulation::corrected,
                       window(), 0.6, GateOptions{}, gated);
  EXPECT_TRUE(of(moving, "m").detectable) << of(moving, "m").at_detect[0];
}
