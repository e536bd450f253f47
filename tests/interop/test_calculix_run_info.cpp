// The CalculiX run information's case fingerprint: every physical value of
// the case a deck was exported from, written round-trip exact and compared
// with the case judged (results of another case are refused, not only of
// another v or ω), and the stated element size of an order study.
#include <gtest/gtest.h>

#include <sstream>

#include "input_errors.hpp"
#include "tbeam/interop/calculix_run_info.hpp"

using namespace tbeam;
using namespace tbeam::interop;

namespace {

Model rail() {
  Model md;
  md.E = 2.0e11, md.G = 7.69e10, md.A = 7.686e-3, md.I = 3.06e-5, md.kappa = 1.0;
  md.m = 60.34, md.J = 0.240231, md.N = 0.0, md.ks = 1.6e7, md.cd = 5892.3;
  return md;
}

const MovingLoad kLoad{-1e4, 0.0, 200.0, 0.0};

}  // namespace

TEST(CalculixRunInfo, TheFingerprintRoundTripsAndNamesTheValueThatDiffers) {
  CalculixRunInfo info;
  info.x_start = 61.5;
  info.dt = 2.5e-4;
  info.h = 0.2;
  info.case_values = case_fingerprint(rail(), kLoad);
  EXPECT_EQ(info.case_values.size(), 14u);
  std::ostringstream out;
  write_calculix_run_info(out, info);
  const auto back = parse_calculix_run_info(out.str(), "beam.tbeam.json");
  EXPECT_EQ(back.case_values, info.case_values);  // round-trip exact
  EXPECT_EQ(back.h, 0.2);
  EXPECT_EQ(fingerprint_difference(back.case_values, case_fingerprint(rail(), kLoad)), "");
  Model heavier = rail();
  heavier.m *= 1.03;  // a density 3 % off: the same v and ω
  const std::string d = fingerprint_difference(back.case_values, case_fingerprint(heavier, kLoad));
  EXPECT_NE(d.find("beam.m"), std::string::npos) << d;
  MovingLoad stronger = kLoad;
  stronger.F0 *= 2;
  EXPECT_NE(
      fingerprint_difference(back.case_values, case_fingerprint(rail(), stronger)).find("load.F0"),
      std::string::npos);
  // A run information written by hand without it is not checked.
  EXPECT_EQ(fingerprint_difference({}, case_fingerprint(heavier, kLoad)), "");
}

TEST(CalculixRunInfo, AFingerprintWithAnUnknownKeyOrANonNumberIsRefused) {
  const std::string head =
      R"({"format": "tbeam-calculix-run", "version": 1, "x_start": 1, "dt": 1e-4, )";
  for (const std::string c : {R"("case": {"beam.rho": 1})", R"("case": {"beam.m": "60"})",
                              R"("case": [1])", R"("h": -0.2)"})
    tbeam::test::expect_input_error([&] { parse_calculix_run_info(head + c + "}", "f.json"); },
                                    "--fe-results");
}
