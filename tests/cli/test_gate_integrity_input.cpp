// Gate integrity, inputs and messages: no crash or runaway from any count
// key, every message naming the right key or path, parser limits, and
// another code's histories read strictly and bounded.
#include <sys/stat.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>

#include "gate_integrity.hpp"

using namespace tbeam_test;

TEST(GateIntegrity, NoCrashNoRunawayFromCountKeys) {
  expect_bad_input("verify " + kCase + " --set fem.dx1=1e-300", "fem.dx1");
  expect_bad_input("verify " + kCase + " --set fem.dx1=1e-17", "fem.dx1");
  expect_bad_input("fem " + kCase + " --set fem.dt=100000", "fem.dt");
  expect_bad_input("fem " + kCase + " --set fem.dt=1000", "fem.dt");
  expect_bad_input("fem " + kCase + " --set fem.dt=0.5 --set fem.integrator=newmark", "fem.dt");
  expect_bad_input("fem " + kCase + " --set fem.dt=5e-324", "fem.dt");
  expect_bad_input("fem " + kCase + " --set fem.h=1e-7", "fem.h");
  expect_bad_input("fem " + kCase + " --set fem.ramp=100", "fem.ramp");
  // counts of whole computations are bounded too (each bound says why)
  expect_bad_input("critical " + kCase + " --omega 0:1e7:1", "--omega");
  expect_bad_input("resonance " + kCase + " --v 0:1000:0.001", "--v");
  expect_bad_input("converge " + kCase + " --h 0.01:1:0.001", "--h");
  expect_bad_input(
      "fem " + kCase + " --history-x 0:100:0.01 --history " + (scratch_dir() / "h.csv").string(),
      "--history-x");
  expect_bad_input(
      "fem " + kCase + " --history-x 1e9 --history " + (scratch_dir() / "h.csv").string(),
      "--history-x");
  expect_bad_input(
      "fem " + kCase + " --history-x1 -1e9 --history " + (scratch_dir() / "h.csv").string(),
      "--history-x1");
}

TEST(GateIntegrity, MessagesNameTheRightKeyOrPath) {
  expect_bad_input("summary " + kCase + " --set beam.E=1e308", "beam.E");
  expect_bad_input("summary " + kCase + " --set beam.m=1e308", "beam.m");
  expect_bad_input("summary " + kCase + " --set foundation.ks=1e308", "foundation.ks");
  expect_bad_input("summary " + kCase + " --set foundation.xi=1e308", "foundation.xi");
  expect_bad_input("summary " + kCase + " --set beam.G=5e-324", "beam.G");
  // a shear-wave (bar) speed of inf was printed, with exit 0
  expect_bad_input("summary " + kCase + " --set beam.m=1e-308", "beam.m");
  expect_bad_input("summary " + kCase + " --set beam.J=1e-308", "beam.J");
  expect_bad_input("fem " + kCase + " --set fem.x1_max=-1", "fem.x1_max");
  expect_bad_input("summary cases", "CASE");
  expect_bad_input("summary " + kCase + " --set analytic.formulation=1", "analytic.formulation");
  EXPECT_NE(run("summary " + kCase + " --set analytic.formulation=1").err.find("got an integer"),
            std::string::npos);
  const fs::path d = scratch_dir();
  // output paths are checked before any computation: nothing is written
  tbeam_test::Run r;
  const double t = seconds_of("fem " + kCase + " --csv " + (d / "fe.csv").string() + " --json " +
                                  (d / "nodir/x.json").string(),
                              &r);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "fe.csv"));
  EXPECT_LT(t, 1.0) << "the FE run started before the output path was checked";
  { std::ofstream(d / "file") << "x"; }
  expect_bad_input("summary " + kCase + " --out " + (d / "file").string(), "--out");
  expect_bad_input("response " + kCase + " --csv " + d.string(), "--csv");
  expect_bad_input("collect /nonexistent", "DIR");
  expect_bad_input("converge " + kCase + " --h 0.1,0.1", "--h");
}

TEST(GateIntegrity, ParserLimitsAndSilentClamps) {
  const fs::path d = scratch_dir();
  {
    std::ofstream(d / "deep.toml")
        << "x = " << std::string(10000, '[') << std::string(10000, ']') << "\n";
  }
  expect_bad_input("summary " + (d / "deep.toml").string(), (d / "deep.toml").string());
  expect_bad_input("summary " + kConstant + " --set beam.E=" + std::string(3000, '['), "beam.E");
  expect_bad_input("summary " + kConstant + " --set beam.E=99999999999999999999", "beam.E");
  expect_bad_input("summary " + kConstant + " --set beam.E=1e400", "beam.E");
  expect_bad_input("summary " + kConstant + " --set \"$(printf 'beam.E=2e11\\nbeam.I=1')\"",
                   "beam.E");
  expect_bad_input("summary " + kConstant + " --set load.omega_ratio=1e308", "load.omega_ratio");
  expect_bad_input("fem " + kConstant + " --set fem.periods=1e9", "fem.periods");
  EXPECT_NE(run("fem " + kConstant + " --set fem.periods=1e9").err.find("[1, 1000]"),
            std::string::npos);
  expect_bad_input("response " + kConstant + " --x1 -1e308:1e308:1e307", "--x1");
  expect_bad_input("verify " + kConstant + " --set compare.tol_Phi=1e-320", "compare.tol_Phi");
  expect_bad_input("verify " + kConstant + " --set compare.tol_Phi=1e300", "compare.tol_Phi");
  expect_bad_input("fem " + kCase + " --set fem.rtol=1e-320", "fem.rtol");
}

