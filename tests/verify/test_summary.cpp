// `tbeam summary`'s findings (verify/summary.hpp) without the executable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tbeam/core/range.hpp"
#include "tbeam/verify/summary.hpp"

using namespace tbeam;
using namespace tbeam::verify;

namespace {

ResolvedCase paper_case(const std::vector<std::string>& sets = {}) {
  return resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_paper.toml", sets);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST(Summary, TheIndependentCheckSupportsTheCorrectedFormulation) {
  const Summary s = summarize(paper_case(), parse_range("-20:20:0.1", "x1"));
  ASSERT_EQ(s.check.outcome, IndependentCheck::Outcome::checked);
  EXPECT_GT(s.check.evaluations, 0);
  EXPECT_EQ(s.check.supports, Supports::corrected);
  for (int k = 0; k < compare::kQuantities; ++k) EXPECT_LT(s.check.corrected[k], s.check.paper[k]);
}

TEST(Summary, ThePrintedStiffnessScalesATransverseLoadsResponseByItsFactor) {
  // docs/theory.md, load jump conditions: the printed K scales Φ, Ψ, M, V by
  // 1 - m v²/(k'AG - N) for a force load.
  const Summary s = summarize(paper_case(), parse_range("-20:20:0.1", "x1"));
  ASSERT_EQ(s.x1.size(), s.corrected.size());
  for (int k = 0; k < compare::kQuantities; ++k) {
    EXPECT_NEAR(s.peaks_paper[k].value / s.peaks_corrected[k].value, s.printed_k_factor, 1e-9);
    EXPECT_EQ(s.peaks_paper[k].x1, s.peaks_corrected[k].x1);
  }
}

TEST(Summary, TheUndampedCaseIsNotCheckedAndItsSpeedIsCritical) {
  // ω away from ω_r so that K stays regular without damping.
  const Summary s =
      summarize(paper_case({"foundation.xi=0", "load.omega=100"}), parse_range("-2:2:0.5", "x1"));
  EXPECT_EQ(s.check.outcome, IndependentCheck::Outcome::undamped);
  EXPECT_FALSE(s.undamped.critical_static.empty());
  const Summary at_resonance = summarize(paper_case(), parse_range("-2:2:0.5", "x1"));
  bool found = false;  // the case runs at ω = ω_r(v): v is critical at its ω
  for (const auto& p : at_resonance.undamped.critical_at_omega)
    found = found || std::abs(p.v - 200.0) < 1e-6;
  EXPECT_TRUE(found);
}

TEST(Summary, TheFormulationSupportedIsTheOneNearerTheIntegral) {
  const std::array<double, 4> small = {1e-12, 1e-12, 1e-12, 1e-12},
                              large = {1e-2, 1e-2, 1e-2, 1e-2};
  EXPECT_EQ(supported_formulation(small, large), Supports::corrected);
  EXPECT_EQ(supported_formulation(large, small), Supports::paper);
  EXPECT_EQ(supported_formulation(small, small), Supports::both);
  EXPECT_EQ(supported_formulation({kNaN, 0, 0, 0}, large), Supports::undecided);  // no load
}

TEST(Summary, PeaksAreTheLargestMagnitudesAndWhereTheyAre) {
  std::vector<analytic::ResponsePoint> pts(3);
  pts[0].x1 = -1, pts[0].Phi = {3, 4};  // |Φ| = 5
  pts[1].x1 = 0, pts[1].Phi = {1, 0}, pts[1].V = {0, -2};
  pts[2].x1 = 1, pts[2].Phi = {0, 2};
  const Peaks p = peaks(pts);
  EXPECT_EQ(p[0].value, 5.0);
  EXPECT_EQ(p[0].x1, -1.0);
  EXPECT_EQ(p[3].value, 2.0);
  EXPECT_EQ(p[3].x1, 0.0);
  EXPECT_EQ(p[1].value, 0.0);
}
