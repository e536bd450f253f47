// --fe-results with M and V columns, end to end: a history manufactured from
// the closed form itself (so only the plumbing is under test — the reader,
// the interpolation, the fit and the gate of all four quantities — not an FE
// model), then the same file with V's sign flipped, which must fail on V.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>

#include "cli_run.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/verify/resolved_case.hpp"

using namespace tbeam_test;

namespace {

/// w(x, t) = Re(Φ(x − x_L(t)) e^{iωt}) (and θ, M, V alike) on nodes dx apart,
/// the load advancing `advance` nodes per sample (1: every x1 = x − x_L(t) on
/// a node). Two load periods, the last of which is fitted.
void write_history(const fs::path& path, double v_sign, double advance = 1.0) {
  const auto rc = tbeam::verify::resolve(std::string(TBEAM_SOURCE_DIR) + "/" + kCase, {});
  const tbeam::analytic::MovingLoadSolution sol(rc.c.model, rc.load, rc.formulation);
  const double dx = 0.05, v = rc.load.v, dt = advance * dx / v, x_start = 40.0;
  const int samples = static_cast<int>(std::ceil(2 * 2 * M_PI / rc.load.omega / dt));
  std::ofstream out(path);
  out.precision(17);
  out << "# tbeam-fe-history 1\n# x_start = " << x_start << "\nt,x,w,theta,M,V\n";
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    const std::complex<double> e = std::polar(1.0, rc.load.omega * t);
    const double x0 = x_start + std::floor(v * t / dx + 1e-9) * dx;  // nodes on a fixed dx grid
    for (int i = -600; i <= 600; ++i) {  // x1 ∈ [−30, 30] m around the load
      const double x = x0 + i * dx;
      const auto p = sol.at(x - (x_start + v * t));
      out << t << ',' << x << ',' << (p.Phi * e).real() << ',' << (p.Psi * e).real() << ','
          << (p.M * e).real() << ',' << v_sign * (p.V * e).real() << '\n';
    }
  }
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
