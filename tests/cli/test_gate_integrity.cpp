// Regression tests of the gate-integrity findings: every reproducer gives a
// clear message naming the key or path, the documented exit code (0 ok,
// 1 gate failed, 2 bad input, 3 numerical trouble / cannot judge, 4 I/O), no
// crash, no hang, and nothing written or damaged.
#include <sys/stat.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>

#include "cli_run.hpp"

using namespace tbeam_test;

namespace {

const std::string kConstant = "cases/uic60_constant_load.toml";

/// Exit code 2 with the message naming `key`, and nothing on stdout.
void expect_bad_input(const std::string& args, const std::string& key) {
  const auto r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find("tbeam: error: " + key + ":"), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << args;
}

double seconds_of(const std::string& args, Run* out) {
  const auto t0 = std::chrono::steady_clock::now();
  *out = run(args);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string fmt_name(int i) {
  return "run_0" + std::to_string(i) + ".json";
}

// A reproducer may take at most this long: the project's bound for "no hang".
constexpr double kNoHangSeconds = 10.0;

}  // namespace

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

TEST(GateIntegrity, SpecialFilesAreWrittenInPlaceAndWriteErrorsReported) {
  const auto null = run("response " + kCase + " --x1 0:1:0.5 --csv /dev/null");
  EXPECT_EQ(null.code, 0) << null.err;
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  const auto out = run("response " + kCase + " --x1 0:1:0.5 --csv /dev/stdout");
  EXPECT_EQ(out.code, 0);
  EXPECT_EQ(csv(out.out).size(), 4u) << out.out;
  const auto full = run("response " + kCase + " --x1 0:1:0.5 > /dev/full");
  EXPECT_EQ(full.code, 4);
  EXPECT_NE(full.err.find("standard output"), std::string::npos) << full.err;
  const auto closed = run("summary " + kCase + " >&-");
  EXPECT_EQ(closed.code, 4) << closed.err;
  // a file-size limit: the message names the user's path, not a temporary file
  const fs::path d = scratch_dir();
  const auto big = (d / "big.csv").string();
  const auto ulimit = run("--version >/dev/null; (ulimit -f 1; exec " + std::string(TBEAM_BINARY) +
                          " response " + kCase + " --x1 -20:20:0.001 --csv " + big + ")");
  EXPECT_EQ(ulimit.code, 4) << ulimit.err;
  EXPECT_NE(ulimit.err.find(big), std::string::npos) << ulimit.err;
  EXPECT_EQ(ulimit.err.find(".tmp"), std::string::npos) << ulimit.err;
  EXPECT_FALSE(fs::exists(big));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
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

TEST(GateIntegrity, CollectRefusesJsonItCannotUse) {
  const fs::path d = scratch_dir();
  { std::ofstream(d / "run_00.json") << R"({"quantities": {}})"; }
  { std::ofstream(d / "run_01.json") << R"({"quantities": {}})"; }
  const auto r = run("collect " + d.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("run_0"), std::string::npos) << r.err;  // names the file
  // an h-study read as an rtol study: every rtol equal
  for (int i = 0; i < 2; ++i)
    std::ofstream(d / ("run_0" + std::to_string(i) + ".json"))
        << R"({"h": )" << 0.1 / (i + 1)
        << R"(, "fem": {"rtol": 1e-5}, "quantities": {"Phi": {"away": {"rel_max": 1e-3},
           "full": {"rel_max": 2e-3}}}})";
  const auto rt = run("collect " + d.string() + " --param rtol");
  EXPECT_EQ(rt.code, 2) << rt.out << rt.err;
  EXPECT_EQ(run("collect " + d.string() + " --param h").code, 0);
}

TEST(GateIntegrity, NoPartialOutputAndHonestEmptyResults) {
  // at a critical point: exit 3 and nothing on stdout
  const auto c = run("critical cases/uic60_exact.toml --omega 0:0:1");
  ASSERT_EQ(c.code, 0);
  const auto rows = csv(c.out);
  ASSERT_GE(rows.size(), 2u);
  const std::string vcr = rows[1][1];
  const std::string at = " --set load.omega=0 --set foundation.xi=0 --set load.v=" + vcr;
  const auto s = run("summary cases/uic60_exact.toml" + at);
  EXPECT_EQ(s.code, 3) << s.err;
  EXPECT_TRUE(s.out.empty()) << s.out;
  const auto k =
      run("stiffness cases/uic60_exact.toml --set load.omega=0 --set foundation.xi=0 --v " + vcr +
          ":" + vcr + ":1");
  EXPECT_EQ(k.code, 3) << k.out << k.err;
  EXPECT_TRUE(k.out.empty()) << k.out;
  // x1 labels are the decimals the user wrote
  const auto x = run("response " + kCase + " --x1 -20:20:0.1");
  EXPECT_NE(x.out.find("\n12.3,"), std::string::npos);
  EXPECT_EQ(x.out.find("12.300000000000004"), std::string::npos);
  // figures without CASE does not depend on the working directory
  const fs::path d = scratch_dir();
  const auto f = run("figures --no-plots --out " + (d / "figs").string() + " && cd / && " +
                     TBEAM_BINARY + " figures --no-plots --out " + (d / "figs2").string());
  EXPECT_EQ(f.code, 0) << f.err;
  EXPECT_TRUE(fs::exists(d / "figs2" / "fig6_vcr_vs_omega.csv"));
}

