#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tbeam/core/output.hpp"

namespace fs = std::filesystem;

TEST(FormatExact, RoundTripsRandomDoubles) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = tbeam::format_exact(x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    ++checked;
  }
  EXPECT_GT(checked, 19000);
}

TEST(FormatExact, IsShortest) {
  EXPECT_EQ(tbeam::format_exact(0.1), "0.1");
  EXPECT_EQ(tbeam::format_exact(200.0), "200");
  EXPECT_EQ(tbeam::format_exact(-1e4), "-10000");
  EXPECT_EQ(tbeam::format_exact(1.0 / 3.0), "0.3333333333333333");
}

TEST(CsvTable, WritesHeaderAndExactRows) {
  tbeam::CsvTable t({"a", "b"});
  t.add_row({1.0 / 3.0, -2.5e-300});
  std::ostringstream out;
  t.write(out);
  EXPECT_EQ(out.str(), "a,b\n0.3333333333333333,-2.5e-300\n");
  EXPECT_THROW(t.add_row({1.0}), std::logic_error);
}

TEST(WriteAtomically, LeavesNothingWhenTheWriterFails) {
  const fs::path dir = fs::temp_directory_path() / "tbeam_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.csv").string();
  EXPECT_THROW(tbeam::write_atomically(path,
                                       [](std::ostream& o) {
                                         o << "partial";
                                         throw std::runtime_error("boom");
                                       }),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir)) << "temp or partial file left behind";
  tbeam::write_atomically(path, [](std::ostream& o) { o << "ok\n"; });
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ok");
  fs::remove_all(dir);
}

#include "tbeam/core/json.hpp"

TEST(Json, NumbersAreShortestRoundTrip) {
  nlohmann::json j;
  j["a"] = 0.1;
  j["b"] = 1.0 / 3.0;
  j["c"] = {1, 2.5, "x"};
  j["d"] = true;
  const std::string s = tbeam::dump_exact(j, 0);
  EXPECT_NE(s.find("\"a\": 0.1"), std::string::npos) << s;
  EXPECT_NE(s.find("0.3333333333333333"), std::string::npos) << s;
  EXPECT_EQ(nlohmann::json::parse(s)["b"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(nlohmann::json::parse(s)["c"][2], "x");
}
