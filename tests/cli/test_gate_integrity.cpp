// Regression tests of the gate-integrity findings, the verdicts: every
// reproducer gives a clear message naming the key or path, the documented exit
// code (0 ok, 1 gate failed, 2 bad input, 3 numerical trouble / cannot judge,
// 4 I/O), no crash, no hang, and never a pass of what was not checked. Files
// and outputs: test_gate_integrity_io.cpp; inputs and messages:
// test_gate_integrity_input.cpp.
#include <sys/stat.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>

#include "gate_integrity.hpp"

using namespace tbeam_test;

TEST(GateIntegrity, TheGateNeverPassesGarbage) {
  // Each of these used to end in all-NaN metrics, a table of zeros and PASS.
  expect_bad_input("verify " + kConstant + " --set fem.dt=1e-300", "fem.dt");
  expect_bad_input("verify " + kConstant + " --set fem.dt=1e308", "fem.dt");
  expect_bad_input("verify " + kConstant + " --set fem.absorb_strength=1e308",
                   "fem.absorb_strength");
  const fs::path d = scratch_dir();
  auto history = [&](const std::string& name, const std::string& start, bool duplicate) {
    std::ofstream out(d / name);
    out << "# tbeam-fe-history 1\n# x_start = " << start << "\nt,x,w\n";
    for (int k = 0; k < 10; ++k)
      for (int i = 0; i < 20; ++i) {
        out << 0.001 * k << ',' << i << ",1e-6\n";
        if (duplicate && i == 5) out << 0.001 * k << ',' << i << ",2e-6\n";
      }
    return (d / name).string();
  };
  expect_bad_input("verify " + kCase + " --fe-results " + history("nan.csv", "nan", false),
                   "--fe-results");
  expect_bad_input("verify " + kCase + " --fe-results " + history("dup.csv", "0", true),
                   "--fe-results");
  expect_bad_input("verify " + kCase + " --fe-results " + history("abc.csv", "abc", false),
                   "--fe-results");
  const auto csv_path = d / "fe.csv";
  expect_bad_input("fem " + kCase + " --set fem.dt=1e-20 --csv " + csv_path.string(), "fem.dt");
  EXPECT_FALSE(fs::exists(csv_path));
}