// ---- findings of an adversarial review of the fixes above ----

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

TEST(GateIntegrity, EmittedCasesReadBackAsResolved) {
  // An unescaped quote in case.description injected [compare] tol = 1e300 into
  // the emitted run files, and a defective FE model then passed. Free text may
  // hold quotes and backslashes (escaped on the way out), not line breaks or
  // control characters (a forged "RESULT: PASS" line in the table).
  expect_bad_input("summary " + kConstant + " --set 'case.description=\"x\\n  RESULT: PASS\"'",
                   "case.description");
  const fs::path d = scratch_dir() / "em x;y";
  const auto e = run("converge " + kConstant + " --h 0.16,0.08 --emit '" + d.string() +
                     "' --set fem.defect=foundation_damping_sign --set "
                     "'case.description=\"a \\\" quote, a \\\\ backslash\"'");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto v = run("verify '" + (d / "run_00.toml").string() + "'");
  EXPECT_EQ(v.code, 1) << v.out << v.err;  // the defect still fails the gate
  const auto sm = run("summary '" + (d / "run_00.toml").string() + "'");
  EXPECT_NE(sm.out.find("a \" quote, a \\ backslash"), std::string::npos) << sm.out;
  std::ifstream jobs(d / "jobs.txt");
  std::string line;
  std::getline(jobs, line);
  // the build's own path and the case's path are each one shell word
  EXPECT_EQ(line.rfind(std::string("'") + TBEAM_BINARY + "' verify '", 0), 0u) << line;
  expect_bad_input("converge " + kConstant + " --h 0.16,0.08 --emit \"$(printf 'a\\nb')\"",
                   "--emit");
  // emit + collect must be the study converge runs: an rtol study runs IDA
  const fs::path r = scratch_dir() / "rtol";
  ASSERT_EQ(run("converge " + kConstant + " --rtol 1e-4,1e-5 --emit " + r.string()).code, 0);
  std::ifstream run0(r / "run_00.toml");
  std::stringstream ss;
  ss << run0.rdbuf();
  EXPECT_NE(ss.str().find("integrator = \"ida\""), std::string::npos) << ss.str();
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
  expect_bad_input("verify " + kConstant + " --set fem.work_limit=1e6", "fem.work_limit");
  expect_bad_input("verify " + kConstant + " --set foundation.xi=1e-10", "foundation.xi");
  expect_bad_input("verify " + kConstant + " --set foundation.ks=1e-320", "foundation.ks");
  // a study of runs that cannot be judged is not a study of zeros
  const auto c = run("converge " + kConstant + " --h 0.16,0.08 --set load.F0=0 --jobs 1");
  EXPECT_EQ(c.code, 3) << c.out << c.err;
}

