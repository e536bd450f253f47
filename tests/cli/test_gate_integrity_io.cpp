// Gate integrity, files and outputs: nothing written half, nothing
// overwritten or forged, special files written in place, write errors
// reported, and collect never judging what it cannot read.
#include <sys/stat.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>

#include "gate_integrity.hpp"

using namespace tbeam_test;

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
