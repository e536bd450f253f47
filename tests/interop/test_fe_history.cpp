// The tbeam FE-history CSV (interop/fe_history.hpp): the reader's strict
// header and rows, lenient line ends, and the writer read back exactly.
#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "tbeam/core/error.hpp"
#include "tbeam/interop/fe_history.hpp"

using namespace tbeam;
using namespace tbeam::interop;

namespace {

// Issue reproducers: a non-number or NaN x_start was read as 0 or passed; CRLF
// line ends silently dropped theta; a node given twice at one time gave an
// infinite interpolation weight; a UTF-8 BOM was refused.
TEST(FeHistory, StrictHeaderAndRowsLenientLineEnds) {
  auto parse = [](const std::string& body) {
    // the version line first (after a BOM, if the body starts with one)
    const bool bom = body.rfind("\xEF\xBB\xBF", 0) == 0;
    const std::string text = bom ? "\xEF\xBB\xBF# tbeam-fe-history 1\n" + body.substr(3)
                                 : "# tbeam-fe-history 1\n" + body;
    std::istringstream in(text);
    return read_external_history(in, "mem.csv");
  };
  auto expect = [&](const std::string& text, const std::string& needle) {
    try {
      parse(text);
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string rows = "t,x,w,theta\n0,0,1,2\n0,1,1,2\n";
  expect("# x_start = abc\n" + rows, "x_start");
  expect("# x_start = nan\n" + rows, "x_start");
  expect("# x_start = 1.5 m\n" + rows, "x_start");
  expect("# x_start = 0\nt,x,w\n0,1,1\n0,1,2\n", "appears twice");
  expect("# x_start = 0\nt,x,w\n0,1,1e999\n", "not a finite number");
  expect("# x_start = 0\nt,x,w\n0,1,1x\n", "not a finite number");
  // a cell the header does not name is not ignored (it may hold NaN or junk)
  expect("# x_start = 0\nt,x,w\n0,1,1,nan\n", "mem.csv:4: 4 cells, the header names 3");
  expect("# x_start = 0\nt,x,w\n0,1,1,\n", "mem.csv:4: 4 cells");
  expect("# x_start = 0\nt,x,w\n0,1\n", "mem.csv:4: 2 cells");
  const auto crlf = parse("# x_start = 2\r\nt,x,w,theta\r\n0,0,1,2\r\n0,1,3,4\r\n");
  EXPECT_TRUE(crlf.has_theta);
  EXPECT_EQ(crlf.x_start, 2.0);
  ASSERT_EQ(crlf.theta.size(), 1u);
  EXPECT_EQ(crlf.theta[0][1], 4.0);
  const auto bom = parse("\xEF\xBB\xBF# x_start = 3\nt,x,w\n0,0,1\n");
  EXPECT_EQ(bom.x_start, 3.0);
  expect("# x_start = 1\n# x_start = 2\nt,x,w\n0,0,1\n", "twice");
  std::istringstream no_version("# x_start = 0\nt,x,w\n0,0,1\n");
  EXPECT_THROW(read_external_history(no_version, "v.csv"), InputError);
  std::istringstream v2("# tbeam-fe-history 2\n# x_start = 0\nt,x,w\n0,0,1\n");
  EXPECT_THROW(read_external_history(v2, "v.csv"), InputError);
  std::istringstream endless(std::string(1 << 17, '0'));  // one line, like /dev/zero
  EXPECT_THROW(read_external_history(endless, "zero"), InputError);
}

// What write_fe_history writes, read_external_history reads back to the bit
// (round-trip exact numbers), with the source's control characters replaced.
TEST(FeHistory, WhatIsWrittenReadsBackExactly) {
  const std::vector<std::array<double, 4>> rows = {
      {0.1, 0.0, -1.0 / 3.0, 2e-300}, {0.1, 0.5, 1e-17, -0.1}, {0.2, 0.0, 3.0, 1.0 / 7.0}};
  std::ostringstream out;
  write_fe_history(out, "case\nfile", 61.55, rows);
  EXPECT_NE(out.str().find("from case?file\n"), std::string::npos) << out.str();
  EXPECT_TRUE(starts_as_fe_history(out.str()));
  std::istringstream in(out.str());
  const auto h = read_external_history(in, "mem.csv");
  EXPECT_EQ(h.x_start, 61.55);
  EXPECT_TRUE(h.has_theta);
  ASSERT_EQ(h.times, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(h.x[0], (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(h.w[0], (std::vector<double>{-1.0 / 3.0, 1e-17}));
  EXPECT_EQ(h.theta[0], (std::vector<double>{2e-300, -0.1}));
  EXPECT_EQ(h.w[1], (std::vector<double>{3.0}));
  EXPECT_EQ(h.theta[1], (std::vector<double>{1.0 / 7.0}));
}

}  // namespace
