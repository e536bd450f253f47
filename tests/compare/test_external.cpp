// The external-results reader and extraction, on a manufactured history whose
// steady state is known exactly: w(x, t) = Re(Φ(x − x_L(t)) e^{iωt}).
#include <gtest/gtest.h>

#include <complex>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "tbeam/compare/external.hpp"
#include "tbeam/compare/gate.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam;
using namespace tbeam::compare;
using tbeam::interop::read_external_history;
namespace fs = std::filesystem;

namespace {
std::complex<double> phi(double x1) {
  return std::complex<double>(std::exp(-0.3 * x1 * x1), 0.2 * std::sin(x1));
}

std::string write_history(const std::string& name, bool theta,
                          const std::string& header_extra = "") {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream out(p);
  out.precision(17);  // times exact: the fit's only error is the interpolation's
  out << "# tbeam-fe-history 1\n" << header_extra << (theta ? "t,x,w,theta\n" : "t,x,w\n");
  const double v = 50, w = 100, x0 = 10;
  for (int k = 0; k < 80; ++k) {
    const double t = 1.0 + k * (2 * M_PI / w) / 40.0;  // 2 periods, 40 samples each
    for (int i = 0; i <= 400; ++i) {
      const double x = 50.0 + 0.05 * i;
      const double x1 = x - (x0 + v * t);
      const double val = std::real(phi(x1) * std::exp(std::complex<double>(0, w * t)));
      out << t << ',' << x << ',' << val;
      if (theta) out << ',' << 2 * val;
      out << '\n';
    }
  }
  return p.string();
}
}  // namespace

TEST(External, RecoversAKnownSteadyState) {
  const auto path = write_history("tbeam_ext_ok.csv", true, "# x_start = 10\n");
  MovingLoad L;
  L.v = 50;
  L.omega = 100;
  const auto h = read_external_history(path);
  EXPECT_TRUE(h.has_theta);
  EXPECT_EQ(h.times.size(), 80u);
  std::vector<double> x1 = {-3, -1, 0, 0.5, 2};
  const auto s = extract_steady_state(h, L, x1, 2);
  for (std::size_t j = 0; j < x1.size(); ++j) {
    // 4-point Lagrange on a 0.05 m grid: error O(h⁴ Φ'''') ≈ 1e-6 here.
    EXPECT_LT(std::abs(s.q[0][j] - phi(x1[j])), 1e-5) << x1[j];
    EXPECT_LT(std::abs(s.q[1][j] - 2.0 * phi(x1[j])), 2e-5) << x1[j];
  }
  EXPECT_FALSE(s.present[2]);
  EXPECT_FALSE(s.present[3]);
}