TEST(GateIntegrity, ExternalHistoriesStrictAndBounded) {
  const fs::path d = scratch_dir();
  tbeam_test::Run r;
  const double t = seconds_of("verify " + kConstant + " --fe-results /dev/zero", &r);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_LT(t, kNoHangSeconds);
  { std::ofstream(d / "v2.csv") << "# tbeam-fe-history 2\n# x_start = 0\nt,x,w\n0,0,1\n"; }
  expect_bad_input("verify " + kConstant + " --fe-results " + (d / "v2.csv").string(),
                   "--fe-results");
  // compare.periods names itself and its range
  const auto h = (d / "h.csv").string();
  ASSERT_EQ(run("fem cases/uic60_axial.toml --set fem.integrator=newmark --csv /dev/null "
                "--export-history " +
                h)
                .code,
            0);
  for (const char* p : {"0", "1.5", "100"})
    expect_bad_input(
        "verify cases/uic60_axial.toml --fe-results " + h + " --set compare.periods=" + p,
        "compare.periods");
  expect_bad_input("fem " + kCase + " --history-x 1", "--history-x");
  expect_bad_input("fem " + kCase + " --history-x1 -20:20:0.001 --history " + h + "2",
                   "--history-x1");
}

// ---- findings of a second adversarial review ----

TEST(GateIntegrity, MoreKeysNamedAndHistoriesStricter) {
  expect_bad_input("verify " + kConstant + " --set fem.h=1e-6", "fem.h");
  expect_bad_input("fem " + kConstant + " --x1 -1e9:1e9:1e8", "--x1");
  expect_bad_input("critical " + kConstant + " --omega -1:1:1", "--omega");
  expect_bad_input("verify " + kConstant + " --set load.F0=-1e-320", "load.F0");
  const fs::path d = scratch_dir();
  auto history = [&](const std::string& name, const std::string& head) {
    std::ofstream out(d / name);
    out << head;
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 8; ++i) out << 0.001 * k << ',' << i << ",1e-6\n";
    return (d / name).string();
  };
  for (const std::string head : {"# x_start = 0\n# tbeam-fe-history 1\nt,x,w\n",
                                 "# tbeam-fe-history 1.0\n# x_start = 0\nt,x,w\n",
                                 "# tbeam-fe-history 1\nt,x,w\n# x_start = 0\n",
                                 "# tbeam-fe-history 1\n# x_start = 0x2A\nt,x,w\n",
                                 "# tbeam-fe-history 1\n# x_start = 0\nt,x,w,w\n",
                                 "# tbeam-fe-history 1\n# x_start = 0\nt,x,w,foo\n"})
    expect_bad_input("verify " + kConstant + " --fe-results " + history("h.csv", head),
                     "--fe-results");
}

// ---- a third review ----

TEST(GateIntegrity, ExternalHistoriesMustBeSteadyAtOmega) {
  // The fit A + Re(Q e^{iωt}) ignores what is not at ω: a constant 1e-2 m (20×
  // the response) or a 2ω part twice the response passed with the clean
  // table. Both are now "cannot judge"; the clean export still passes.
  const fs::path d = scratch_dir();
  const auto h = (d / "h.csv").string();
  ASSERT_EQ(
      run("fem " + kCase + " --set fem.integrator=newmark --csv /dev/null --export-history " + h)
          .code,
      0);
  EXPECT_EQ(run("verify " + kCase + " --fe-results " + h).code, 0);
  std::ifstream in(h);
  std::ofstream off(d / "off.csv"), two(d / "2w.csv");
  const double omega = 391.5154;  // ≈ ω_r of the case; any nearby frequency is far from steady
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0]))) {
      off << line << '\n';
      two << line << '\n';
      continue;
    }
    std::stringstream ss(line);
    std::string t, x, w, th;
    std::getline(ss, t, ',');
    std::getline(ss, x, ',');
    std::getline(ss, w, ',');
    std::getline(ss, th, ',');
    const double wt = std::stod(w), tt = std::stod(t);
    off << t << ',' << x << ',' << wt + 1e-2 << ',' << th << '\n';
    two << t << ',' << x << ',' << wt + 1e-3 * std::cos(2 * omega * tt) << ',' << th << '\n';
  }
  off.close();
  two.close();
  for (const char* f : {"off.csv", "2w.csv"}) {
    const auto r = run("verify " + kCase + " --fe-results " + (d / f).string());
    EXPECT_EQ(r.code, 3) << f << r.out;
    EXPECT_NE(r.err.find("not a steady response"), std::string::npos) << r.err;
  }
}
