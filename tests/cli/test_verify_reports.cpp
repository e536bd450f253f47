// `verify --json` and `--junit` as CI reads them: written for every verdict
// (exit 3 included, with the reason), valid UTF-8 whatever bytes the names
// hold, and saying when the verdict was reached under non-default gate
// settings (docs/verification.md, "Reports").
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "tbeam/core/text.hpp"

using namespace tbeam_test;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A tbeam FE history of `times` samples 1 ms apart on 20 nodes, w = 1e-6 m.
fs::path short_history(const fs::path& path, int times) {
  std::ofstream out(path);
  out << "# tbeam-fe-history 1\n# x_start = 0\nt,x,w\n";
  for (int k = 0; k < times; ++k)
    for (int i = 0; i < 20; ++i) out << 0.001 * k << ',' << i << ",1e-6\n";
  return path;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

struct Reports {
  Run run;
  nlohmann::json json;
  std::string xml;
};

Reports verify_with_reports(const std::string& args, const fs::path& d) {
  Reports r;
  r.run = run("verify " + args + " --json " + (d / "v.json").string() + " --junit " +
              (d / "v.xml").string());
  const std::string json = read(d / "v.json");
  r.xml = read(d / "v.xml");
  EXPECT_EQ(tbeam::first_invalid_utf8(json), std::string::npos);
  EXPECT_EQ(tbeam::first_invalid_utf8(r.xml), std::string::npos);
  r.json = nlohmann::json::parse(json.empty() ? "null" : json);
  return r;
}

}  // namespace

TEST(VerifyReports, ANumericalErrorStillWritesBothReports) {
  // ξ = 0 at ω = ω_r: K is singular (eq 28). Was: exit 3 and neither report.
  const auto d = scratch_dir();
  const auto r = verify_with_reports(kCase + " --set foundation.xi=0", d);
  EXPECT_EQ(r.run.code, 3) << r.run.err;
  ASSERT_TRUE(r.json.is_object());
  EXPECT_EQ(r.json["verdict"], "cannot_judge");
  EXPECT_EQ(r.json["pass"], false);
  EXPECT_EQ(r.json["error_kind"], "numerical_error");
  EXPECT_NE(r.json["cannot_judge"].get<std::string>().find("singular"), std::string::npos);
  // Every test case an error, none skipped: a CI report must not read it as fine.
  EXPECT_NE(r.xml.find("errors=\"4\" skipped=\"0\""), std::string::npos) << r.xml;
  EXPECT_NE(r.xml.find("<error type=\"numerical_error\""), std::string::npos) << r.xml;
}

TEST(VerifyReports, AFileTooShortToJudgeIsCannotJudgeWithItsReports) {
  // 10 ms of samples against a load period of 16 ms. Was: exit 2, no report.
  const auto d = scratch_dir();
  const auto h = short_history(d / "short.csv", 11);
  const auto r = verify_with_reports(kCase + " --fe-results " + h.string(), d);
  EXPECT_EQ(r.run.code, 3) << r.run.err;
  EXPECT_NE(r.run.err.find("less than one load period"), std::string::npos) << r.run.err;
  ASSERT_TRUE(r.json.is_object());
  EXPECT_EQ(r.json["verdict"], "cannot_judge");
  EXPECT_EQ(r.json["error_kind"], "cannot_judge");
  EXPECT_NE(r.json["cannot_judge"].get<std::string>().find(h.string()), std::string::npos);
}

TEST(VerifyReports, NamesThatAreNotUtf8LeaveValidReports) {
  // Was: the whole FE run, then exit 4 and no JSON; an XML holding byte 0xFF.
  const auto d = scratch_dir();
  const fs::path odd = d / "c\xff.toml";
  fs::copy_file(fs::path(TBEAM_SOURCE_DIR) / "cases/uic60_constant_load.toml", odd);
  const auto r = verify_with_reports(
      "'" + odd.string() + "' --set fem.integrator=newmark --set fem.x1_min=-5 --set fem.x1_max=5",
      d);
  EXPECT_EQ(r.run.code, 0) << r.run.err;
  ASSERT_TRUE(r.json.is_object());
  EXPECT_EQ(r.json["case"]["file"], (d / "c\xEF\xBF\xBD.toml").string());  // U+FFFD
  EXPECT_NE(r.xml.find("tests=\"4\" failures=\"0\" errors=\"0\""), std::string::npos) << r.xml;
  // Another code's file with such a name: its reports are valid UTF-8 too.
  const auto h = short_history(d / "h\xff.csv", 11);
  const auto e = verify_with_reports(kCase + " --fe-results '" + h.string() + "'", d);
  EXPECT_EQ(e.run.code, 3) << e.run.err;
  EXPECT_NE(e.xml.find("h\xEF\xBF\xBD.csv"), std::string::npos) << e.xml;
}

TEST(VerifyReports, ANonDefaultToleranceIsSaidInTableJsonAndJunit) {
  const auto d = scratch_dir();
  const std::string fast = kCase + " --set fem.x1_min=-5 --set fem.x1_max=5";
  const auto loose = verify_with_reports(fast + " --set compare.tol_Phi=0.05", d);
  EXPECT_EQ(loose.run.code, 0) << loose.run.err;
  const std::string setting = "compare.tol_Phi = 0.05 (default 0.01)";
  EXPECT_NE(loose.run.out.find("NOTE: non-default gate setting " + setting), std::string::npos)
      << loose.run.out;
  EXPECT_NE(loose.run.out.find("RESULT: PASS under non-default gate settings (" + setting),
            std::string::npos)
      << loose.run.out;
  EXPECT_EQ(loose.json["gate"]["default_settings"], false);
  EXPECT_EQ(loose.json["gate"]["non_default"], nlohmann::json::array({setting}));
  EXPECT_NE(loose.xml.find("<property name=\"gate_settings\" value=\"" + setting + "\"/>"),
            std::string::npos)
      << loose.xml;
  const auto plain = verify_with_reports(fast, d);
  EXPECT_EQ(plain.run.code, 0) << plain.run.err;
  EXPECT_EQ(plain.run.out.find("non-default"), std::string::npos) << plain.run.out;
  EXPECT_EQ(plain.json["gate"]["default_settings"], true);
  EXPECT_NE(plain.xml.find("value=\"defaults\""), std::string::npos);
}