TEST(External, FormatErrorsNameTheProblem) {
  auto expect = [](const std::string& path, const std::string& needle) {
    try {
      read_external_history(path);
      FAIL() << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect(write_history("tbeam_ext_nostart.csv", false), "x_start");
  expect("/nonexistent/file.csv", "cannot open");
  const fs::path p = fs::temp_directory_path() / "tbeam_ext_bad.csv";
  std::ofstream(p) << "# tbeam-fe-history 1\n# x_start = 0\nt,x,w\n0.1,1,abc\n";
  expect(p.string(), ":4:");
}

// compare.t_min: the rows before it are dropped (a start-up transient), and a
// t_min past the file is refused naming the key.
TEST(External, FromTimeDropsEarlierRows) {
  const auto path = write_history("tbeam_ext_tmin.csv", true, "# x_start = 10\n");
  const auto h = read_external_history(path);
  const auto later = from_time(h, h.times[40]);  // the second of the two periods
  EXPECT_EQ(later.times.size(), 40u);
  EXPECT_EQ(later.times.front(), h.times[40]);
  EXPECT_EQ(later.w.front(), h.w[40]);
  EXPECT_EQ(later.theta.size(), 40u);
  MovingLoad L;
  L.v = 50;
  L.omega = 100;
  std::vector<double> x1 = {-1, 0, 2};
  const auto s = extract_steady_state(later, L, x1, 1);
  for (std::size_t j = 0; j < x1.size(); ++j)  // the interpolation bound of the test above
    EXPECT_LT(std::abs(s.q[0][j] - phi(x1[j])), 1e-5) << x1[j];
  EXPECT_EQ(from_time(h, std::nan("")).times.size(), h.times.size());  // omitted: every row
  try {
    from_time(h, 100.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "compare.t_min");
  }
}

namespace {

/// The manufactured history of write_history in memory, with w (and M) changed
/// by `edit(k, t, value)` for sample k at time t.
ExternalHistory manufactured(const std::function<double(int, double, double)>& edit,
                             bool with_M = false) {
  ExternalHistory h;
  h.x_start = 10;
  h.has_M = with_M;
  const double v = 50, w = 100;
  for (int k = 0; k < 80; ++k) {
    const double t = 1.0 + k * (2 * M_PI / w) / 40.0;  // 2 periods, 40 samples each
    h.times.push_back(t);
    std::vector<double> xs, ws, ms;
    for (int i = 0; i <= 400; ++i) {
      const double x = 50.0 + 0.05 * i, x1 = x - (10 + v * t);
      const double val = std::real(phi(x1) * std::exp(std::complex<double>(0, w * t)));
      xs.push_back(x);
      ws.push_back(edit(k, t, val));
      ms.push_back(with_M ? val * (k % 2 ? 1.8 : 0.2) : 0.0);  // ±80 % sample by sample
    }
    h.x.push_back(xs);
    h.w.push_back(ws);
    h.theta.push_back(std::vector<double>(xs.size(), 0.0));
    h.M.push_back(ms);
    h.V.push_back(std::vector<double>(xs.size(), 0.0));
  }
  return h;
}

std::string reason_for(const ExternalHistory& h) {
  MovingLoad L;
  L.v = 50;
  L.omega = 100;
  SteadyEvidence e;
  const auto s = extract_steady_state(h, L, {-3, -1, 0.5, 2}, 2, &e);
  return steadiness_reason(e, s, GateOptions{});
}

}  // namespace

TEST(External, AKickBetweenTheWindowsHalvesIsNotSteady) {
  // clean: no reason; the response 0.5 % larger in the second half (a
  // transient still decaying, a restart's kick) drifts 5e-3 > 0.1 × tol_Phi
  // though each sample is within 0.5 % of the fit: refused
  EXPECT_EQ(reason_for(manufactured([](int, double, double w) { return w; })), "");
  const auto why =
      reason_for(manufactured([](int k, double, double w) { return w * (k >= 40 ? 1.005 : 1.0); }));
  EXPECT_NE(why.find("not steady: Phi changes by"), std::string::npos) << why;
}

TEST(External, RecoveredForcesThatAreNotAResponseAreRefusedToo) {
  // M alternating ±80 % sample by sample: its halves agree (no drift), its
  // residual does not — M and V are held to the residual rule like Φ
  const auto why = reason_for(manufactured([](int, double, double w) { return w; }, true));
  EXPECT_NE(why.find("M deviates"), std::string::npos) << why;
}

TEST(External, TooFewSamplesToCompareTheHalvesCannotBeJudged) {
  auto h = manufactured([](int, double, double w) { return w; });
  MovingLoad L;
  L.v = 50;
  L.omega = 0;
  h.times.resize(6), h.x.resize(6), h.w.resize(6), h.theta.resize(6), h.M.resize(6), h.V.resize(6);
  EXPECT_THROW(extract_steady_state(h, L, {-3, 2}, 2), CannotJudge);  // < 2 × kMinHalfSamples
}

// Where the case's foundation cannot let a start-up transient decay, the
// reason says so instead of "run longer": undamped (decay rate 0), or a decay
// time too long for the run (the window begins before the transient, taken
// as large as the response, falls to the bound).
TEST(External, AnUndampedFoundationIsNotAdvisedToRunLonger) {
  SteadyEvidence e;
  e.residual[0] = 0.163;  // measured on another code's undamped run
  e.window_start = 0.2;
  const GateOptions g;
  const auto reason = [&](double rate) {
    e.decay_rate = rate;
    return quantity_steadiness_reason(0, e, g);
  };
  const std::string undamped = reason(0.0);
  EXPECT_NE(undamped.find("Phi deviates"), std::string::npos) << undamped;
  EXPECT_NE(undamped.find("an undamped foundation has no decaying start-up transient"),
            std::string::npos)
      << undamped;
  EXPECT_NE(undamped.find("not reached by running longer"), std::string::npos) << undamped;
  EXPECT_NE(undamped.find("judge a damped case (foundation.xi > 0)"), std::string::npos)
      << undamped;
  // ln(1/0.01) / 2 s⁻¹ = 2.3 s needed, the window begins at 0.2 s
  const std::string light = reason(2.0);
  EXPECT_NE(light.find("cannot decay in this run"), std::string::npos) << light;
  EXPECT_NE(light.find("run past 2.3 s"), std::string::npos) << light;
  // 2.3 / 100 s: decayed long before the window; the plain reason
  const std::string damped = reason(100.0);
  EXPECT_EQ(damped.find("undamped"), std::string::npos) << damped;
  EXPECT_EQ(damped.find("cannot decay"), std::string::npos) << damped;
  EXPECT_NE(damped.find("a start-up transient"), std::string::npos) << damped;
  EXPECT_EQ(reason(std::nan("")), damped);  // not known: no claim either way
  // the drift's advice likewise
  e.residual[0] = 0.0;
  e.drift[0] = 5e-3;
  EXPECT_NE(reason(0.0).find("not reached by running longer"), std::string::npos) << reason(0.0);
  EXPECT_NE(reason(100.0).find("run longer or raise compare.t_min"), std::string::npos);
}
