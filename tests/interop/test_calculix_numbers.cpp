// ccx's numbers in its .dat and .frd (interop/src/calculix_text.hpp,
// ccx_values): Fortran's E format drops the E of a three-digit exponent
// ("-1.231589-137" is -1.231589e-137). Exactly that form — a mantissa with a
// point, the exponent's sign and three digits — is read as the number it is;
// anything else that is not a plain decimal is refused naming file:line and
// the column, as any non-number is.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tbeam/core/error.hpp"
#include "tbeam/interop/calculix_results.hpp"

using namespace tbeam;
using namespace tbeam::interop;

namespace {

constexpr double kDt = 2.5e-4;
constexpr int kNodes = 4;

CalculixRunInfo run_info() {
  CalculixRunInfo info;
  info.x_start = 0.0;
  info.dt = kDt;
  return info;
}

/// A .dat of one displacement block for set NOUT, node 2's vy cell `vy`
/// (ccx's row: I10, then 1x E13.6 three times).
std::string dat_with(const std::string& vy) {
  std::string dat = "\n displacements (vx,vy,vz) for set NOUT and time  0.2500000E-03\n\n";
  for (int i = 1; i <= kNodes; ++i)
    dat += fmt::format("{:>10} {:>13} {:>13} {:>13}\n", i, "0.000000E+00",
                       i == 2 ? vy : "1.000000E-03", "0.000000E+00");
  return dat;
}

const std::string kDeck = [] {
  std::string d = "*NODE, NSET=NOUT\n";
  for (int i = 1; i <= kNodes; ++i) d += fmt::format("{}, {}., 0., 0.\n", i, i);
  return d;
}();

/// Node 2's w read from dat_with(vy).
double dat_w(const std::string& vy) {
  std::istringstream in(dat_with(vy)), deck(kDeck);
  return read_calculix_dat(in, "run.dat", deck, "run.inp", run_info()).w[0][1];
}

/// The refusal of dat_with(vy), or "" when it was read.
std::string dat_refusal(const std::string& vy) {
  try {
    (void)dat_w(vy);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A .frd of ccx's ASCII layout, one DISP block; node 2's D2 cell `d2` (E12.5).
std::string frd_with(const std::string& d2) {
  std::string s = fmt::format("    1C\n    2C{:>30}{:>37}\n", kNodes, 1);
  for (int i = 1; i <= kNodes; ++i)
    s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}\n", i, 1.0 * i, 0.0, 0.0);
  s += " -3\n";
  s += fmt::format("  100CL  101{:12.5E}{:>12}{:>20}{:>2}{:>5}{:>10}{:>2}\n", kDt, kNodes, "", 1, 1,
                   1, 1);
  s += " -4  DISP        4    1\n -5  D1          1    2    1    0\n";
  for (int i = 1; i <= kNodes; ++i)
    s += fmt::format(" -1{:>10}{:12.5E}{:>12}{:12.5E}\n", i, 0.0, i == 2 ? d2 : "1.00000E-03", 0.0);
  return s + " -3\n 9999\n";
}

double frd_w(const std::string& d2) {
  std::istringstream in(frd_with(d2));
  return read_calculix_frd(in, "run.frd", run_info()).w[0][1];
}

}  // namespace

TEST(CalculixNumbers, FortransThreeDigitExponentIsTheNumberItIs) {
  // the measured cell (ccx 2.20, a .dat's vy ahead of the load), and the forms
  // of E13.6 / E12.5 with either exponent sign and with no digit before the point
  EXPECT_EQ(dat_w("-1.231589-137"), std::strtod("-1.231589E-137", nullptr));
  EXPECT_EQ(dat_w("1.000000-120"), 1e-120);
  EXPECT_EQ(dat_w("1.500000+100"), 1.5e100);
  EXPECT_EQ(dat_w("-.1231589-136"), std::strtod("-.1231589E-136", nullptr));
  EXPECT_EQ(dat_w("-1.231589E-37"), std::strtod("-1.231589E-37", nullptr));  // ordinary form
  EXPECT_EQ(frd_w("-1.23159-137"), std::strtod("-1.23159E-137", nullptr));
  EXPECT_EQ(frd_w(" 1.23159+101"), 1.23159e101);
}

TEST(CalculixNumbers, NothingElseWithoutAnEIsTakenForOne) {
  // two exponent digits, four, no point, no mantissa digit, a second sign,
  // trailing text: none is Fortran's form, each is refused naming the cell
  const std::string where = "run.dat:5: column 3";  // node 2's row, vy
  for (const char* cell : {"1.0-10", "1.0-1000", "12-100", "1-137", ".-100", "1.0--100",
                           "1.2.3-100", "1.0-100x", "--1.0-100", "1.0-1e0", "0x1.0p-100"}) {
    const std::string why = dat_refusal(cell);
    EXPECT_NE(why.find(where + ": '" + cell + "' is not a finite number"), std::string::npos)
        << cell << ": '" << why << "'";
  }
  // the same in the .frd's fixed-width cells
  for (const char* cell : {"   1.2345-10", "   12345-100", "  1.0-100000"}) {
    std::istringstream in(frd_with(cell));
    try {
      read_calculix_frd(in, "run.frd", run_info());
      ADD_FAILURE() << "accepted '" << cell << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("run.frd:12: column 3"), std::string::npos) << e.what();
    }
  }
}
