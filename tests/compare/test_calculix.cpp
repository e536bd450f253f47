// The CalculiX readers (compare/calculix.hpp) on files written here in ccx's
// own layouts (fixed-width .frd, .dat blocks, the deck's *NODE lines), and the
// run-information file: values and signs come back, times snap to the
// increment grid, and every malformed input is an InputError naming the file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tbeam/compare/calculix.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::compare;

namespace {

constexpr double kDt = 2.5e-4;

CalculixRunInfo info_with_forces() {
  CalculixRunInfo info;
  info.x_start = 1.0;
  info.dt = kDt;
  info.M_component = "SZX";
  info.V_component = "-SXX";
  return info;
}

double w_of(long id, long k) {
  return 1e-4 * std::sin(0.3 * static_cast<double>(id)) * std::cos(0.01 * static_cast<double>(k));
}

/// A .frd in ccx's ASCII layout: node block, then per increment a DISP and a
/// STRESS (section forces) block; times printed with 6 digits as ccx does.
std::string frd_text(int nodes, int increments, double t_offset = 0.0, bool forces = true,
                     bool disp_twice = false) {
  std::string s = "    1C\n";
  s += fmt::format("    2C{:>30}{:>37}\n", nodes, 1);
  for (int i = 1; i <= nodes; ++i)
    s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}\n", i, 0.1 * (i - 1), 0.0, 0.0);
  s += " -3\n";
  for (int k = 1; k <= increments; ++k) {
    const double t = k * kDt + t_offset;
    const std::string head = fmt::format(
        "    1PSTEP{:>25}{:>12}{:>12}\n  100CL  101{:12.5E}{:>12}{:>20}{:>2}{:>5}{:>10}{:>2}\n", k,
        1, 1, t, nodes, "", 1, k, 1, 1);
    for (int copy = 1; copy <= (disp_twice ? 2 : 1); ++copy) {
      s += head + " -4  DISP        4    1\n -5  D1          1    2    1    0\n";
      for (int i = 1; i <= nodes; ++i)
        s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}\n", i, 0.0, copy * w_of(i, k), 0.0);
      s += " -3\n";
    }
    if (!forces) continue;
    s += head + " -4  STRESS      6    1\n";
    for (int i = 1; i <= nodes; ++i)  // SXX = 2 i, SZX = 3 i: V = −2 i, M = 3 i
      s += fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}{:12.5E}{:12.5E}{:12.5E}\n", i, 2.0 * i,
                       0.0, 0.0, 0.0, 0.0, 3.0 * i);
    s += " -3\n";
  }
  return s + " 9999\n";
}

TEST(CalculixResults, FrdValuesSignsAndTimesComeBack) {
  std::istringstream in(frd_text(12, 20));
  const auto h = read_calculix_frd(in, "run.frd", info_with_forces());
  ASSERT_EQ(h.times.size(), 20u);
  EXPECT_TRUE(h.has_M && h.has_V && !h.has_theta);
  EXPECT_EQ(h.x_start, 1.0);
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    EXPECT_EQ(h.times[k], static_cast<double>(k + 1) * kDt);  // snapped to whole increments
    ASSERT_EQ(h.x[k].size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) {
      const long id = static_cast<long>(i) + 1;
      EXPECT_NEAR(h.x[k][i], 0.1 * static_cast<double>(i), 1e-12);
      // 6 printed digits: 5e-6 relative
      EXPECT_NEAR(h.w[k][i], w_of(id, static_cast<long>(k) + 1), 5e-6 * 1e-4);
      // whole numbers print exactly in 6 digits (3.60000E+01): M = SZX, V = −SXX exact
      EXPECT_EQ(h.M[k][i], 3.0 * static_cast<double>(id));
      EXPECT_EQ(h.V[k][i], -2.0 * static_cast<double>(id));
    }
  }
}

TEST(CalculixResults, RowsBeforeTheRunsTminAreDropped) {
  auto info = info_with_forces();
  info.t_min = 10.5 * kDt;
  std::istringstream in(frd_text(12, 20));
  const auto h = read_calculix_frd(in, "run.frd", info);
  ASSERT_EQ(h.times.size(), 10u);
  EXPECT_EQ(h.times.front(), 11 * kDt);
  info.t_min = 1.0;  // after the last time: said, not an empty history
  std::istringstream again(frd_text(12, 20));
  EXPECT_THROW(read_calculix_frd(again, "run.frd", info), InputError);
}

