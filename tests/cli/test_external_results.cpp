// --fe-results with M and V columns, end to end: a history manufactured from
// the closed form itself (so only the plumbing is under test — the reader,
// the interpolation, the fit and the gate of all four quantities — not an FE
// model), then the same file with V's sign flipped, which must fail on V.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/verify/resolved_case.hpp"

using namespace tbeam_test;

namespace {

/// What a manufactured history gets wrong on purpose: w scaled, V modulated
/// ±v_ripple sample by sample (not a steady response: its residual is
/// v_ripple, its halves and its fit agree), w plus w_wobble × max|Φ| at the
/// foundation's cut-off frequency sqrt(k_s/m) everywhere (a transient that
/// does not decay).
struct Defects {
  double w_scale = 1.0, v_ripple = 0.0, w_wobble = 0.0;
};

/// w(x, t) = Re(Φ(x − x_L(t)) e^{iωt}) (and θ, M, V alike) on nodes dx apart,
/// the load advancing `advance` nodes per sample (1: every x1 = x − x_L(t) on
/// a node). Two load periods, the last of which is fitted (ω = 0: 200
/// samples). The case is kCase with `sets`.
void write_history(const fs::path& path, double v_sign, double advance = 1.0,
                   const Defects& bad = {}, const std::vector<std::string>& sets = {}) {
  const auto rc = tbeam::verify::resolve(std::string(TBEAM_SOURCE_DIR) + "/" + kCase, sets);
  const tbeam::analytic::MovingLoadSolution sol(rc.c.model, rc.load, rc.formulation);
  const double dx = 0.05, v = rc.load.v, dt = advance * dx / v, x_start = 40.0;
  const int samples =
      rc.load.omega > 0 ? static_cast<int>(std::ceil(2 * 2 * M_PI / rc.load.omega / dt)) : 200;
  const double w0 = std::abs(sol.at(0.0).Phi), cut_off = std::sqrt(rc.c.model.ks / rc.c.model.m);
  std::ofstream out(path);
  out.precision(17);
  out << "# tbeam-fe-history 1\n# x_start = " << x_start << "\nt,x,w,theta,M,V\n";
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    const std::complex<double> e = std::polar(1.0, rc.load.omega * t);
    const double x0 = x_start + std::floor(v * t / dx + 1e-9) * dx;  // nodes on a fixed dx grid
    const double ripple = 1.0 + (k % 2 ? bad.v_ripple : -bad.v_ripple);
    const double wobble = bad.w_wobble * w0 * std::cos(cut_off * t);
    for (int i = -600; i <= 600; ++i) {  // x1 ∈ [−30, 30] m around the load
      const double x = x0 + i * dx;
      const auto p = sol.at(x - (x_start + v * t));
      out << t << ',' << x << ',' << bad.w_scale * (p.Phi * e).real() + wobble << ','
          << (p.Psi * e).real() << ',' << (p.M * e).real() << ','
          << v_sign * ripple * (p.V * e).real() << '\n';
    }
  }
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(ExternalResults, MAndVColumnsAreGatedAndAWrongSignOfVFails) {
  const auto d = scratch_dir();
  write_history(d / "good.csv", 1.0);
  const auto r = run("verify " + kCase + " --fe-results " + (d / "good.csv").string() + " --json " +
                     (d / "good.json").string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  std::ifstream in(d / "good.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string j = ss.str();
  for (const char* q : {"\"M\": {", "\"V\": {", "\"has_M\": true", "\"has_V\": true"})
    EXPECT_NE(j.find(q), std::string::npos) << q;
  // The manufactured file is the closed form sampled, every x1 on a node (the
  // interpolation is exact there): what is left is round-off (measured
  // 6–8e-16); 1e-12 is the named round-off bound of the gate's own tolerances.
  for (const char* q : {"Phi ", "Psi ", "M   ", "V   "}) {
    const auto at = r.out.find("\n  " + std::string(q));
    ASSERT_NE(at, std::string::npos) << q << r.out;
    EXPECT_LT(std::stod(r.out.substr(at + 3 + 4)), 1e-12) << q;
  }
  write_history(d / "flipped.csv", -1.0);
  const auto f = run("verify " + kCase + " --fe-results " + (d / "flipped.csv").string());
  EXPECT_EQ(f.code, 1) << f.out << f.err;
  EXPECT_NE(f.out.find("V above tolerance"), std::string::npos) << f.out;
  EXPECT_NE(f.err.find("V in the file fits the closed form with its sign flipped"),
            std::string::npos)
      << f.err;
  EXPECT_EQ(r.err.find("sign flipped"), std::string::npos) << r.err;
}

// Off the nodes (the load advances 0.37 of a node per sample): the 4-point
// interpolation of M and V and their steadiness evidence are exercised.
// Measured 6e-6 (an independent probe); 1e-4 is that with a margin of 16 and
// still 100 times below the gate.
TEST(ExternalResults, MAndVInterpolatedBetweenNodes) {
  const auto d = scratch_dir();
  write_history(d / "off.csv", 1.0, 0.37);
  const auto r = run("verify " + kCase + " --fe-results " + (d / "off.csv").string());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  for (const char* q : {"Phi ", "Psi ", "M   ", "V   "}) {
    const auto at = r.out.find("\n  " + std::string(q));
    ASSERT_NE(at, std::string::npos) << q << r.out;
    const double e = std::stod(r.out.substr(at + 3 + 4));
    EXPECT_LT(e, 1e-4) << q;
    EXPECT_GT(e, 1e-12) << q << " (off the nodes the interpolation is not exact)";
  }
}

// Each quantity its own verdict (gate.hpp): a V that is not steady cannot be
// judged — never a pass, though its norm is within tolerance — and does not
// hide Phi's own FAIL; the run is the worst: fail, else cannot judge.
TEST(ExternalResults, EachQuantityIsJudgedOnItsOwnAndTheRunIsTheWorst) {
  const auto d = scratch_dir();
  const auto verify = [&](const std::string& name, const Defects& bad, const std::string& sets) {
    write_history(d / (name + ".csv"), 1.0, 1.0, bad);
    return run("verify " + kCase + sets + " --fe-results " + (d / (name + ".csv")).string() +
               " --json " + (d / (name + ".json")).string() + " --junit " +
               (d / (name + ".xml")).string());
  };
  const auto r = verify("both", {1.02, 0.05, 0.0}, "");
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // Phi 2e-2 fails; V cannot be judged
  EXPECT_NE(r.out.find("V: cannot judge — the file is not a steady response at omega: V deviates"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("RESULT: FAIL — Phi above tolerance against the corrected closed form; V "
                       "cannot be judged (above)"),
            std::string::npos)
      << r.out;
  auto j = nlohmann::json::parse(read(d / "both.json"));
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_FALSE(j.contains("cannot_judge"));
  EXPECT_EQ(j["quantities"]["Phi"]["verdict"], "fail");
  EXPECT_EQ(j["quantities"]["Psi"]["verdict"], "pass");
  EXPECT_EQ(j["quantities"]["V"]["verdict"], "cannot_judge");
  EXPECT_LE(j["quantities"]["V"]["rel_max"].get<double>(), j["quantities"]["V"]["tol"]);
  EXPECT_EQ(j["quantities"]["V"]["pass"], false);  // within tol, not judged: not a pass
  EXPECT_NE(j["quantities"]["V"]["cannot_judge"].get<std::string>().find("V deviates"),
            std::string::npos);
  std::string xml = read(d / "both.xml");
  EXPECT_NE(xml.find("failures=\"1\" errors=\"1\" skipped=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"gate\" message=\"Phi failed the gate"), std::string::npos);
  EXPECT_NE(xml.find("<error type=\"cannot_judge\" message=\"cannot judge V: the file is not a "
                     "steady response"),
            std::string::npos)
      << xml;

  const auto c = verify("v_only", {1.0, 0.05, 0.0}, "");  // Phi passes: V alone decides
  EXPECT_EQ(c.code, 3) << c.out << c.err;
  j = nlohmann::json::parse(read(d / "v_only.json"));
  EXPECT_EQ(j["verdict"], "cannot_judge");
  EXPECT_EQ(j["quantities"]["Phi"]["verdict"], "pass");
  EXPECT_NE(j["cannot_judge"].get<std::string>().find("V deviates"), std::string::npos);
  EXPECT_NE(c.out.find("(Phi, Psi, M within tolerance: a run passes only when every quantity "
                       "judged does)"),
            std::string::npos)
      << c.out;
  xml = read(d / "v_only.xml");
  EXPECT_NE(xml.find("failures=\"0\" errors=\"1\" skipped=\"0\""), std::string::npos) << xml;

  // Judged without V (compare.quantities): a pass that says V was left out.
  const auto p = verify("without_v", {1.0, 0.05, 0.0}, " --set compare.quantities=Phi,Psi,M");
  EXPECT_EQ(p.code, 0) << p.out << p.err;
  EXPECT_NE(p.out.find("\n  V     left out (compare.quantities)\n"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("NOTE: non-default gate setting compare.quantities = \"Phi,Psi,M\" "
                       "(default \"Phi,Psi,M,V\")"),
            std::string::npos)
      << p.out;
  j = nlohmann::json::parse(read(d / "without_v.json"));
  EXPECT_EQ(j["gate"]["left_out"], nlohmann::json::array({"V"}));
  EXPECT_FALSE(j["quantities"].contains("V"));
  xml = read(d / "without_v.xml");
  EXPECT_NE(xml.find("<skipped message=\"left out by compare.quantities = &quot;Phi,Psi,M&quot;\""),
            std::string::npos)
      << xml;
  const auto bad = run("verify " + kCase + " --set compare.quantities=Phi,Mx --fe-results " +
                       (d / "v_only.csv").string());
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("compare.quantities"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("\"Phi\", \"Psi\", \"M\", \"V\""), std::string::npos) << bad.err;
}

// Not steady on an undamped foundation: the reason is the model (no decaying
// transient), not "run longer".
TEST(ExternalResults, AnUndampedFoundationIsNotAStartUpTransientToWaitFor) {
  const auto d = scratch_dir();
  const std::vector<std::string> undamped = {"foundation.xi=0", "load.omega=0"};
  write_history(d / "wobble.csv", 1.0, 1.0, {1.0, 0.0, 0.05}, undamped);
  const auto r = run("verify " + kCase + " --set foundation.xi=0 --set load.omega=0 --fe-results " +
                     (d / "wobble.csv").string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("Phi deviates"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("an undamped foundation has no decaying start-up transient, so the steady "
                       "state is not reached by running longer; judge a damped case "
                       "(foundation.xi > 0)"),
            std::string::npos)
      << r.out;
  // the same defect on the damped case's response: no such claim
  write_history(d / "damped.csv", 1.0, 1.0, {1.0, 0.0, 0.05}, {"load.omega=0"});
  const auto damped =
      run("verify " + kCase + " --set load.omega=0 --fe-results " + (d / "damped.csv").string());
  EXPECT_EQ(damped.code, 3) << damped.out << damped.err;
  EXPECT_EQ(damped.out.find("undamped"), std::string::npos) << damped.out;
}