TEST(VerifyReports, HowAnotherCodesFileIsReadIsASettingToo) {
  // compare.x_start replaces the file's load position: a verdict under it says so.
  const auto d = scratch_dir();
  const auto h = d / "h.csv";
  ASSERT_EQ(run("fem cases/uic60_constant_load.toml --set fem.x1_min=-5 --set fem.x1_max=5 "
                "--csv /dev/null --export-history " +
                h.string())
                .code,
            0);
  const auto r = verify_with_reports(
      "cases/uic60_constant_load.toml --set fem.x1_min=-5 --set "
      "fem.x1_max=5 --set compare.periods=1 --fe-results " +
          h.string(),
      d);
  EXPECT_NE(r.run.out.find("NOTE: non-default gate setting compare.periods = 1"), std::string::npos)
      << r.run.out;
  EXPECT_EQ(r.json["gate"]["default_settings"], false);
}

TEST(VerifyReports, AFifoAsInputIsNeverWaitedOn) {
  // A FIFO nobody writes to: opened non-blocking, it reads as empty (was: a hang).
  const auto d = scratch_dir();
  ASSERT_EQ(::mkfifo((d / "case.toml").c_str(), 0644), 0);
  ASSERT_EQ(::mkfifo((d / "h.csv").c_str(), 0644), 0);
  ASSERT_EQ(::mkfifo((d / "r.frd").c_str(), 0644), 0);
  auto r = run("summary " + (d / "case.toml").string());
  EXPECT_EQ(r.code, 2) << r.err;
  r = run("verify " + kCase + " --fe-results " + (d / "h.csv").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--fe-results"), std::string::npos) << r.err;
  write_text(d / "r.tbeam.json",
             R"({"format": "tbeam-calculix-run", "version": 1, "x_start": 0, "dt": 1e-4})");
  r = run("verify " + kCase + " --fe-results " + (d / "r.frd").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("is a FIFO, not a regular file"), std::string::npos) << r.err;
}

// Where tbeam's run stopped, and on what evidence, is in the table and the
// JSON (docs/fem.md, "Stop on evidence"); the stop's default bound is a
// hundredth of the smallest tolerance gated.
TEST(VerifyReports, WhereTheRunStoppedIsSaidInTableAndJson) {
  const auto d = scratch_dir();
  const std::string constant = "cases/uic60_constant_load.toml";
  auto r = verify_with_reports(constant, d);
  ASSERT_EQ(r.run.code, 0) << r.run.err;
  EXPECT_NE(r.run.out.find("stop: on evidence after"), std::string::npos) << r.run.out;
  const auto& st = r.json["fem"]["stop"];
  EXPECT_EQ(st["rule"], "evidence");
  EXPECT_TRUE(st["on_evidence"].get<bool>());
  EXPECT_LT(st["travel"].get<double>(), st["planned_travel"].get<double>());
  EXPECT_EQ(st["steady_tol"].get<double>(), 1e-4);
  EXPECT_LE(st["bound"]["Phi"].get<double>(), 1e-4);
  EXPECT_FALSE(st["judged"].empty());
  EXPECT_EQ(r.json["fem"]["transient_floor"], st["bound"]["Phi"]);
  // The cost model over the work this run did, beside its bound and its time.
  const auto& cost = r.json["fem"]["cost"];
  const auto& t = cost["terms"];
  const double run = cost["predicted_seconds"].get<double>();
  EXPECT_NEAR(run,
              t["steps"].get<double>() + t["fit"].get<double>() + t["checks"].get<double>() +
                  t["start"].get<double>(),
              1e-12 * run);  // a four-term sum's round-off
  EXPECT_GT(t["checks"].get<double>(), 0.0);
  EXPECT_GT(t["start"].get<double>(), 0.0);  // the moving-frame start
  EXPECT_LT(run, r.json["fem"]["plan"]["predicted_seconds"].get<double>()) << "stopped early";
  EXPECT_DOUBLE_EQ(cost["measured_over_predicted"].get<double>(),
                   r.json["fem"]["wall_seconds"].get<double>() / run);
  r = verify_with_reports(constant + " --set compare.tol_Psi=1e-3", d);
  EXPECT_EQ(r.json["fem"]["stop"]["steady_tol"].get<double>(), 1e-5) << r.run.err;
  r = verify_with_reports(constant + " --set fem.stop=planned", d);
  EXPECT_NE(r.run.out.find("stop: at the planned end"), std::string::npos) << r.run.out;
  EXPECT_FALSE(r.json["fem"]["stop"]["on_evidence"].get<bool>());
  EXPECT_EQ(r.json["fem"]["stop"]["travel"], r.json["fem"]["stop"]["planned_travel"]);
  // To the planned end the run's work is the plan's: Newmark takes the planned
  // ceil(t_last/dt) steps, so the same terms, and the JSON is round-trip exact.
  EXPECT_DOUBLE_EQ(r.json["fem"]["cost"]["predicted_seconds"].get<double>(),
                   r.json["fem"]["plan"]["predicted_seconds"].get<double>());
}