TEST(GateIntegrity, ZeroLoadCannotBeJudged) {
  const fs::path d = scratch_dir();
  const auto json = (d / "v.json").string();
  const auto r = run("verify " + kCase + " --set load.F0=0 --set load.M0=0 --json " + json);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("cannot judge"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("CANNOT JUDGE"), std::string::npos) << r.out;
  std::ifstream in(json);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("\"verdict\": \"cannot_judge\""), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("\"pass\": false"), std::string::npos);
  const auto s = run("summary " + kCase + " --set load.F0=0 --set load.M0=0");
  EXPECT_EQ(s.code, 0);
  EXPECT_EQ(s.out.find(" nan"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("-nan"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("supports the"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("cannot tell"), std::string::npos) << s.out;
  expect_bad_input("fem " + kCase + " --set load.F0=0 --set load.M0=0", "load.F0");
}

TEST(GateIntegrity, ThePrintedFormulationAsReferenceIsGatedAgainst) {
  // v = 450 m/s, omega = 300 rad/s: the printed K is ~11 % off; the FE model
  // follows the corrected one, so a gate against the printed one must fail.
  const std::string at = " --set load.v=450 --set load.omega=300";
  const auto paper = run("verify " + kCase + at + " --set analytic.formulation=paper");
  EXPECT_EQ(paper.code, 1) << paper.out << paper.err;
  EXPECT_NE(paper.out.find("against the printed closed form"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("vs corrected K"), std::string::npos) << paper.out;
  const auto corrected = run("verify " + kCase + at);
  EXPECT_EQ(corrected.code, 0) << corrected.out << corrected.err;
}

TEST(GateIntegrity, TheV600CaseSeparatesTheFormulationsAtARealisticShearCoefficient) {
  // k' = 1, 600 m/s, omega = 0 (cases/uic60_v600_kappa1.toml): the printed K is
  // 3.8 % off (measured), the FE model 5.8e-4, so only the corrected one passes.
  const std::string c = std::string(TBEAM_SOURCE_DIR) + "/cases/uic60_v600_kappa1.toml";
  const auto paper = run("verify " + c + " --set analytic.formulation=paper");
  EXPECT_EQ(paper.code, 1) << paper.out << paper.err;
  // the verification test verify_uic60_v600_kappa1 runs the corrected gate
}

TEST(GateIntegrity, TheIndependentCheckIsBounded) {
  // 60 of 60 fuzz hangs: the wavenumber integral ran for minutes. Now it stops
  // at its work budget and says "not checked", never silently.
  for (const char* set : {"load.omega=3e4", "foundation.xi=1000", "foundation.ks=1.6e13",
                          "load.omega_ratio=1000", "beam.kappa=3e4"}) {
    tbeam_test::Run r;
    const double t = seconds_of("summary " + kCase + " --set " + set, &r);
    EXPECT_LE(t, kNoHangSeconds) << set;
    EXPECT_EQ(r.code, 0) << set << r.err;
    EXPECT_TRUE(r.out.find("NOT CHECKED") != std::string::npos ||
                r.out.find("supports the corrected") != std::string::npos)
        << set << r.out;
  }
  tbeam_test::Run r;
  const double t = seconds_of(
      "response " + kCase + " --set load.omega=3e4 --method wavenumber --x1 -20:20:0.1", &r);
  EXPECT_LE(t, kNoHangSeconds);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("budget"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "a partial CSV on stdout";
}

TEST(GateIntegrity, PhysicsWithoutASteadyStateIsRefused) {
  expect_bad_input("summary " + kCase + " --set beam.N=2e7", "beam.N");
  expect_bad_input("response " + kCase + " --set beam.N=1.9e7", "beam.N");  // N_cr = 1.896e7
  expect_bad_input("response " + kCase + " --set load.v=1399.67016333 --set load.omega=0",
                   "load.v");
  const auto below =
      run("response " + kCase + " --set load.v=1399.6 --set load.omega=0 --x1 0:1:1");
  EXPECT_EQ(below.code, 0) << below.err;
}

TEST(GateIntegrity, HugeOrTinyLoadsAndFarFieldWindows) {
  // The FE run keeps its digits for deflections within 1e±150 m (the norms
  // themselves are scaled: Metrics.NormsDoNotOverflowOrUnderflow).
  expect_bad_input("verify " + kConstant + " --set load.F0=-1e300", "load.F0");
  expect_bad_input("verify " + kConstant + " --set load.F0=-1e-300", "load.F0");
  const auto big = run("verify " + kConstant + " --set load.F0=-1e100");
  EXPECT_EQ(big.code, 0) << big.err;
  EXPECT_EQ(big.out.find("nan"), std::string::npos) << big.out;
  expect_bad_input("verify " + kConstant + " --set fem.dx1=40", "fem.dx1");
  expect_bad_input("verify " + kConstant + " --set fem.dx1=1e308", "fem.dx1");
  const auto far = run("verify " + kConstant + " --set compare.exclude_elements=249");
  EXPECT_EQ(far.code, 3) << far.out;
  EXPECT_NE(far.err.find("far field"), std::string::npos) << far.err;
  // (a planned end within 1e5 DOF-steps holds too few checks to judge)
  expect_bad_input("verify " + kConstant + " --set fem.work_limit=1e5", "fem.work_limit");
  expect_bad_input("verify " + kConstant + " --set foundation.xi=1e-10", "foundation.xi");
  expect_bad_input("verify " + kConstant + " --set foundation.ks=1e-320", "foundation.ks");
  // a study of runs that cannot be judged is not a study of zeros
  const auto c = run("converge " + kConstant + " --h 0.16,0.08 --set load.F0=0 --jobs 1");
  EXPECT_EQ(c.code, 3) << c.out << c.err;
}

TEST(GateIntegrity, AnInputErrorThatChangesNothingIsRefused) {
  const std::string ci = "cases/ci_harmonic.toml";
  expect_bad_input("verify " + ci + " --set fem.defect_input='\"N\"'", "fem.defect_input");
  expect_bad_input("fem " + ci + " --set fem.defect_input='\"m\"' --set fem.defect_factor=1",
                   "fem.defect_factor");
  expect_bad_input("verify " + ci + " --set fem.defect_factor=1.5", "fem.defect_factor");
  expect_bad_input("converge " + ci + " --h 0.3,0.15 --emit " + (scratch_dir() / "e").string() +
                       " --set fem.defect_factor=0.9",
                   "fem.defect_factor");
  expect_bad_input("export calculix " + ci + " " + (scratch_dir() / "x").string() +
                       " --set fem.defect_input='\"M0\"'",
                   "fem.defect_input");
  // nothing to judge is still bad input when the key is
  expect_bad_input("verify " + kConstant + " --set load.F0=0 --set fem.defect_input='\"F0\"'",
                   "fem.defect_input");
}

TEST(GateIntegrity, AnotherCodesResultsRefuseTheDeliberateErrors) {
  const fs::path d = scratch_dir();
  const std::string ci = "cases/ci_harmonic.toml", h = (d / "h.csv").string();
  ASSERT_EQ(run("fem " + ci + " --export-history " + h + " --csv /dev/null").code, 0);
  expect_bad_input("verify " + ci + " --fe-results " + h + " --set fem.defect_input='\"m\"'",
                   "fem.defect_input");
  expect_bad_input("verify " + ci + " --fe-results " + h + " --set fem.defect=foundation_stiffness",
                   "fem.defect");
  // export's next command judges against the case as given, even when the
  // case file itself holds the defect
  const fs::path wrong = d / "wrong.toml";
  std::ifstream in(fs::path(TBEAM_SOURCE_DIR) / ci);
  std::ofstream(wrong) << in.rdbuf() << "defect_input = \"m\"\ndefect_factor = 1.1\n";
  const auto e = run("export calculix " + wrong.string() + " " + (d / "deck").string());
  ASSERT_EQ(e.code, 0) << e.err;
  const auto at = e.out.find("verify: tbeam verify ");
  ASSERT_NE(at, std::string::npos) << e.out;
  std::string line = e.out.substr(at + 8, e.out.find('\n', at) - at - 8);
  line.replace(line.find("--fe-results"), std::string::npos, "--fe-results " + h);
  const auto judged = run(line.substr(std::string("tbeam ").size()));
  EXPECT_NE(judged.code, 2) << line << "\n" << judged.err;
}

TEST(GateIntegrity, StudiesAreTheStudyAskedFor) {
  const fs::path d = scratch_dir();
  // a dt study whose steps round to one step is refused, not a table of nan
  expect_bad_input("converge " + kCase + " --dt 2e-5,1.6e-5,1.3e-5 --jobs 1", "--dt");
  // --csv/--json have no effect with --emit: refused rather than silently ignored
  expect_bad_input("converge " + kConstant + " --h 0.16,0.08 --emit " + (d / "e1").string() +
                       " --json " + (d / "x.json").string(),
                   "--json");
  // a stale result of an earlier study in the same directory
  const fs::path e = d / "e2";
  ASSERT_EQ(run("converge " + kConstant + " --h 0.16,0.08 --emit " + e.string()).code, 0);
  for (int i = 0; i < 2; ++i)
    std::ofstream(e / fmt_name(i)) << R"({"h": )" << (i == 0 ? 0.2 : 0.08)
                                   << R"(, "quantities": {"Phi": {"away": {"rel_max": 1e-3},
                                          "full": {"rel_max": 2e-3}}}})";
  const auto stale = run("collect " + e.string());
  EXPECT_EQ(stale.code, 2) << stale.out;
  EXPECT_NE(stale.err.find("earlier study"), std::string::npos) << stale.err;
  expect_bad_input("converge " + kConstant + " --h 0.2,0.1 --emit " + e.string(), "--emit");
  // collect may not write over its own inputs
  std::ofstream(e / fmt_name(0)) << R"({"h": 0.16, "quantities": {"Phi": {"away": {"rel_max":
                                      1e-3}, "full": {"rel_max": 2e-3}}}})";
  expect_bad_input("collect " + e.string() + " --json " + (e / fmt_name(0)).string(), "--json");
  EXPECT_EQ(run("collect " + e.string()).code, 0);
  // the same for a dt study, whose value sits in fem.time.newmark_dt
  const fs::path t = d / "e3";
  ASSERT_EQ(run("converge " + kConstant + " --dt 1e-4,5e-5 --emit " + t.string()).code, 0);
  for (int i = 0; i < 2; ++i)
    std::ofstream(t / fmt_name(i))
        << R"({"fem": {"time": {"newmark_dt": )" << (i == 0 ? 1e-3 : 5e-5)
        << R"(}}, "quantities": {"Phi": {"away": {"rel_max": 1e-3},
                                          "full": {"rel_max": 2e-3}}}})";
  const auto stale_dt = run("collect " + t.string() + " --param dt");
  EXPECT_EQ(stale_dt.code, 2) << stale_dt.out;
  EXPECT_NE(stale_dt.err.find("earlier study"), std::string::npos) << stale_dt.err;
}
