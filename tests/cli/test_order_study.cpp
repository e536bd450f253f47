// `tbeam converge --fe-results … --formal-order P`: another code's order of
// accuracy judged from its files. The "other code" is tbeam's own FE run
// through `tbeam fem --export-history` (the file format any code writes), and
// a manufactured first-order defect of it: w and θ scaled by 1 + c h, which
// adds an O(h) error of size c h to an O(h²) code (c chosen so that every run
// passes the 1 % gate on its own).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"

using namespace tbeam_test;

namespace {

const std::vector<std::string> kH = {"0.32", "0.16", "0.08"};
/// The defect's size per metre of h: 2.5 % at h = 1 m, 0.2 % at the finest run.
constexpr double kDefectPerMetre = 0.025;

/// `tbeam fem --export-history` of the paper's case at element size h.
std::string export_history(const fs::path& dir, const std::string& h) {
  const std::string path = (dir / ("h" + h + ".csv")).string();
  const auto r = run("fem " + kCase + " --set fem.h=" + h + " --export-history " + path);
  EXPECT_EQ(r.code, 0) << r.err;
  return path;
}

/// The same file with w and θ (columns 3 and 4) scaled by `s`.
std::string scaled(const std::string& path, double s) {
  const std::string out_path = path.substr(0, path.size() - 4) + "_defect.csv";
  std::ifstream in(path);
  std::ofstream out(out_path);
  out.precision(17);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 't') {
      out << line << '\n';
      continue;
    }
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    out << cells[0] << ',' << cells[1] << ',' << std::stod(cells[2]) * s << ','
        << std::stod(cells[3]) * s << '\n';
  }
  return out_path;
}

std::string joined(const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += (s.empty() ? "" : ",") + f;
  return s;
}

}  // namespace

TEST(OrderStudy, AFirstOrderDefectPassesEveryRunAndFailsTheOrder) {
  const fs::path dir = scratch_dir();
  std::vector<std::string> exact, defect;
  for (const auto& h : kH) {
    exact.push_back(export_history(dir, h));
    defect.push_back(scaled(exact.back(), 1.0 + kDefectPerMetre * std::stod(h)));
  }
  // The true histories: order 2 (each file states its h).
  const auto good = run("converge " + kCase + " --fe-results " + joined(exact) +
                        " --formal-order 2 --json " + (dir / "good.json").string());
  EXPECT_EQ(good.code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("ORDER: PASS"), std::string::npos) << good.out;
  // Each run of the defect series passes the gate on its own …
  for (const auto& f : defect) {
    const auto v = run("verify " + kCase + " --fe-results " + f);
    EXPECT_EQ(v.code, 0) << f << '\n' << v.out << v.err;
  }
  // … and the series fails the order study, naming the quantity and its order.
  const std::string junit = (dir / "defect.xml").string();
  const auto bad = run("converge " + kCase + " --fe-results " + joined(defect) +
                       " --formal-order 2 --junit " + junit);
  EXPECT_EQ(bad.code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("ORDER: FAIL — Phi: observed order 1.0"), std::string::npos) << bad.out;
  std::ifstream in(junit);
  std::stringstream xml;
  xml << in.rdbuf();
  EXPECT_NE(xml.str().find("<failure type=\"order\" message=\"Phi: observed order 1.0"),
            std::string::npos)
      << xml.str();
  // Without a formal order the study is reported, not judged.
  EXPECT_EQ(run("converge " + kCase + " --fe-results " + joined(defect)).code, 0);
  // A quantity named with a formal order that the files do not give (M) cannot
  // be judged: the study never passes on the others alone.
  const auto named =
      run("converge " + kCase + " --fe-results " + joined(exact) + " --formal-order Phi=2,M=1");
  EXPECT_EQ(named.code, 3) << named.out << named.err;
  EXPECT_NE(named.out.find("given by no run"), std::string::npos) << named.out;
}

