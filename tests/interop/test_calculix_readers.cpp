// The CalculiX readers (interop/calculix_results.hpp) on files written here in ccx's
// own layouts (fixed-width .frd, .dat blocks, the deck's *NODE lines), and the
// run-information file: values and signs come back, times snap to the
// increment grid, and every malformed input is an InputError naming the file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/interop/calculix_results.hpp"

using namespace tbeam;
using namespace tbeam::interop;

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

/// Node i's x in the synthetic decks [m].
std::string num_x(int i) {
  return fmt::format("{}", 0.5 * (i - 1));
}

double w_of(long id, long k) {
  return 1e-4 * std::sin(0.3 * static_cast<double>(id)) * std::cos(0.01 * static_cast<double>(k));
}

/// A .frd in ccx's ASCII layout: node block, then per increment a DISP and a
/// STRESS (section forces) block; times printed with 6 digits as ccx does.
/// `edit(k, id, row)` may change or drop ("") increment k's DISP row of node id.
using RowEdit = std::function<std::string(int k, int id, const std::string& row)>;

std::string frd_text(int nodes, int increments, double t_offset = 0.0, bool forces = true,
                     bool disp_twice = false, const RowEdit& edit = nullptr) {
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
      for (int i = 1; i <= nodes; ++i) {
        const std::string row =
            fmt::format(" -1{:>10}{:12.5E}{:12.5E}{:12.5E}", i, 0.0, copy * w_of(i, k), 0.0);
        const std::string out = edit ? edit(k, i, row) : row;
        if (!out.empty()) s += out + "\n";
      }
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
  const std::string disp = "  100CL  101 2.50000E-04          12\n -4  DISP        4    1\n";
  for (const auto& [bad, where] : std::vector<std::pair<std::string, std::string>>{
           {header + "  100CL  101 nonsense    \n", "bad.frd:16"},
           {header + disp + " -1         x 0.00000E+00 1.00000E+00 0.00000E+00\n", "bad.frd:18"},
           {header + disp + " -1       2.5 0.00000E+00 1.00000E+00 0.00000E+00\n",
            "bad.frd:18"},                                         // a node id is a whole number
           {header + "  100CL  101 2.50000E-04\n", "bad.frd:16"},  // no node count
           {header + disp, "ends inside the block opened at bad.frd:16"},
           {header + header, "bad.frd:17"},  // a second node block
           {std::string("binary\0data", 11), "bad.frd:1"},
           {" -1 garbage\n", "bad.frd:1"},  // a row outside any block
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
    dat += fmt::format("\n displacements (vx,vy,vz) for set NBEAM and time  {:.7E}\n\n", k * kDt);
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

// "A file that is not what the format says is refused with file:line, not
// partly read": one test per way a ccx file was found partly read.

/// "run.frd:N" / "run.dat:N" for the first line of `text` containing `needle`.
std::string line_of(const std::string& text, const std::string& path, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return "(not in the text: " + needle + ")";
  return fmt::format("{}:{}", path, 1 + std::count(text.begin(), text.begin() + at, '\n'));
}

/// A deck as the exporter writes it: *NODE lines, the output set NOUT by
/// GENERATE, nodes 1 … nodes.
std::string dat_deck(int nodes) {
  std::string deck = "*NODE, NSET=NBEAM\n";
  for (int i = 1; i <= nodes; ++i) deck += fmt::format("{}, {}, 0., 0.\n", i, num_x(i));
  return deck +
         fmt::format("*NSET, NSET=NOUT, GENERATE\n1, {}, 1\n*NODE PRINT, NSET=NOUT\nU\n", nodes);
}

/// A .dat in ccx's layout (a blank line, the header, a blank line, the rows)
/// for set NOUT; `edit` as for frd_text.
std::string dat_text(int nodes, int increments, const RowEdit& edit = nullptr, int stride = 1) {
  std::string dat;
  for (int k = stride; k <= increments; k += stride) {
    dat += fmt::format("\n displacements (vx,vy,vz) for set NOUT and time  {:.7E}\n\n", k * kDt);
    for (int i = 1; i <= nodes; ++i) {
      const std::string row =
          fmt::format("{:>10} {:13.6E} {:13.6E} {:13.6E}", i, 1e-20, w_of(i, k), -1e-20);
      const std::string out = edit ? edit(k, i, row) : row;
      if (!out.empty()) dat += out + "\n";
    }
  }
  return dat;
}

std::string read_dat(const std::string& dat, const CalculixRunInfo& info, int nodes = 8) {
  std::istringstream in(dat), deck(dat_deck(nodes));
  return refusal([&] { read_calculix_dat(in, "run.dat", deck, "run.inp", info); });
}

std::string read_frd(const std::string& frd, const CalculixRunInfo& info) {
  std::istringstream in(frd);
  return refusal([&] { read_calculix_frd(in, "run.frd", info); });
}

/// Replaces characters [from, from + n) of a row.
RowEdit at(int k_bad, int id_bad, std::size_t from, std::size_t n, const std::string& with) {
  return [=](int k, int id, const std::string& row) {
    return k == k_bad && id == id_bad ? row.substr(0, from) + with + row.substr(from + n) : row;
  };
}

TEST(CalculixReadersRefuse, DatNanInfOrGarbageInAnyColumnNamingFileLineAndColumn) {
  // vx and vz are not used, yet a row with NaN there is not a ccx row
  EXPECT_EQ(read_dat(dat_text(8, 4), info_with_forces()), "");
  for (const auto* value : {"NaN", "nan", "inf", "-inf", "garbage", "1.0E+999"})
    for (const int column : {2, 3, 4}) {
      const std::string cell = fmt::format("{:>13}", value);
      const std::string dat = dat_text(8, 4, at(3, 5, 11 + 14 * (column - 2), 13, cell));
      const std::string why = read_dat(dat, info_with_forces());
      EXPECT_NE(why.find(line_of(dat, "run.dat", cell) + ": column " + std::to_string(column)),
                std::string::npos)
          << value << " in column " << column << ": '" << why << "'";
    }
}

TEST(CalculixReadersRefuse, DatExtraColumnOrTrailingJunkNamingTheLine) {
  for (const auto* extra : {"  1.000000E+00", " xyz", " 7"}) {
    std::string edited;
    const std::string dat = dat_text(8, 4, [&](int k, int id, const std::string& row) {
      return k == 2 && id == 6 ? edited = row + extra : row;
    });
    const std::string why = read_dat(dat, info_with_forces());
    EXPECT_NE(why.find(line_of(dat, "run.dat", edited + "\n") + ": expected a displacement row"),
              std::string::npos)
        << why;
  }
}

TEST(CalculixReadersRefuse, FrdNanInAnUnusedColumnOrAnExtraColumnNamingTheLine) {
  for (const auto& [edit, needle] : std::vector<std::pair<RowEdit, std::string>>{
           {at(3, 5, 13, 12, "         NaN"), "NaN"},                 // D1, not used
           {at(3, 5, 37, 12, "     garbage"), "garbage"},             // D3, not used
           {at(3, 5, 49, 0, " 1.00000E+00"), "E+00 1.00000E+00"}}) {  // a fourth value
    const std::string frd = frd_text(12, 5, 0.0, true, false, edit);
    const std::string why = read_frd(frd, info_with_forces());
    EXPECT_NE(why.find(line_of(frd, "run.frd", needle)), std::string::npos) << why;
  }
}

TEST(CalculixReadersRefuse, FrdCorruptedRowMarkerNamingTheLine) {
  const std::string frd = frd_text(12, 5, 0.0, true, false, at(3, 5, 0, 3, " x1"));
  const std::string why = read_frd(frd, info_with_forces());
  EXPECT_NE(why.find(line_of(frd, "run.frd", " x1") + ": neither a data row"), std::string::npos)
      << why;
  // the end marker corrupted: the next block's header falls inside this one
  std::string no_end = frd_text(12, 5);
  no_end.replace(no_end.find(" -3\n    1PSTEP", no_end.find("    1PSTEP")), 3, " x3");
  EXPECT_NE(read_frd(no_end, info_with_forces()).find(line_of(no_end, "run.frd", " x3")),
            std::string::npos);
}

TEST(CalculixReadersRefuse, ANodeMissingAtOneTimeOrAtEveryTime) {
  const auto drop = [](int k_bad) {
    return [k_bad](int k, int id, const std::string& row) {
      return id == 7 && (k_bad == 0 || k == k_bad) ? "" : row;
    };
  };
  // .frd: each block has as many rows as its "  100C" header declares, and
  // the nodes of the first block read
  for (const int k : {0, 3}) {
    const std::string frd = frd_text(12, 5, 0.0, true, false, drop(k));
    const std::string why = read_frd(frd, info_with_forces());
    const std::string block = line_of(frd, "run.frd", k ? "  100CL  101 7.5" : "  100CL");
    EXPECT_NE(why.find(block), std::string::npos) << k << ": " << why;
    EXPECT_NE(why.find(k ? "node 7 is missing" : "11 rows, its header declares 12"),
              std::string::npos)
        << why;
  }
  // .dat: each block lists the deck's set its header names (NOUT)
  for (const int k : {0, 3}) {
    const std::string dat = dat_text(8, 5, drop(k));
    const std::string why = read_dat(dat, info_with_forces());
    EXPECT_NE(why.find(line_of(dat, "run.dat", k ? "time  7.5" : "displacements") +
                       ": this block lists 7 nodes, the deck's set NOUT has 8: node 7 is missing"),
              std::string::npos)
        << k << ": " << why;
  }
  // a node not in the set
  const std::string dat = dat_text(8, 5, at(2, 7, 0, 10, fmt::format("{:>10}", 9)));
  EXPECT_NE(read_dat(dat, info_with_forces()).find(": node 9 is not one of the deck's set NOUT"),
            std::string::npos);
}

TEST(CalculixReadersRefuse, ASampledTimeMissingNamingTheGap) {
  std::string frd = frd_text(4, 6, 0.0, false);  // drop increment 4's block
  const auto from = frd.find("    1PSTEP", frd.find("  100CL  101 7.5"));
  frd.erase(from, frd.find("    1PSTEP", from + 1) - from);
  const std::string why = read_frd(frd, info_with_forces());
  EXPECT_NE(
      why.find(line_of(frd, "run.frd", "1.25000E-03") + ": t = 0.00125 s follows t = 0.00075 s (" +
               line_of(frd, "run.frd", "7.50000E-04") + "): 1 output time(s)"),
      std::string::npos)
      << why;
  // the same in a .dat
  std::string dat = dat_text(4, 6);
  const auto d = dat.find("\n displacements", dat.find("time  7.5"));
  dat.erase(d, dat.find("\n displacements", d + 1) - d);
  EXPECT_NE(read_dat(dat, info_with_forces(), 4).find("follows t = 0.00075 s"), std::string::npos);
  // with the run information's output_dt: every spacing must be it
  auto info = info_with_forces();
  info.output_dt = kDt;
  const std::string every_other = dat_text(4, 8, nullptr, 2);
  EXPECT_EQ(read_dat(every_other, info_with_forces(), 4), "");  // uniform: taken
  EXPECT_NE(read_dat(every_other, info, 4).find("1 output time(s) every 0.00025 s missing"),
            std::string::npos)
      << read_dat(every_other, info, 4);
  info.output_dt = 2 * kDt;
  EXPECT_EQ(read_dat(every_other, info, 4), "");
  // the first output times of the sampling missing: more than one spacing after t_min
  info = info_with_forces();
  info.t_min = 0.5 * kDt;
  EXPECT_NE(read_frd(frd_text(4, 6, 2 * kDt), info).find("the results begin at"),
            std::string::npos);
  EXPECT_EQ(read_frd(frd_text(4, 6), info), "");
}

TEST(CalculixReadersRefuse, DatCorruptedRowThatLooksLikeAHeaderNamingTheLine) {
  for (const auto* bad : {"  x  5  1.0E-20  1.0E-20  1.0E-20", " forces (fx,fy,fz) for set NOUT",
                          " displacements (vx,vy,vz) for set NOUT and time  0.7500000E-03"}) {
    const std::string dat = dat_text(8, 4, [&](int k, int id, const std::string& row) {
      return k == 3 && id == 4 ? std::string(bad) : row;
    });
    const std::string why = read_dat(dat, info_with_forces());
    EXPECT_NE(why.find(line_of(dat, "run.dat", bad)), std::string::npos) << bad << ": " << why;
  }
  // a row after the block's closing blank line, without a header
  std::string dat = dat_text(8, 4);
  dat.insert(dat.find("\n displacements", 10), "\n         3  0.0  0.0  0.0\n");
  EXPECT_NE(read_dat(dat, info_with_forces()).find("outside any block"), std::string::npos);
}

TEST(CalculixReadersRefuse, ButTakeFortransThreeDigitExponentsAndTheDecksSets) {
  // Fortran's E13.6 of 1e-120 is "1.000000-120"
  const std::string dat = dat_text(8, 4, at(2, 3, 11, 13, " 1.000000-120"));
  std::istringstream in(dat), deck(dat_deck(8));
  EXPECT_NO_THROW(read_calculix_dat(in, "run.dat", deck, "run.inp", info_with_forces()));
  // NOUT from a stepped GENERATE and a nested set: nodes 2, 4, 6, 8
  std::string odd = "*NODE, NSET=NALL\n";
  for (int i = 1; i <= 8; ++i) odd += fmt::format("{}, {}, 0., 0.\n", i, num_x(i));
  odd += "*NSET, NSET=NEVEN, GENERATE\n2, 8, 2\n*NSET, NSET=NOUT\nNEVEN,\n";
  const std::string even =
      dat_text(8, 4, [](int, int id, const std::string& row) { return id % 2 ? "" : row; });
  std::istringstream in2(even), deck2(odd);
  EXPECT_EQ(read_calculix_dat(in2, "run.dat", deck2, "run.inp", info_with_forces()).x[0].size(),
            4u);
  std::istringstream in3(dat_text(8, 4)), deck3(odd);  // nodes 1, 3, … are not in NOUT
  EXPECT_NE(refusal([&] {
              read_calculix_dat(in3, "run.dat", deck3, "run.inp", info_with_forces());
            }).find("run.dat:4: node 1 is not one of the deck's set NOUT"),
            std::string::npos);
}

TEST(CalculixReadersRefuse, NodeSetsThatNameEachOtherTwiceOverAreBounded) {
  // S_k = S_{k-1}, S_{k-1} for k = 1 … 32 over a set of no node: 2^33 items
  // at no cost before every item counted against the bound (found by review).
  std::string deck = dat_deck(8) + "*NSET, NSET=S0\n999999\n";
  for (int k = 1; k <= 32; ++k) deck += fmt::format("*NSET, NSET=S{0}\nS{1}, S{1}\n", k, k - 1);
  std::istringstream in("\n displacements (vx,vy,vz) for set S32 and time  2.5000000E-04\n\n"),
      d(deck);
  const std::string why =
      refusal([&] { read_calculix_dat(in, "run.dat", d, "run.inp", info_with_forces()); });
  EXPECT_NE(why.find("more than"), std::string::npos) << why;
}

TEST(CalculixRunInformation, RoundTripAndEveryBadFieldNamed) {
  auto info = info_with_forces();
  info.t_min = 0.125;
  info.v = 200;
  info.omega = 391.5;
  info.output_dt = 3 * kDt;
  std::ostringstream out;
  write_calculix_run_info(out, info);
  const auto back = parse_calculix_run_info(out.str(), "run.tbeam.json");
  EXPECT_EQ(back.x_start, info.x_start);
  EXPECT_EQ(back.dt, info.dt);
  EXPECT_EQ(back.t_min, info.t_min);
  EXPECT_EQ(back.v, info.v);
  EXPECT_EQ(back.omega, info.omega);
  EXPECT_EQ(back.output_dt, info.output_dt);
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
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4, "output_dt": 1.5e-4})", "output_dt"},
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4, "output_dt": 0})", "output_dt"},
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4, "section_force": {"M": "SZX"}})",
            "unknown field \"section_force\""},
           // fuzz findings (tests/fuzz/regressions/calculix): a number too large
           // for a double, a format that is not a string — InputErrors, not crashes
           {R"({"format": "tbeam-calculix-run", "version": 1, "x_start": 1e999999, "dt": 1})",
            "JSON"},
           {R"({"format": 333E333, "version": 1})", "JSON"},
           {R"({"format": 3, "version": 1})", "format"},
           // a NUL byte ends nlohmann's parse: what follows it must not be ignored
           {"{" + ok + R"(, "x_start": 1, "dt": 1e-4})" + std::string(1, '\0') + "JUNK", "NUL"},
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