TEST(CalculixResults, TimesOffTheIncrementGridAreRefused) {
  // a time 0.3 dt off the grid is not a rounding of k dt: the dt given is wrong
  std::istringstream in(frd_text(12, 5, 0.3 * kDt));
  try {
    read_calculix_frd(in, "run.frd", info_with_forces());
    ADD_FAILURE() << "accepted a time off the increment grid";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("increments dt"), std::string::npos) << e.what();
  }
}

/// The InputError's message, or "" when none was thrown.
template <class F>
std::string refusal(F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CalculixResults, MalformedFrdIsAnInputErrorNamingTheLine) {
  const std::string one = frd_text(12, 1);
  const std::string header = one.substr(0, one.find("    1PSTEP"));
  for (const auto& [bad, where] : std::vector<std::pair<std::string, std::string>>{
           {header + "  100CL  101 nonsense    \n", "bad.frd:16"},
           {header + "  100CL  101 2.50000E-04\n -4  DISP\n -1         x 1.00000E+00\n",
            "bad.frd:18"},
           {header + "  100CL  101 2.50000E-04\n -4  DISP\n -1       2.5 1.00000E+00\n",
            "bad.frd:18"},                   // a node id is a whole number
           {header + header, "bad.frd:17"},  // a second node block
           {std::string("binary\0data", 11), "bad.frd:1"},
           {" -1 garbage\n", "no node block"},
           {std::string(), "no node block"}}) {
    std::istringstream in(bad);
    const auto why = refusal([&] { read_calculix_frd(in, "bad.frd", info_with_forces()); });
    EXPECT_NE(why.find(where), std::string::npos) << "'" << why << "' for\n" << bad;
  }
}

TEST(CalculixResults, AValueGivenTwiceOrMissingIsRefused) {
  // a DISP block written twice (1x, then 2x the values): the verdict must not
  // depend on which copy comes last
  std::istringstream twice(frd_text(12, 3, 0.0, true, true));
  EXPECT_NE(refusal([&] {
              read_calculix_frd(twice, "run.frd", info_with_forces());
            }).find("a second Phi"),
            std::string::npos);
  // the run information names section forces the file does not have
  std::istringstream no_forces(frd_text(12, 3, 0.0, false));
  EXPECT_NE(refusal([&] {
              read_calculix_frd(no_forces, "run.frd", info_with_forces());
            }).find("no section force for M"),
            std::string::npos);
}

TEST(CalculixResults, TheRunMustEndWhereTheRunInformationSays) {
  auto info = info_with_forces();
  info.t_end = 30 * kDt;  // the file stops at 20 increments: unfinished, or another deck's
  std::istringstream in(frd_text(12, 20));
  EXPECT_NE(refusal([&] { read_calculix_frd(in, "run.frd", info); }).find("t_end"),
            std::string::npos);
  info.t_end = 20 * kDt;
  std::istringstream ok(frd_text(12, 20));
  EXPECT_EQ(read_calculix_frd(ok, "run.frd", info).times.size(), 20u);
}

TEST(CalculixResults, TimesTooCoarselyPrintedToTellIncrementsApartAreRefused) {
  // 6 digits at t ~ 5e-3 s resolve 5e-9 s; with dt = 1e-8 the snap would be a guess
  auto info = info_with_forces();
  info.dt = 1e-8;
  std::istringstream in(frd_text(12, 2, 5e-3));
  EXPECT_NE(refusal([&] { read_calculix_frd(in, "run.frd", info); }).find("too coarse"),
            std::string::npos);
}

TEST(CalculixResults, DeckCoordinatesReplaceAndCheckTheFrds) {
  std::map<long, double> deck;
  for (long i = 1; i <= 12; ++i) deck[i] = 0.1 * static_cast<double>(i - 1) + 1e-7;  // 14 digits
  std::istringstream in(frd_text(12, 3));
  const auto h = read_calculix_frd(in, "run.frd", info_with_forces(), &deck, "run.inp");
  EXPECT_EQ(h.x[0][3], deck[4]);
  deck[5] += 1e-3;  // another deck's mesh
  std::istringstream again(frd_text(12, 3));
  const auto why =
      refusal([&] { read_calculix_frd(again, "run.frd", info_with_forces(), &deck, "run.inp"); });
  EXPECT_NE(why.find("not this deck's"), std::string::npos) << why;
}

