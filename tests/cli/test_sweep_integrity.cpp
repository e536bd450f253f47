// Gate integrity of the sweep surfaces (docs/sweeps.md, "What a sweep
// refuses"): sweep directories under hostile edits, exclusive key pairs in
// grids and points, bytes that are not UTF-8, printed commands, checks made
// before any point runs. Each test is one finding's regression: the
// documented exit, a message naming the flag or file, no hang, nothing left
// behind on exit 2, never exit 0 on altered data.
#include <sys/stat.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

using namespace tbeam_test;

namespace {

// ~0.2 s a point (Newmark, a 10 m window), as in test_sweep.cpp.
const std::string kFast =
    "cases/uic60_constant_load.toml --set fem.integrator=newmark --set fem.x1_min=-5 "
    "--set fem.x1_max=5";

// A reproducer may take at most this long: the project's bound for "no hang".
constexpr double kNoHangSeconds = 10.0;

Run timed(const std::string& args, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  Run r = run(args);
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void expect_bad_input(const Run& r, const std::string& flag, const std::string& also = "") {
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("tbeam: error: " + flag + ":"), std::string::npos) << r.err;
  if (!also.empty()) {
    EXPECT_NE(r.err.find(also), std::string::npos) << r.err;
  }
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// An emitted (not run) sweep of three points.
fs::path emitted_sweep(const fs::path& d) {
  const auto dir = d / "s";
  const auto r = run("sweep " + kFast + " --grid load.v=100,150,200 --emit " + dir.string());
  EXPECT_EQ(r.code, 0) << r.err;
  return dir;
}

}  // namespace

TEST(SweepIntegrity, AResumedSweepNamesTheOneManifestFieldThatDiffers) {
  // Was: a stack-use-after-scope (a loop over a destroyed temporary's items),
  // and a list of every field.
  const auto d = scratch_dir();
  const auto dir = emitted_sweep(d);
  auto r =
      run("sweep " + kFast + " --grid load.v=100,150,200 --point-timeout 5 --emit " + dir.string());
  expect_bad_input(r, "--emit", "differs in: point_timeout)");
  r = run("sweep " + kFast + " --grid load.v=100,150,200 --budget 7 --emit " + dir.string());
  expect_bad_input(r, "--emit", "differs in: budget)");
}

TEST(SweepIntegrity, AFifoWhereASweepKeepsAFileIsRefusedNotWaitedOn) {
  const auto d = scratch_dir();
  const auto dir = emitted_sweep(d);
  double s = 0;
  ASSERT_EQ(::mkfifo((dir / "points/p00002.json").c_str(), 0644), 0);
  auto r = timed("collect " + dir.string(), &s);
  EXPECT_LT(s, kNoHangSeconds);
  EXPECT_EQ(r.code, 3) << r.err;  // the point is collected as not run, with the reason
  EXPECT_NE(read(dir / "results.csv").find("p00002.json' is a FIFO"), std::string::npos);
  r = timed("sweep-point " + dir.string() + " 2", &s);
  EXPECT_LT(s, kNoHangSeconds);
  expect_bad_input(r, "DIR", "p00002.json' is not a regular file");
  fs::remove(dir / "points/p00002.json");

  fs::rename(dir / "manifest.json", d / "manifest.json");
  ASSERT_EQ(::mkfifo((dir / "manifest.json").c_str(), 0644), 0);
  for (const std::string cmd : {"collect ", "sweep-point "}) {
    r = timed(cmd + dir.string() + (cmd == "collect " ? "" : " 0"), &s);
    EXPECT_LT(s, kNoHangSeconds) << cmd;
    expect_bad_input(r, "DIR", "manifest.json' is a FIFO");
  }
  fs::remove(dir / "manifest.json");
  fs::rename(d / "manifest.json", dir / "manifest.json");
  fs::create_directory(dir / "points/p00001.json");  // a directory where a result goes
  r = timed("collect " + dir.string(), &s);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(read(dir / "results.csv").find("p00001.json' is a directory"), std::string::npos);
}

TEST(SweepIntegrity, BothKeysOfAPairInOnePointAreRefusedUpFront) {
  const auto d = scratch_dir();
  const std::string base = "sweep " + kFast + " --dry-run";
  // Was: the last key won silently; results.csv showed the other value.
  expect_bad_input(run(base + " --grid load.omega=100 --grid load.omega_ratio=1"), "--grid",
                   "'load.omega'");
  expect_bad_input(run(base + " --grid foundation.cd=1e4 --grid foundation.xi=0.1"), "--grid",
                   "'foundation.cd'");
  expect_bad_input(run(base + " --grid beam.G=8e10 --grid beam.nu=0.3"), "--grid", "'beam.G'");
  write(d / "p.csv", "load.omega,load.omega_ratio\n100,\n,1\n100,1\n");
  expect_bad_input(run(base + " --points " + (d / "p.csv").string()),
                   "--points " + (d / "p.csv").string() + ":4", "'load.omega'");
  write(d / "q.csv", "load.omega\n100\n");
  expect_bad_input(run(base + " --points " + (d / "q.csv").string() + " --grid load.omega_ratio=1"),
                   "--grid", "load.omega_ratio is a grid axis and load.omega a column");
  // Both in one --set list: refused as in a case file.
  expect_bad_input(run("verify " + kFast + " --set load.omega=100 --set load.omega_ratio=1"),
                   "load.omega_ratio", "--set gives both");
  // A later layer replaces an earlier one's alternative: the point runs the grid's value.
  const auto r = run("sweep " + kFast + " --set load.omega_ratio=1 --grid load.omega=100 --emit " +
                     (d / "s").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string point = read(d / "s/points/p00000.toml");
  EXPECT_NE(point.find("omega = 100"), std::string::npos) << point;
  EXPECT_EQ(point.find("omega_ratio"), std::string::npos) << point;
}

TEST(SweepIntegrity, BytesThatAreNotUtf8AreRefusedBeforeAnythingIsWritten) {
  const auto d = scratch_dir();
  write(d / "p.csv", "load.v\n\xff\n");
  // Was: an internal error (exit 4) and an empty D/points/ left behind.
  expect_bad_input(run("sweep " + kFast + " --points " + (d / "p.csv").string() + " --out " +
                       (d / "D").string()),
                   "--points " + (d / "p.csv").string() + ":2", "not valid UTF-8");
  EXPECT_FALSE(fs::exists(d / "D"));
  expect_bad_input(
      run("sweep " + kFast + " --grid \"$(printf 'load.v=\\377')\" --out " + (d / "D").string()),
      "--grid", "not valid UTF-8");
  EXPECT_FALSE(fs::exists(d / "D"));
  // A byte-order mark before the header (spreadsheets write one) is dropped.
  write(d / "bom.csv", "\xEF\xBB\xBFload.v\n100\n");
  const auto r = run("sweep " + kFast + " --points " + (d / "bom.csv").string() + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(SweepIntegrity, CraftedManifestsAreRefusedNamingTheField) {
  const auto d = scratch_dir();
  const auto dir = emitted_sweep(d);
  const std::string good = read(dir / "manifest.json");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string m = good;
    const auto at = m.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) m.replace(at, from.size(), to);
    write(dir / "manifest.json", m);
    return run("collect " + dir.string());
  };
  // Was: internal errors (type_error.305) and exit 4.
  expect_bad_input(with("\"index\": 0", "\"index\": 1.5"), "DIR", "points[0].index");
  expect_bad_input(with("\"what\": \"verify\"", "\"what\": 3"), "DIR", "\"what\"");
  expect_bad_input(with("\"points\": [", "\"points\": 7, \"x\": ["), "DIR",
                   "\"x\" is not a field tbeam writes");
  // Was: exit 0 with a NUL byte and junk after the manifest.
  write(dir / "manifest.json", good + std::string(4096, '\0') + "JUNK");
  expect_bad_input(run("collect " + dir.string()), "DIR", "NUL byte");
  write(dir / "manifest.json", good + "JUNK");
  expect_bad_input(run("collect " + dir.string()), "DIR", "not JSON");
  write(dir / "manifest.json", std::string(100, '[') + std::string(100, ']'));
  expect_bad_input(run("collect " + dir.string()), "DIR", "nested deeper");
}

TEST(SweepIntegrity, AnAlteredPointResultIsNeverCollectedAsAPass) {
  const auto d = scratch_dir();
  const auto dir = d / "s";
  auto r = run("sweep " + kFast + " --grid load.v=100 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string good = read(dir / "points/p00000.json");
  // A point file that says pass over a result that says fail (the result's
  // own verdict follows its quantities' in the sorted keys).
  std::string forged = good;
  const auto at = forged.rfind("\"verdict\": \"pass\"");
  ASSERT_NE(at, std::string::npos);
  forged.replace(at, 17, "\"verdict\": \"fail\"");
  write(dir / "points/p00000.json", forged);
  r = run("collect " + dir.string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(read(dir / "results.csv").find("says pass without"), std::string::npos);
  // A quantity's own verdict against its pass flag.
  forged = good;
  const auto q = forged.find("\"verdict\": \"pass\"");
  ASSERT_LT(q, at);
  forged.replace(q, 17, "\"verdict\": \"fail\"");
  write(dir / "points/p00000.json", forged);
  r = run("collect " + dir.string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(read(dir / "results.csv").find("while its pass flag disagrees"), std::string::npos);
  // Deeply nested, and a status of the wrong type: not a result, no internal error.
  write(dir / "points/p00000.json", std::string(100000, '[') + std::string(100000, ']'));
  r = run("collect " + dir.string());
  EXPECT_EQ(r.code, 3) << r.err;
  write(dir / "points/p00000.json",
        "{\"index\": 0, \"set\": [[\"load.v\", \"100\"]], "
        "\"status\": [1]}");
  r = run("collect " + dir.string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST(SweepIntegrity, ABadMapIsRefusedBeforeAnyPointRuns) {
  const auto d = scratch_dir();
  const auto r = run("sweep " + kFast + " --grid load.v=100 --map nosuch.key,load.v --out " +
                     (d / "D").string());
  expect_bad_input(r, "--map", "'nosuch.key' is not a key of the sweep (its keys: load.v)");
  EXPECT_FALSE(fs::exists(d / "D"));
}

TEST(SweepIntegrity, PrintedCommandsAreShellQuoted) {
  const auto d = scratch_dir();
  const std::string dir = (d / "h$(touch PWNED)").string();
  auto r = run("sweep " + kFast + " --grid load.v=100 --emit '" + dir + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("< '" + dir + "/jobs.txt'"), std::string::npos) << r.out;
  // The printed collect command, run by a shell, names the directory as given.
  const auto at = r.out.find("then `"), end = r.out.rfind('`');
  ASSERT_NE(at, std::string::npos);
  const std::string collect = r.out.substr(at + 6, end - at - 6);
  EXPECT_EQ(std::system(("cd " + d.string() + " && " + collect + " > /dev/null 2>&1").c_str()) >> 8,
            3);  // the points have not run
  EXPECT_FALSE(fs::exists(d / "PWNED"));
  // converge --emit: the jobs run this build by its absolute path, quoted.
  const std::string study = (d / "st$(touch PWNED)").string();
  r = run("converge " + kFast + " --h 0.4,0.2 --emit '" + study + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("< '" + study + "/jobs.txt'"), std::string::npos) << r.out;
  const std::string jobs = read(fs::path(study) / "jobs.txt");
  EXPECT_EQ(jobs.rfind(std::string("'") + TBEAM_BINARY + "' verify '", 0), 0u) << jobs;
  EXPECT_FALSE(fs::exists(d / "PWNED"));
}

TEST(SweepIntegrity, UnclearInputsGetClearMessages) {
  const auto d = scratch_dir();
  const std::string base = "sweep " + kFast;
  expect_bad_input(run(base + " --grid 'load.v=[1,2]' --dry-run"), "--grid load.v",
                   "without brackets");
  expect_bad_input(run(base + " --grid load.v=100 --out ''"), "--out", "the value is empty");
  // An empty value is never "not given": verify would judge its own FE instead.
  expect_bad_input(run("verify " + kFast + " --fe-results ''"), "--fe-results",
                   "the value is empty");
  expect_bad_input(run("converge " + kFast + " --h 0.4,0.2 --emit ''"), "--emit",
                   "the value is empty");
  expect_bad_input(run(base + " --grid load.v=100 --fe-results-pattern 'r/{load.nope}.csv' "
                              "--dry-run"),
                   "--fe-results-pattern", "'{load.nope}' is not {index} nor a key");
  write(d / "ctl.csv", std::string("load.v\n1") + '\0' + "0\n");  // a NUL in a cell
  expect_bad_input(run(base + " --points " + (d / "ctl.csv").string() + " --dry-run"),
                   "--points " + (d / "ctl.csv").string() + ":2 (load.v)", "control character");
  const auto dir = emitted_sweep(d);
  expect_bad_input(run("sweep-point " + dir.string() + " ''"), "N", "the value is empty");
  expect_bad_input(run("sweep-point " + dir.string() + " 1x"), "N", "is not a point index");
}

TEST(SweepIntegrity, AResultEditedToPassOrCopiedFromAnotherSweepIsNotTaken) {
  const auto d = scratch_dir();
  const std::string grid = " --grid load.v=100 --out ";
  ASSERT_EQ(run("sweep " + kFast + grid + (d / "A").string()).code, 0);  // passes
  auto r = run("sweep " + kFast + " --set compare.tol_Phi=1e-6" + grid + (d / "F").string());
  ASSERT_EQ(r.code, 1) << r.err;  // fails: Phi is far above 1e-6
  // Every flag a reader might check set to pass, over quantities that failed.
  auto j = nlohmann::json::parse(read(d / "F/points/p00000.json"));
  j["status"] = "pass", j["exit_code"] = 0, j["result"]["pass"] = true;
  j["result"]["verdict"] = "pass";
  write(d / "F/points/p00000.json", j.dump());
  r = run("collect " + (d / "F").string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(read(d / "F/results.csv").find("says pass over a quantity that failed"),
            std::string::npos);
  // A passing result of another sweep (default tolerances) copied in: not this point's.
  fs::copy_file(d / "A/points/p00000.json", d / "F/points/p00000.json",
                fs::copy_options::overwrite_existing);
  r = run("collect " + (d / "F").string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(read(d / "F/results.csv").find("another case"), std::string::npos);
  r = run("sweep " + kFast + " --set compare.tol_Phi=1e-6" + grid + (d / "F").string());
  EXPECT_EQ(r.code, 1) << r.err;  // run again, and it fails as it should
}

TEST(SweepIntegrity, LinksWhereASweepKeepsItsFilesAreNotWrittenThrough) {
  const auto d = scratch_dir();
  const auto dir = emitted_sweep(d);
  write(d / "victim", "keep me");
  fs::create_symlink(d / "victim", dir / "points/p00000.log");
  auto r = run("sweep-point " + dir.string() + " 0");
  expect_bad_input(r, "DIR", "a symbolic link");
  EXPECT_EQ(read(d / "victim"), "keep me");
  // Checked for every point before any runs (was: point 0 ran, then exit 2).
  r = run("sweep " + kFast + " --grid load.v=100,150,200 --out " + dir.string());
  expect_bad_input(r, "DIR", "p00000.log");
  EXPECT_FALSE(fs::exists(dir / "points/p00001.json"));
  EXPECT_EQ(read(d / "victim"), "keep me");
}

TEST(SweepIntegrity, GridsAndMapsThatRepeatThemselvesAreRefused) {
  const std::string base = "sweep " + kFast + " --dry-run";
  expect_bad_input(run(base + " --grid load.v=100,100"), "--grid load.v", "twice");
  expect_bad_input(run(base + " --grid load.v=1e2,100"), "--grid load.v", "twice");
  expect_bad_input(run(base + " --grid load.v=100,,200"), "--grid load.v", "empty value");
  const auto d = scratch_dir();
  expect_bad_input(
      run("sweep " + kFast + " --grid load.v=100 --map load.v,load.v --out " + (d / "D").string()),
      "--map", "given twice");
  // converge's jobs run from any directory: the paths in jobs.txt are absolute.
  ASSERT_EQ(
      run("converge " + kFast + " --h 0.4,0.2 --emit rel_study_" + d.filename().string()).code, 0);
  const fs::path emitted = fs::path(TBEAM_SOURCE_DIR) / ("rel_study_" + d.filename().string());
  const std::string jobs = read(emitted / "jobs.txt");
  fs::remove_all(emitted);
  EXPECT_NE(jobs.find("verify '" + emitted.string() + "/run_00'.toml"), std::string::npos) << jobs;
}

TEST(SweepIntegrity, AResultIsOnlyTakenForWhatItsPointCanBe) {
  const auto d = scratch_dir();
  const std::string grid = " --grid load.v=100 ";
  ASSERT_EQ(run("sweep " + kFast + grid + "--out " + (d / "V").string()).code, 0);
  ASSERT_EQ(run("sweep " + kFast + grid + "--what fem --out " + (d / "F").string()).code, 0);
  // A --what fem result (same case, same case_id) judged nothing: not a verify point's.
  fs::copy_file(d / "F/points/p00000.json", d / "V/points/p00000.json",
                fs::copy_options::overwrite_existing);
  auto r = run("collect " + (d / "V").string());
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(read(d / "V/results.csv").find("which a --what verify sweep's point cannot be"),
            std::string::npos);
  // A point refused when planned takes no pass from a sweep where it could run.
  ASSERT_EQ(
      run("sweep " + kFast + " --set fem.work_limit=1" + grid + "--emit " + (d / "R").string())
          .code,
      0);
  ASSERT_EQ(run("sweep " + kFast + grid + "--out " + (d / "V2").string()).code, 0);
  fs::copy_file(d / "V2/points/p00000.json", d / "R/points/p00000.json");
  r = run("collect " + (d / "R").string());
  EXPECT_EQ(r.code, 3) << r.out;  // its case differs too (fem.work_limit): either rule refuses it
  EXPECT_NE(read(d / "R/results.csv").find("\n0,not_run,"), std::string::npos);
  // A manifest point over the budget must carry its planned cost (was: undefined behaviour).
  auto m = nlohmann::json::parse(read(d / "R/manifest.json"));
  m["points"][0].erase("refused");
  m["points"][0]["over_budget"] = true;
  write(d / "R/manifest.json", m.dump());
  expect_bad_input(run("sweep-point " + (d / "R").string() + " 0"), "DIR",
                   "is true without a \"planned\" cost");
}