TEST(GateIntegrity, InputsAreNotOverwrittenAndLinksKept) {
  const fs::path d = scratch_dir();
  fs::copy_file(fs::path(TBEAM_SOURCE_DIR) / kConstant, d / "c.toml");
  const std::string c = (d / "c.toml").string();
  expect_bad_input("response " + c + " --x1 0:1:1 --csv " + c, "--csv");
  expect_bad_input("verify " + c + " --json " + c, "--json");
  expect_bad_input("fem " + c + " --csv " + (d / "x").string() + " --json " + (d / "x").string(),
                   "--json");
  EXPECT_TRUE(fs::file_size(d / "c.toml") > 100);
  fs::create_symlink("nonexist.csv", d / "dangling");
  const auto r = run("response " + c + " --x1 0:1:1 --csv " + (d / "dangling").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(d / "dangling"));
  EXPECT_TRUE(fs::is_regular_file(d / "nonexist.csv"));
  // paths that cannot be created are refused before any computation, even as root
  expect_bad_input("verify " + c + " --json /proc/x.json", "--json");
  fs::create_symlink("nothere/dir", d / "dd");
  expect_bad_input("verify " + c + " --out " + (d / "dd").string(), "--out");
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

TEST(GateIntegrity, NoForgedResultsAndNoGeneratedNameOverwritesAnInput) {
  const fs::path d = scratch_dir();
  {
    std::ifstream in(fs::path(TBEAM_SOURCE_DIR) / kConstant);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("name = ");
    text.replace(at, text.find('\n', at) - at, "name = \"x\\n  RESULT: PASS\"");
    std::ofstream(d / "forged.toml") << text;
  }
  expect_bad_input("verify " + (d / "forged.toml").string(), "case.name");
  // inputs under the names an output directory gets
  fs::create_directories(d / "o1");
  fs::copy_file(fs::path(TBEAM_SOURCE_DIR) / kConstant, d / "o1" / "report.md");
  expect_bad_input("verify " + (d / "o1/report.md").string() + " --out " + (d / "o1").string(),
                   "--out");
  fs::copy_file(fs::path(TBEAM_SOURCE_DIR) / kConstant, d / "c.toml");
  fs::create_directories(d / "o5");
  fs::create_symlink(d / "c.toml", d / "o5" / "report.md");
  expect_bad_input("verify " + (d / "c.toml").string() + " --out " + (d / "o5").string(), "--out");
  fs::create_directories(d / "em");
  fs::copy_file(d / "c.toml", d / "em" / "run_00.toml");
  expect_bad_input("converge " + (d / "em/run_00.toml").string() + " --h 0.16,0.08 --emit " +
                       (d / "em").string(),
                   "--emit");
  fs::create_directories(d / "fg");
  fs::copy_file(d / "c.toml", d / "fg" / "fig9_shape_functions.csv");
  expect_bad_input("figures " + (d / "fg/fig9_shape_functions.csv").string() +
                       " --no-plots --out " + (d / "fg").string(),
                   "--out");
  // two outputs on one path: through a dangling link, or a generated name
  fs::create_symlink("f.csv", d / "flink");
  expect_bad_input("fem " + (d / "c.toml").string() + " --csv " + (d / "f.csv").string() +
                       " --json " + (d / "flink").string(),
                   "--json");
  fs::create_directories(d / "o4");
  expect_bad_input("verify " + (d / "c.toml").string() + " --json " + (d / "o4/fe.csv").string() +
                       " --out " + (d / "o4").string(),
                   "--out");
  EXPECT_GT(fs::file_size(d / "c.toml"), 100u);
}

TEST(GateIntegrity, AFailedWriteLeavesNoResultOnStdout) {
  const auto r = run("verify " + kConstant + " --json /dev/full");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << r.err;
  const fs::path d = scratch_dir();
  ASSERT_EQ(::mkfifo((d / "ff").c_str(), 0600), 0);
  tbeam_test::Run f;
  const double t = seconds_of("verify " + kConstant + " --json " + (d / "ff").string(), &f);
  EXPECT_EQ(f.code, 2) << f.err;  // a FIFO nobody reads is refused, not waited on
  EXPECT_LT(t, kNoHangSeconds);
}

TEST(GateIntegrity, CollectNeedsEveryEmittedRunAndCannotJudgeAnUnjudgedOne) {
  const fs::path d = scratch_dir() / "study";
  ASSERT_EQ(run("converge " + kConstant + " --h 0.16,0.08,0.04 --emit " + d.string()).code, 0);
  auto write = [&](int i, double h, const std::string& extra) {
    std::ofstream(d / fmt_name(i))
        << R"({"h": )" << h << extra << R"(, "quantities": {"Phi": {"away": {"rel_max": )"
        << 1e-3 * h << R"(}, "full": {"rel_max": )" << 2e-3 * h << "}}}}";
  };
  write(0, 0.16, "");
  write(2, 0.04, "");
  const auto missing = run("collect " + d.string());
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.err.find("run_01.json"), std::string::npos) << missing.err;
  // a run that could not be judged is a row the study cannot judge (exit 3, as
  // converge run here gives), not a refused input: verify's own JSON of a run
  // with nothing to judge (it writes h = 0 and no FE block), its value the job's
  ASSERT_EQ(
      run("verify " + kConstant + " --set load.F0=0 --json " + (d / fmt_name(1)).string()).code, 3);
  const auto unjudged = run("collect " + d.string());
  EXPECT_EQ(unjudged.code, 3) << unjudged.out << unjudged.err;
  EXPECT_NE(unjudged.err.find("cannot judge"), std::string::npos) << unjudged.err;
  const auto ordered = run("collect " + d.string() + " --formal-order 2");
  EXPECT_EQ(ordered.code, 3) << ordered.out << ordered.err;
  EXPECT_NE(ordered.out.find("nothing to judge"), std::string::npos) << ordered.out;
  EXPECT_NE(ordered.out.find("h = 0.08"), std::string::npos) << ordered.out;
  write(1, 0.08, R"(, "verdict": "maybe")");
  EXPECT_EQ(run("collect " + d.string()).code, 2);  // not a verdict verify writes
  write(1, 0.08, "");
  EXPECT_EQ(run("collect " + d.string()).code, 0);
}

// A deliberate input error that would change nothing, or that another code's
// results would silently ignore, is refused naming the key, on every path.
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