TEST(CalculixResults, DatDisplacementsWithNodesFromTheDeck) {
  std::string deck = "** a comment\n*NODE, NSET=NBEAM\n";
  for (int i = 1; i <= 6; ++i) deck += fmt::format("{}, {}, 0., 0.\n", i, 0.5 * (i - 1));
  deck += "*NODE PRINT, NSET=NBEAM\nU\n";
  std::string dat;
  for (int k = 1; k <= 3; ++k) {
    dat += fmt::format("\n displacements (vx,vy,vz) for set NOUT and time  {:.7E}\n\n", k * kDt);
    for (int i = 1; i <= 6; ++i)
      dat += fmt::format("{:>10} {:13.6E} {:13.6E} {:13.6E}\n", i, 0.0, w_of(i, k), 0.0);
    dat += "\n forces (fx,fy,fz) for set NOUT and time  1.0\n\n         1  1.0  2.0  3.0\n";
  }
  std::istringstream in(dat), nodes(deck);
  auto info = info_with_forces();
  const auto h = read_calculix_dat(in, "run.dat", nodes, "run.inp", info);
  ASSERT_EQ(h.times.size(), 3u);
  EXPECT_FALSE(h.has_M || h.has_V);
  EXPECT_EQ(h.times[2], 3 * kDt);
  EXPECT_NEAR(h.x[0][5], 2.5, 1e-15);
  EXPECT_NEAR(h.w[1][3], w_of(4, 2), 5e-7 * 1e-4);
}

TEST(CalculixRunInformation, RoundTripAndEveryBadFieldNamed) {
  auto info = info_with_forces();
  info.t_min = 0.125;
  info.v = 200;
  info.omega = 391.5;
  std::ostringstream out;
  write_calculix_run_info(out, info);
  const auto back = parse_calculix_run_info(out.str(), "run.tbeam.json");
  EXPECT_EQ(back.x_start, info.x_start);
  EXPECT_EQ(back.dt, info.dt);
  EXPECT_EQ(back.t_min, info.t_min);
  EXPECT_EQ(back.v, info.v);
  EXPECT_EQ(back.omega, info.omega);
  EXPECT_EQ(back.M_component, "SZX");
  EXPECT_EQ(back.V_component, "-SXX");
  const std::string ok = R"("format": "tbeam-calculix-run", "version": 1)";
  for (const auto& [text, field] : std::vector<std::pair<std::string, std::string>>{
           {"{" + ok + R"(, "dt": 1e-4})", "x_start"},
           {"{" + ok + R"(, "x_start": 1})", "dt"},
           {"{" + ok + R"(, "x_start": 1, "dt": -1})", "dt"},
           {"{" + ok + R"(, "x_start": "1", "dt": 1e-4})", "x_start"},
           {R"({"format": "other", "version": 1, "x_start": 1, "dt": 1e-4})", "format"},
           {R"({"format": "tbeam-calculix-run", "version": 2, "x_start": 1, "dt": 1e-4})",
            "version"},
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4, "section_forces": {"M": "MZ"}})",
            "section_forces"},
           {"[1, 2]", "object"},
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4, "section_force": {"M": "SZX"}})",
            "unknown field \"section_force\""},
           // fuzz findings (tests/fuzz/regressions/calculix): a number too large
           // for a double, a format that is not a string — InputErrors, not crashes
           {R"({"format": "tbeam-calculix-run", "version": 1, "x_start": 1e999999, "dt": 1})",
            "JSON"},
           {R"({"format": 333E333, "version": 1})", "JSON"},
           {R"({"format": 3, "version": 1})", "format"},
           {"{", "JSON"}}) {
    try {
      parse_calculix_run_info(text, "run.tbeam.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("run.tbeam.json"), std::string::npos) << e.what();
    }
  }
}

TEST(CalculixRunInformation, SitsNextToTheResults) {
  EXPECT_EQ(calculix_run_info_path("dir/beam.frd"), "dir/beam.tbeam.json");
  EXPECT_EQ(calculix_run_info_path("beam.dat"), "beam.tbeam.json");
  EXPECT_TRUE(is_calculix_results("x/BEAM.FRD"));
  EXPECT_TRUE(is_calculix_results("b.dat"));
  EXPECT_FALSE(is_calculix_results("b.csv"));
  // a tbeam FE history named *.dat is read as one
  const std::string p = ::testing::TempDir() + "history.dat";
  { std::ofstream(p) << "# tbeam-fe-history 1\n# x_start = 0\nt,x,w\n"; }
  EXPECT_FALSE(is_calculix_results(p));
}

}  // namespace
