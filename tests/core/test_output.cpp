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

TEST(WriteOutput, LeavesNothingWhenTheWriterFails) {
  const fs::path dir = fs::temp_directory_path() / "tbeam_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.csv").string();
  EXPECT_THROW(tbeam::write_output(path,
                                   [](std::ostream& o) {
                                     o << "partial";
                                     throw std::runtime_error("boom");
                                   }),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir)) << "temp or partial file left behind";
  tbeam::write_output(path, [](std::ostream& o) { o << "ok\n"; });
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

// ---- special files are written in place, never replaced (issue: --csv /dev/null
// turned /dev/null into a regular file when run as root) ----

#include <sys/stat.h>
#include <unistd.h>

#include <thread>

#include "tbeam/core/error.hpp"

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(WriteOutput, DevNullStaysACharacterDevice) {
  tbeam::write_output("/dev/null", [](std::ostream& o) { o << "discarded\n"; });
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(WriteOutput, FifoIsWrittenInPlace) {
  const fs::path d = fresh_dir("tbeam_fifo_test");
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  tbeam::write_output(fifo.string(), [](std::ostream& o) { o << "through the pipe\n"; });
  reader.join();
  EXPECT_EQ(got, "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
  fs::remove_all(d);
}

TEST(WriteOutput, SymlinkKeepsTheLinkAndReplacesItsTarget) {
  const fs::path d = fresh_dir("tbeam_link_test");
  const fs::path target = d / "real.csv", link = d / "link.csv";
  { std::ofstream(target) << "old\n"; }
  fs::create_symlink(target, link);
  tbeam::write_output(link.string(), [](std::ostream& o) { o << "new\n"; });
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), "new\n");
  // a link to a FIFO is written in place too
  const fs::path fifo = d / "pipe", flink = d / "pipe_link";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(fifo, flink);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  tbeam::write_output(flink.string(), [](std::ostream& o) { o << "x\n"; });
  reader.join();
  EXPECT_EQ(got, "x\n");
  EXPECT_TRUE(fs::is_symlink(flink));
  fs::remove_all(d);
}

TEST(WriteOutput, AFailedWriteNamesTheUsersPath) {
  // /dev/full accepts the open and fails the write with ENOSPC.
  try {
    tbeam::write_output("/dev/full", [](std::ostream& o) { o << std::string(1 << 16, 'x'); });
    FAIL() << "no error on /dev/full";
  } catch (const tbeam::IoError& e) {
    EXPECT_EQ(e.path(), "/dev/full");
    EXPECT_EQ(std::string(e.what()).find(".tmp"), std::string::npos) << e.what();
  }
  const fs::path d = fresh_dir("tbeam_dir_target");
  EXPECT_THROW(tbeam::write_output(d.string(), [](std::ostream& o) { o << "x"; }), tbeam::IoError);
  fs::remove_all(d);
}

TEST(CheckOutput, NamesTheFlagAndThePath) {
  const fs::path d = fresh_dir("tbeam_check_output");
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const tbeam::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NO_THROW(tbeam::check_output_file("-", "--csv"));
  EXPECT_NO_THROW(tbeam::check_output_file((d / "new.csv").string(), "--csv"));
  EXPECT_NO_THROW(tbeam::check_output_file("/dev/null", "--csv"));
  EXPECT_NE(message([&] { tbeam::check_output_file(d.string(), "--csv"); }).find("--csv: "),
            std::string::npos);
  EXPECT_NE(message([&] {
              tbeam::check_output_file((d / "no/x.json").string(), "--json");
            }).find("does not exist"),
            std::string::npos);
  const fs::path file = d / "f";
  { std::ofstream(file) << "x"; }
  EXPECT_NE(
      message([&] { tbeam::check_output_dir(file.string(), "--out"); }).find("is not a directory"),
      std::string::npos);
  EXPECT_NE(
      message([&] { tbeam::check_output_dir((file / "sub").string(), "--out"); }).find("--out: "),
      std::string::npos);
  EXPECT_NO_THROW(tbeam::check_output_dir((d / "a/b/c").string(), "--out"));
  EXPECT_FALSE(fs::exists(d / "a")) << "a check must not create anything";
  fs::remove_all(d);
}
