// The closed form's tables (verify/closed_form.hpp) without the executable:
// properties of what they hold, not their formulas again.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "input_errors.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/verify/closed_form.hpp"

using namespace tbeam;
using namespace tbeam::verify;

namespace {

ResolvedCase paper_case(const std::vector<std::string>& sets = {}) {
  return resolve(std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_paper.toml", sets);
}

using test::field_of;

}  // namespace

TEST(ClosedForm, TheWavenumberIntegralAgreesWithTheClosedForm) {
  const ResolvedCase rc = paper_case();
  const std::vector<double> x = {-3.0, -0.5, 0.0, 0.5, 3.0};
  const auto closed = response(rc, x, ResponseMethod::closed);
  const auto integral = response(rc, x, ResponseMethod::wavenumber);
  ASSERT_EQ(closed.size(), x.size());
  ASSERT_EQ(integral.size(), x.size());
  double scale = 0;
  for (const auto& p : integral) scale = std::max(scale, std::abs(p.Phi));
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(closed[i].x1, x[i]);
    EXPECT_LT(std::abs(closed[i].Phi - integral[i].Phi), 1e-8 * scale) << "x1 = " << x[i];
  }
  const CsvTable t = response_table(closed);
  EXPECT_EQ(t.columns().front(), "x1");
  EXPECT_EQ(t.rows(), x.size());
  EXPECT_EQ(t.at(2, 1), closed[2].Phi.real());
}

TEST(ClosedForm, TheTotalStiffnessIsTheSumOfTheHalfBeams) {
  const ResolvedCase rc = paper_case();
  const std::vector<double> v = {0.0, 100.0, 300.0};
  std::vector<CsvTable> t;
  for (auto part : {StiffnessPart::total, StiffnessPart::plus, StiffnessPart::minus})
    t.push_back(stiffness_table(rc, v, part, {}).table);
  for (std::size_t r = 0; r < v.size(); ++r)
    for (std::size_t c = 1; c <= 8; ++c)  // K11_re … K22_im (eq 23: K = K+ + K-)
      EXPECT_NEAR(t[0].at(r, c), t[1].at(r, c) + t[2].at(r, c), 1e-9 * std::abs(t[0].at(r, c)))
          << "row " << r << " column " << t[0].columns()[c];
}

TEST(ClosedForm, ASingularRowIsSkippedAndReportedAndAllSkippedIsAnError) {
  // Undamped, the case's ω is ω_r at its own v = 200 m/s: K is singular there (eq 28).
  const ResolvedCase rc = paper_case({"foundation.xi=0"});
  std::vector<std::string> skipped;
  const auto k = stiffness_table(rc, {190.0, 200.0, 210.0}, StiffnessPart::total,
                                 [&](const std::string& s) { skipped.push_back(s); });
  EXPECT_EQ(k.skipped, 1u);
  EXPECT_EQ(k.table.rows(), 2u);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped[0].rfind("row v = 200 skipped: ", 0), 0u) << skipped[0];
  EXPECT_THROW(stiffness_table(rc, {200.0}, StiffnessPart::total, {}), NumericalError);
}

TEST(ClosedForm, SpeedsAndFrequenciesOutsideTheirRangesAreRefusedNamingTheFlag) {
  const ResolvedCase rc = paper_case();
  const double limit = rc.c.model.limit_speed();
  EXPECT_EQ(field_of([&] { stiffness_table(rc, {limit}, StiffnessPart::total, {}); }), "--v");
  EXPECT_EQ(field_of([&] { critical_table(rc, "-1"); }), "--omega");
  EXPECT_EQ(field_of([&] { critical_table(rc, "0:1e6:1"); }), "--omega");  // over the bound
  EXPECT_EQ(field_of([&] { resonance_table(rc, "100", -1.0); }), "--omega-max");
  EXPECT_EQ(field_of([&] { resonance_table(rc, "-5", 1e4); }), "--v");
}

TEST(ClosedForm, TheCasesSpeedIsCriticalAtItsResonantFrequency) {
  // The paper's case runs at ω = ω_r(v): v is then a critical velocity at ω,
  // and ω a resonant frequency at v.
  const ResolvedCase rc = paper_case();
  const CsvTable c = critical_table(rc, fmt::format("{}", rc.load.omega));
  bool found = false;
  for (std::size_t r = 0; r < c.rows(); ++r) found = found || std::abs(c.at(r, 1) - 200.0) < 1e-6;
  EXPECT_TRUE(found);
  const CsvTable w = resonance_table(rc, "200", 1e4);
  ASSERT_GE(w.rows(), 1u);
  EXPECT_NEAR(w.at(0, 1), rc.omega_r, 1e-9 * rc.omega_r);
}
