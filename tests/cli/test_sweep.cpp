// tbeam sweep / sweep-point / collect as a user runs them: locally (resumed,
// interrupted, with points that time out or are refused) and through GNU
// parallel, whose table must equal the local run's.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli_run.hpp"

using namespace tbeam_test;

namespace {

// ~0.2 s a point (Newmark, a 10 m window).
const std::string kFast =
    "cases/uic60_constant_load.toml --set fem.integrator=newmark --set fem.x1_min=-5 "
    "--set fem.x1_max=5";
const std::string kGrid = " --grid load.v=100,200 --grid foundation.xi=0.1,0.3";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// results.csv without the timing columns (wall_seconds, fe_seconds: the ones
/// that differ between two runs of the same points).
std::string without_wall(const std::string& text) {
  auto rows = csv(text);
  std::string out;
  for (auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i)
      if (i >= rows[0].size() || (rows[0][i] != "wall_seconds" && rows[0][i] != "fe_seconds"))
        out += r[i] + ",";
    out += "\n";
  }
  return out;
}

int finished_points(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir / "points"))
    n += e.path().extension() == ".json" && e.path().string().find(".out.") == std::string::npos;
  return n;
}

}  // namespace

TEST(Sweep, RunsResumesAndRefusesAnotherSweepInItsDirectory) {
  const auto d = scratch_dir() / "s";
  const auto r = run("sweep " + kFast + kGrid + " --jobs 2 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("4 pass; pass fraction 4/4 = 100.0 %"), std::string::npos) << r.out;
  const auto rows = csv(read(d / "results.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> head(rows[0].begin(), rows[0].begin() + 9);
  EXPECT_EQ(head, (std::vector<std::string>{"index", "status", "exit_code", "load.v",
                                            "foundation.xi", "Phi", "Psi", "M", "V"}));
  // The columns added after `message`, in order (a contract: added to, never renamed).
  const std::vector<std::string> tail(rows[0].end() - 4, rows[0].end());
  EXPECT_EQ(tail,
            (std::vector<std::string>{"integrator", "message", "run_predicted_seconds", "stop"}));
  const std::size_t message = rows[0].size() - 3;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][1], "pass") << i;
    ASSERT_EQ(rows[i].size(), rows[0].size()) << i;
    // a passing point has no message (not its plan line)
    EXPECT_EQ(rows[i][message], "") << rows[i][message];
    EXPECT_GT(std::stod(rows[i][message + 1]), 0.0) << "the model over the work run";
    EXPECT_TRUE(rows[i].back() == "evidence" || rows[i].back() == "planned") << rows[i].back();
  }
  EXPECT_EQ(rows[3][3], "200");
  EXPECT_EQ(rows[3][4], "0.1");  // the last axis varies fastest
  for (const char* f : {"results.json", "report.md", "jobs.txt", "sweep.sbatch", "manifest.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;

  const std::string first = without_wall(read(d / "results.csv"));
  const auto again = run("sweep " + kFast + kGrid + " --jobs 2 --out " + d.string());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("4 finished already"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("tbeam sweep: point"), std::string::npos) << "a point ran again";
  EXPECT_EQ(without_wall(read(d / "results.csv")), first);

  const auto other = run("sweep " + kFast + " --grid load.v=150 --out " + d.string());
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("--out: '" + d.string() + "' holds a different sweep"),
            std::string::npos)
      << other.err;
}

TEST(Sweep, GnuParallelRunsTheEmittedJobsToTheSameTable) {
  const auto local = scratch_dir() / "local", emitted = scratch_dir() / "emitted";
  ASSERT_EQ(run("sweep " + kFast + kGrid + " --out " + local.string()).code, 0);
  const auto e = run("sweep " + kFast + kGrid + " --emit " + emitted.string());
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_FALSE(fs::exists(emitted / "results.csv"));  // nothing ran
  const std::string par = "parallel -j 2 < " + (emitted / "jobs.txt").string() + " > /dev/null";
  ASSERT_EQ(std::system(par.c_str()), 0) << "GNU parallel (Debian: parallel) must be installed";
  const auto c = run("collect " + emitted.string());
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(without_wall(read(emitted / "results.csv")), without_wall(read(local / "results.csv")));
}

TEST(Sweep, TimedOutAndRefusedPointsAreRecordedAndTheSweepGoesOn) {
  const auto d = scratch_dir() / "s";
  // v = 2000 m/s is above the shear-wave speed: refused when planned, never run;
  // a 0.01 s limit stops every verify run (each runs its planned travel, ~0.2 s:
  // a run that stops on evidence can end before the first poll of its clock).
  const auto r = run("sweep " + kFast +
                     " --set fem.stop=planned --grid load.v=100,2000,200 --point-timeout 0.01 "
                     "--out " +
                     d.string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  const auto rows = csv(read(d / "results.csv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][1], "timed_out");
  EXPECT_EQ(rows[2][1], "bad_input");
  EXPECT_EQ(rows[3][1], "timed_out");
  EXPECT_NE(read(d / "results.csv").find("shear-wave speed"), std::string::npos);
}

TEST(Sweep, AnInterruptedSweepKeepsItsFinishedPointsAndResumes) {
  const auto d = scratch_dir() / "s";
  const std::string cmd = " --grid load.v=100:190:10 --jobs 1 --out " + d.string();
  // SIGINT once the first point is recorded (the handler is installed by
  // then), at most 60 s later.
  const auto first = (d / "points" / "p00000.json").string();
  const auto r = run("sweep " + kFast + cmd + " & pid=$!; for i in $(seq 1200); do [ -e " + first +
                     " ] && break; sleep 0.05; done; kill -INT $pid; wait $pid");
  EXPECT_EQ(r.code, 130) << r.err;
  const int done = finished_points(d);
  EXPECT_GT(done, 0);
  EXPECT_LT(done, 10);
  for (const auto& e : fs::directory_iterator(d / "points"))
    EXPECT_EQ(e.path().string().find(".out.json"), std::string::npos) << "left: " << e.path();
  const auto resumed = run("sweep " + kFast + cmd);
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(done) + " finished already"), std::string::npos)
      << resumed.err;
  EXPECT_EQ(finished_points(d), 10);
}

TEST(Sweep, DryRunPointsFilesAndBadInput) {
  const auto d = scratch_dir();
  const auto dry = run("sweep " + kFast + kGrid + " --dry-run");
  EXPECT_EQ(dry.code, 0) << dry.err;
  EXPECT_NE(dry.out.find("4 points, 4 to run; predicted"), std::string::npos) << dry.out;
  std::ofstream(d / "points.csv") << "load.v,foundation.xi\n100,\n,0.3\n";
  const auto pts =
      run("sweep " + kFast + " --points " + (d / "points.csv").string() + " --dry-run");
  EXPECT_EQ(pts.code, 0) << pts.err;
  EXPECT_NE(pts.out.find("load.v=100 "), std::string::npos) << pts.out;
  EXPECT_NE(pts.out.find("foundation.xi=0.3 "), std::string::npos) << pts.out;
  struct Bad {
    std::string args, field;
  };
  for (const auto& b : std::vector<Bad>{{" --grid no.such=1 --dry-run", "--grid"},
                                        {" --grid load.v=1 --grid load.v=2 --dry-run", "--grid"},
                                        {" --grid load.v=0:1e9:1 --dry-run", "--grid load.v"},
                                        {" --grid load.v=100", "--out"},
                                        {" --grid load.v=100 --what all --dry-run", "--what"}}) {
    const auto r = run("sweep " + kFast + b.args);
    EXPECT_EQ(r.code, 2) << b.args;
    EXPECT_NE(r.err.find("tbeam: error: " + b.field + ":"), std::string::npos) << b.args << r.err;
  }
}

// A list key in a grid and in a points file: its numbers separated by ';'
// become the point's TOML array, a train (the point's case echoes it); a
// bad list is refused naming the key.
TEST(Sweep, ListKeysTakeSemicolonSeparatedNumbers) {
  const auto d = scratch_dir();
  const auto grid = run("sweep " + kFast + " --grid 'load.offsets=0,0;-2.5' --dry-run");
  EXPECT_EQ(grid.code, 0) << grid.err;
  EXPECT_NE(grid.out.find("2 points, 2 to run"), std::string::npos) << grid.out;
  const auto emit =
      run("sweep " + kFast + " --grid 'load.offsets=0,0;-2.5' --emit " + (d / "grid").string());
  EXPECT_EQ(emit.code, 0) << emit.err;
  EXPECT_NE(read(d / "grid" / "points" / "p00001.toml").find("offsets = [0, -2.5]"),
            std::string::npos);
  std::ofstream(d / "train.csv") << "load.offsets,load.scales\n0;-2.5;-17.5,1;0.5;x\n";
  const auto bad = run("sweep " + kFast + " --points " + (d / "train.csv").string() + " --dry-run");
  EXPECT_NE(bad.out.find("refused: load.scales"), std::string::npos) << bad.out << bad.err;
}

// A point whose FE run ends with no result (here not shown steady by its end
// within fem.work_limit: 0.35 of the 8.0e7 DOF-steps the travel rule plans
// from rest, fem.md "Stop on evidence") is collected as cannot judge with its
// reason, never as not run or a pass.
TEST(Sweep, APointWithNoFeResultIsCannotJudge) {
  const auto d = scratch_dir();
  const auto r =
      run("sweep cases/uic60_paper.toml --set load.v=300 --set load.omega=0 --set "
          "foundation.xi=0.02 --set fem.start=rest --set fem.x1_min=-5 --set fem.x1_max=5 --set "
          "fem.work_limit=2.8e7 --grid load.F0=-1e4 --out " +
          (d / "cj").string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("1 cannot_judge"), std::string::npos) << r.out;
  EXPECT_NE(read(d / "cj" / "results.csv").find("not steady on evidence"), std::string::npos);
}

TEST(Sweep, FemOnlyFailingPointsAndStaleResults) {
  const auto d = scratch_dir();
  const auto fem =
      run("sweep " + kFast + " --grid load.v=100,200 --what fem --out " + (d / "fem").string());
  EXPECT_EQ(fem.code, 0) << fem.err;
  EXPECT_NE(fem.out.find("2 ok; finished (FE only, nothing judged) fraction 2/2"),
            std::string::npos)
      << fem.out;
  // A deliberately wrong FE model fails the gate: the sweep says so (exit 1).
  const auto bad = run("sweep " + kFast + " --grid fem.defect=none,foundation_damping_sign --out " +
                       (d / "bad").string());
  EXPECT_EQ(bad.code, 1) << bad.out << bad.err;
  const auto rows = csv(read(d / "bad" / "results.csv"));
  EXPECT_EQ(rows[1][1], "pass");
  EXPECT_EQ(rows[2][1], "fail");
  EXPECT_EQ(run("collect " + (d / "bad").string()).code, 1);
  // A result file that is not this point's is not a finished point: it runs again.
  const auto p0 = d / "bad" / "points" / "p00000.json";
  std::string text = read(p0);
  text.replace(text.find("\"none\""), 6, "\"xxxx\"");
  std::ofstream(p0) << text;
  const auto again =
      run("sweep " + kFast + " --grid fem.defect=none,foundation_damping_sign --out " +
          (d / "bad").string());
  EXPECT_NE(again.err.find("1 finished already"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("point 0 pass"), std::string::npos) << again.err;
}

// Another code's files, one per point by pattern; a file that changes after
// its point was judged makes the point run again.
TEST(Sweep, ExternalResultsByPatternAndTheirChanges) {
  const auto d = scratch_dir();
  for (const char* v : {"100", "200"}) {
    const auto h = (d / ("h_" + std::string(v) + ".csv")).string();
    ASSERT_EQ(
        run("fem " + kFast + " --set load.v=" + v + " --csv /dev/null --export-history " + h).code,
        0);
  }
  const std::string cmd = "sweep " + kFast + " --grid load.v=100,200 --fe-results-pattern " +
                          (d / "h_{load.v}.csv").string() + " --out " + (d / "s").string();
  const auto r = run(cmd);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(read(d / "s" / "points" / "p00001.log").find("h_200.csv"), std::string::npos);
  std::ofstream(d / "h_200.csv", std::ios::app) << "\n";  // the other code wrote it again
  const auto again = run(cmd);
  EXPECT_NE(again.err.find("1 finished already"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("point 1 "), std::string::npos) << again.err;
}
