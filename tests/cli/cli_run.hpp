// tests/cli/cli_run.hpp — running the tbeam executable from a test.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tbeam_test {

namespace fs = std::filesystem;

struct Run {
  int code;
  std::string out, err;
};

inline Run run(const std::string& args) {
  const fs::path err =
      fs::temp_directory_path() /
      ("tbeam_cli_stderr_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".txt");
  const std::string cmd = std::string("cd ") + TBEAM_SOURCE_DIR + " && " + TBEAM_BINARY + " " +
                          args + " 2>" + err.string();
  Run r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

inline std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

inline fs::path scratch_dir() {
  // One directory per test: ctest runs the tests of this file in parallel.
  const fs::path d =
      fs::temp_directory_path() /
      ("tbeam_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline const std::string kCase = "cases/uic60_paper.toml";

}  // namespace tbeam_test