TEST(OrderStudy, ResolutionsAreGivenOrStatedAndRefusedWhenNeither) {
  const fs::path dir = scratch_dir();
  const std::string f = export_history(dir, "0.32");
  // A history that states no h: the line removed.
  const std::string bare = (dir / "bare.csv").string();
  {
    std::ifstream in(f);
    std::ofstream out(bare);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("# h =", 0) != 0) out << line << '\n';
  }
  const auto none =
      run("converge " + kCase + " --fe-results " + bare + "," + f + " --formal-order 2");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("--h: " + bare + " states no h"), std::string::npos) << none.err;
  const auto count = run("converge " + kCase + " --fe-results " + bare + "," + f + " --h 0.3");
  EXPECT_EQ(count.code, 2);
  EXPECT_NE(count.err.find("--h: 1 values for 2 files"), std::string::npos) << count.err;
  const auto twice = run("converge " + kCase + " --fe-results " + f + "," + f);
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("--fe-results"), std::string::npos) << twice.err;
  // Two runs: orders but no judgement of them.
  const auto two = run("converge " + kCase + " --fe-results " + bare + "," + f +
                       " --h 0.5,0.32 --formal-order 2");
  EXPECT_EQ(two.code, 3) << two.out << two.err;
  EXPECT_NE(two.err.find("at least 3"), std::string::npos) << two.err;
  // A value given must be the one the file states.
  const auto stated = run("converge " + kCase + " --fe-results " + bare + "," + f + " --h 0.5,0.3");
  EXPECT_EQ(stated.code, 2);
  EXPECT_NE(stated.err.find("states h = 0.32, the study gives 0.3"), std::string::npos)
      << stated.err;
  // Flags that would loosen or not act are refused, naming themselves.
  for (const auto& [args, flag] : std::vector<std::pair<std::string, std::string>>{
           {" --formal-order 2 --order-band 0.6", "--order-band"},
           {" --order-band 0.2", "--order-band"},
           {" --jobs 2", "--jobs"},
           {" --h 0.5,0.32 --param dt", "--param"}}) {
    const auto r = run("converge " + kCase + " --fe-results " + bare + "," + f + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(flag), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_EQ(run("converge " + kCase + " --rtol 1e-4,1e-5 --formal-order 1").code, 2);
  const auto junit = run("converge " + kCase + " --fe-results " + f + " --junit x.xml");
  EXPECT_EQ(junit.code, 2);
  EXPECT_NE(junit.err.find("--junit"), std::string::npos) << junit.err;
}

TEST(OrderStudy, AnIntegratorThatLostAnOrderPassesTheFinestRunAndFailsTheOrder) {
  // fem.defect = "load_one_step_late": Newmark's step takes the load of the
  // step before, an O(dt) delay (fem/options.hpp); dt follows h. Each run is
  // tbeam's own FE run, with twice the planned travel (35.8 m on this case):
  // the start-up transient then decays to 1e-8 instead of fem.travel's 1e-4,
  // whose floor (4.1e-5 of max|Φ|) the h = 0.04 m error reaches otherwise.
  const std::string runs_of =
      " --h 0.16,0.08,0.04 --set fem.integrator=newmark --set fem.travel=72";
  const fs::path dir = scratch_dir();
  const std::string json = (dir / "study.json").string();
  const auto r = run("converge " + kCase + runs_of +
                     " --set fem.defect=load_one_step_late --formal-order Phi=2,Psi=2 --jobs 2 "
                     "--json " +
                     json);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  const auto& runs = j.at("runs");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[2].at("h").get<double>(), 0.04);
  EXPECT_EQ(runs[2].at("verdict"),
            "pass");  // every quantity within the 1 % gate at the finest mesh
  const auto& phi = j.at("order_verification").at("quantities").at("Phi");
  EXPECT_EQ(phi.at("verdict"), "fail");
  EXPECT_NEAR(phi.at("observed").get<double>(), 1.0, 0.3);  // the delay's order
  // The same study of the correct code passes the order gate.
  const auto good = run("converge " + kCase + runs_of + " --formal-order Phi=2,Psi=2 --jobs 2");
  EXPECT_EQ(good.code, 0) << good.out << good.err;
}

TEST(OrderStudy, ASweepOverHIsCollectedAsAnOrderMap) {
  // Two damping ratios, each an order study over h: the correct code passes
  // both, the one-step-late load fails both; a sweep that does not vary fem.h
  // has no order map.
  const fs::path dir = scratch_dir();
  const std::string grid = " --grid fem.h=0.32,0.16,0.08 --grid foundation.xi=0.1,0.2 --jobs 2";
  const std::string good = (dir / "good").string(), late = (dir / "late").string();
  run("sweep " + kCase + grid + " --out " +
      good);  // exit 1: h = 0.32 fails the 1 % gate at ξ = 0.2
  const auto g = run("collect " + good + " --study h --formal-order Phi=2,Psi=2");
  EXPECT_EQ(g.code, 0) << g.out << g.err;
  EXPECT_NE(g.out.find("2 pass, 0 fail, 0 cannot judge"), std::string::npos) << g.out;
  EXPECT_TRUE(fs::exists(good + "/orders.csv"));
  run("sweep " + kCase + grid +
      " --set fem.defect=load_one_step_late --set fem.integrator=newmark" + " --out " +
      late);  // exit 1: coarse points fail the gate
  const auto l = run("collect " + late + " --study h --formal-order Phi=2");
  EXPECT_EQ(l.code, 1) << l.out << l.err;
  EXPECT_NE(l.out.find("0 pass, 2 fail"), std::string::npos) << l.out;
  const std::string flat = (dir / "flat").string();
  run("sweep " + kCase + " --grid foundation.xi=0.1,0.2 --out " + flat);
  const auto f = run("collect " + flat + " --study h --formal-order 2");
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("--study"), std::string::npos) << f.err;
}

TEST(OrderStudy, AnEmittedStudyIsJudgedWhenCollectedWithAFormalOrder) {
  // The jobs of `converge --emit` run as a scheduler would, then `collect
  // --formal-order` judges them (never reported as judged without it).
  const fs::path dir = scratch_dir();
  const std::string emit = (dir / "emit").string();
  ASSERT_EQ(run("converge " + kCase + " --h 0.32,0.16,0.08 --emit " + emit).code, 0);
  std::ifstream jobs(emit + "/jobs.txt");
  for (std::string line; std::getline(jobs, line);) {
    const int status = std::system(line.c_str());  // 0 or 1: a coarse run may fail the 1 % gate
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) <= 1) << line;
  }
  const auto judged = run("collect " + emit + " --formal-order Phi=2");
  EXPECT_EQ(judged.code, 0) << judged.out << judged.err;
  EXPECT_NE(judged.out.find("ORDER: PASS"), std::string::npos) << judged.out;
  EXPECT_EQ(run("collect " + emit + " --study h --formal-order 2").code, 2);
  EXPECT_EQ(run("collect " + emit + " --order-band 0.2").code, 2);
}
