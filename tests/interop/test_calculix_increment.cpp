// The deck beside ccx's results must be the run's the run information
// describes: every *DYNAMIC increment of it is the run information's dt
// (interop/calculix_results.hpp), else the results are refused naming the
// deck's line, both values and the run information.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/interop/calculix_results.hpp"

using namespace tbeam;
using namespace tbeam::interop;

namespace {

constexpr double kDt = 2.5e-4;
constexpr int kNodes = 4;

/// A deck of kNodes nodes in set NOUT with one *DYNAMIC step of increment `dt`.
std::string deck(const std::string& dt) {
  std::string d = "*NODE, NSET=NOUT\n";
  for (int i = 1; i <= kNodes; ++i) d += fmt::format("{}, {}., 0., 0.\n", i, i);
  return d + "*STEP, INC=100\n*DYNAMIC, DIRECT, ALPHA=0.\n" + dt + ", 0.01\n*END STEP\n";
}

std::string dat() {
  std::string s = "\n displacements (vx,vy,vz) for set NOUT and time  0.2500000E-03\n\n";
  for (int i = 1; i <= kNodes; ++i)
    s += fmt::format("{:>10} {:13.6E} {:13.6E} {:13.6E}\n", i, 0.0, 1e-3, 0.0);
  return s;
}

std::string frd() {
  std::string s = fmt::format("    1C\n    2C{:>30}{:>37}\n", kNodes, 1);
  for (int i = 1; i <= kNodes; ++i)
    s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}\n", i, 1.0 * i, 0.0, 0.0);
  s += fmt::format(" -3\n  100CL  101{:12.5E}{:>12}{:>20}{:>2}{:>5}{:>10}{:>2}\n", kDt, kNodes, "",
                   1, 1, 1, 1);
  s += " -4  DISP        4    1\n";
  for (int i = 1; i <= kNodes; ++i)
    s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}\n", i, 0.0, 1e-3, 0.0);
  return s + " -3\n 9999\n";
}

CalculixRunInfo run_info() {
  CalculixRunInfo info;
  info.dt = kDt;
  return info;
}

std::string dat_refusal(const std::string& dt) {
  std::istringstream in(dat()), d(deck(dt));
  try {
    read_calculix_dat(in, "run/beam.dat", d, "run/beam.inp", run_info());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CalculixIncrement, ADeckOfAnotherIncrementIsRefused) {
  EXPECT_EQ(dat_refusal("0.00025"), "");
  EXPECT_EQ(dat_refusal("2.5000000000000e-04"), "");  // the deck's 14 digits
  const std::string why = dat_refusal("0.0002");
  EXPECT_NE(why.find("run/beam.inp:8: the *DYNAMIC increment is 0.0002 s, the run information "
                     "run/beam.tbeam.json gives dt = 0.00025 s"),
            std::string::npos)
      << why;
  EXPECT_NE(dat_refusal("2.50001e-4").find("*DYNAMIC increment"), std::string::npos);
  EXPECT_NE(dat_refusal("abc").find("run/beam.inp:8: 'abc' is not a finite number"),
            std::string::npos)
      << dat_refusal("abc");
}

TEST(CalculixIncrement, TheFrdsDeckIsCheckedToo) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "tbeam_increment";
  std::filesystem::create_directories(dir);
  const auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
  };
  write("beam.inp", deck("0.0003"));
  write("beam.frd", frd());  // written after its deck: not older
  const std::string path = (dir / "beam.frd").string();
  try {
    read_calculix_results(path, run_info());
    ADD_FAILURE() << "a deck of dt = 3e-4 s accepted for dt = 2.5e-4 s";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "beam.inp").string() +
                                         ":8: the *DYNAMIC increment is 0.0003 s"),
              std::string::npos)
        << e.what();
  }
  write("beam.inp", deck("0.00025"));
  write("beam.frd", frd());
  EXPECT_EQ(read_calculix_results(path, run_info()).times.size(), 1u);
}
