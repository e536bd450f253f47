// tests/cli/gate_integrity.hpp — what the gate-integrity tests share: the
// bad-input expectation (exit 2, the key named, no PASS), a timed run, the
// bound for "no hang".
#pragma once

#include <chrono>
#include <string>

#include "cli_run.hpp"

namespace tbeam_test {

inline const std::string kConstant = "cases/uic60_constant_load.toml";

/// Exit code 2 with the message naming `key`, and nothing on stdout.
inline void expect_bad_input(const std::string& args, const std::string& key) {
  const auto r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find("tbeam: error: " + key + ":"), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << args;
}

inline double seconds_of(const std::string& args, Run* out) {
  const auto t0 = std::chrono::steady_clock::now();
  *out = run(args);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline std::string fmt_name(int i) {
  return "run_0" + std::to_string(i) + ".json";
}

// A reproducer may take at most this long: the project's bound for "no hang".
inline constexpr double kNoHangSeconds = 10.0;

}  // namespace tbeam_test
