#include <gtest/gtest.h>

#include "tbeam/compare/external.hpp"
#include "tbeam/compare/gate.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/error.hpp"

using namespace tbeam::compare;
using cplx = std::complex<double>;

namespace {
Series series(const std::vector<double>& x, double scale, double phase) {
  Series s;
  s.x1 = x;
  for (auto& q : s.q)
    for (double xi : x)
      q.push_back(scale * std::polar(1.0, phase) * cplx(std::exp(-xi * xi), 0.5 * xi));
  return s;
}
}  // namespace

TEST(Metrics, KnownScalingAndPhase) {
  std::vector<double> x;
  for (int i = -20; i <= 20; ++i) x.push_back(0.1 * i);
  const Series ref = series(x, 1.0, 0.0);
  const auto e = errors(series(x, 1.01, 0.0), ref, 0.0);  // uniformly 1 % too large
  EXPECT_NEAR(e.q[0].rel_l2, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].rel_max, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].amp_max, 0.01, 1e-14);
  EXPECT_NEAR(e.q[0].phase_max_deg, 0.0, 1e-12);
  const auto p = errors(series(x, 1.0, 0.02), ref, 0.0);  // rotated by 0.02 rad
  EXPECT_NEAR(p.q[1].phase_max_deg, 0.02 * 180 / M_PI, 1e-10);
  EXPECT_NEAR(p.q[1].rel_max, 2 * std::sin(0.01), 1e-12);
}

TEST(Metrics, ExcludedZoneAndGridCheck) {
  std::vector<double> x = {-1, -0.5, 0, 0.5, 1};
  Series ref = series(x, 1.0, 0.0), bad = ref;
  bad.q[0][2] *= 2.0;  // an error only at x1 = 0
  EXPECT_GT(errors(bad, ref, 0.0).q[0].rel_max, 0.5);
  EXPECT_EQ(errors(bad, ref, 0.3).q[0].rel_max, 0.0);
  EXPECT_EQ(errors(bad, ref, 0.3).points, 4u);
  Series shifted = ref;
  shifted.x1[1] += 0.01;
  EXPECT_THROW(errors(shifted, ref, 0.0), tbeam::InputError);
}

// A train's reference (core/train.hpp): the zone is left out around each of
// its loads, so an error at the second load is out of the away window and an
// error between the loads is in it.
TEST(Metrics, TheExcludedZoneIsAroundEveryLoad) {
  std::vector<double> x = {-3, -2.5, -2, -1, 0, 1};
  Series ref = series(x, 1.0, 0.0);
  ref.loads = {0.0, -2.5};
  Series at_load = ref, between = ref;
  at_load.q[0][1] *= 2.0;  // at the second load, x1 = -2.5
  between.q[0][3] *= 2.0;  // at x1 = -1, between the loads
  EXPECT_EQ(errors(at_load, ref, 0.3).q[0].rel_max, 0.0);
  EXPECT_EQ(errors(at_load, ref, 0.3).points, 4u);
  // doubled values in the window: an error of that value over the largest (> 0.1 here)
  EXPECT_GT(errors(between, ref, 0.3).q[0].rel_max, 0.1);
  Series one = ref;
  one.loads = {0.0};  // the single load's window keeps x1 = -2.5
  EXPECT_GT(errors(at_load, one, 0.3).q[0].rel_max, 0.1);
}

TEST(Gate, PassFailNaNAndAbsentQuantities) {
  std::vector<double> x = {-1, 0, 1};
  const Series ref = series(x, 1.0, 0.0);
  GateOptions g;
  Series s = series(x, 1.005, 0.0);
  auto e = errors(s, ref, 0.0);
  EXPECT_TRUE(apply_gate(e, e, s, ref, g).pass);
  s = series(x, 1.02, 0.0);
  e = errors(s, ref, 0.0);
  EXPECT_FALSE(apply_gate(e, e, s, ref, g).pass);
  s.q[0][0] = cplx(std::nan(""), 0);
  e = errors(s, ref, 0.0);
  EXPECT_FALSE(apply_gate(e, e, s, ref, g).quantity_pass[0]);  // NaN never passes
  s = series(x, 1.0, 0.0);
  s.present = {true, true, false, false};
  s.q[2].assign(3, cplx(1e9, 0));  // garbage in an absent quantity is ignored
  e = errors(s, ref, 0.0);
  EXPECT_TRUE(apply_gate(e, e, s, ref, g).pass);
  EXPECT_THROW(gate_options_table().fill({{"compare.norm", "linf"}}, g), tbeam::InputError);
  g.tol[3] = 2.0;  // above 1 any result passes
  EXPECT_THROW(check(g), tbeam::InputError);
}

// A verdict only from evidence: each way of having nothing to judge gives
// cannot_judge with a reason, never pass (issue reproducers: fem.dt = 1e-300
// gave all-NaN metrics that std::max dropped, and the table showed 0 and PASS).
TEST(Gate, CannotJudgeWithoutEvidence) {
  std::vector<double> x = {-1, -0.5, 0, 0.5, 1};
  const Series ref = series(x, 1.0, 0.0);
  const GateOptions g;
  auto verdict = [&](const Series& test, const Series& reference, double exclude) {
    const auto away = errors(test, reference, exclude), full = errors(test, reference, 0.0);
    return apply_gate(away, full, test, reference, g);
  };
  EXPECT_EQ(verdict(series(x, 1.0, 0.0), ref, 0.0).verdict, Verdict::pass);

  Series nan_mid = series(x, 1.0, 0.0);
  nan_mid.q[1][3] = cplx(std::nan(""), 0.0);  // not the first point: std::max would drop it
  const auto e = errors(nan_mid, ref, 0.0);
  EXPECT_TRUE(std::isnan(e.q[1].rel_max));
  EXPECT_TRUE(std::isnan(e.q[1].rel_l2));
  auto r = verdict(nan_mid, ref, 0.0);
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.reason.find("FE Psi is not finite"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("x1 = 0.5"), std::string::npos) << r.reason;

  Series all_nan = series(x, 1.0, 0.0);
  for (auto& q : all_nan.q) q.assign(x.size(), cplx(std::nan(""), std::nan("")));
  EXPECT_EQ(verdict(all_nan, ref, 0.0).verdict, Verdict::cannot_judge);

  Series inf_im = series(x, 1.0, 0.0);
  inf_im.q[3][0] = cplx(0.0, INFINITY);
  EXPECT_EQ(verdict(inf_im, ref, 0.0).verdict, Verdict::cannot_judge);

  Series bad_ref = ref;
  bad_ref.q[0][4] = cplx(std::nan(""), 0.0);
  r = verdict(series(x, 1.0, 0.0), bad_ref, 0.0);
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_NE(r.reason.find("closed-form Phi"), std::string::npos) << r.reason;

  // the excluded zone covers every point
  r = verdict(series(x, 1.0, 0.0), ref, 5.0);
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_NE(r.reason.find("no point"), std::string::npos) << r.reason;

  // zero load: reference and FE all zero
  Series zero = series(x, 0.0, 0.0);
  r = verdict(zero, zero, 0.0);
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_NE(r.reason.find("zero"), std::string::npos) << r.reason;

  Series none = series(x, 1.0, 0.0);
  none.present = {false, false, false, false};
  EXPECT_EQ(verdict(none, ref, 0.0).verdict, Verdict::cannot_judge);

  Series empty;
  EXPECT_EQ(verdict(empty, Series{}, 0.0).verdict, Verdict::cannot_judge);

  // a real failure stays a failure, not "cannot judge"
  r = verdict(series(x, 1.05, 0.0), ref, 0.0);
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_TRUE(r.reason.empty());
}

// Each quantity its own verdict; the run's the worst of them: any fail →
// fail, else any cannot_judge → cannot_judge, else pass (gate.hpp). A
// quantity that cannot be judged is never a pass, whatever its norm.
TEST(Gate, EachQuantityItsOwnVerdictAndTheRunTheWorst) {
  std::vector<double> x = {-1, -0.5, 0, 0.5, 1};
  const Series ref = series(x, 1.0, 0.0);
  SteadyEvidence unsteady_V;
  unsteady_V.residual[3] = 0.05;  // V not a steady response; its norm is within tol
  const auto gate = [&](double phi_scale, const GateOptions& g) {
    Series s = series(x, 1.0, 0.0);
    for (auto& z : s.q[0]) z *= phi_scale;
    const auto e = errors(s, ref, 0.0);
    return apply_gate(e, e, s, ref, g, &unsteady_V);
  };
  auto r = gate(1.02, GateOptions{});  // Phi 2e-2 > 1e-2
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_TRUE(r.reason.empty()) << r.reason;  // the run's reason only with its cannot_judge
  EXPECT_EQ(r.quantity_verdict[0], Verdict::fail);
  EXPECT_EQ(r.quantity_verdict[1], Verdict::pass);
  EXPECT_EQ(r.quantity_verdict[3], Verdict::cannot_judge);
  EXPECT_LE(r.value[3], 1e-2);
  EXPECT_FALSE(r.quantity_pass[3]);  // within tol, not judged: not a pass
  EXPECT_NE(r.quantity_reason[3].find("V deviates"), std::string::npos) << r.quantity_reason[3];
  EXPECT_TRUE(r.quantity_reason[0].empty());
  EXPECT_FALSE(r.whole_run);

  r = gate(1.005, GateOptions{});  // Phi within tol: V alone decides, and cannot
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.quantity_verdict[0], Verdict::pass);
  EXPECT_TRUE(r.quantity_pass[0]);
  EXPECT_EQ(r.reason, r.quantity_reason[3]);

  GateOptions without_V;
  without_V.judged[3] = false;  // compare.quantities = "Phi,Psi,M"
  r = gate(1.005, without_V);
  EXPECT_EQ(r.verdict, Verdict::pass);
  EXPECT_FALSE(r.quantity_pass[3]);  // left out: neither pass nor fail
  EXPECT_TRUE(r.quantity_reason[3].empty());
  EXPECT_EQ(gate(1.02, without_V).verdict, Verdict::fail);

  // every quantity the file gives left out: nothing to judge, for the whole run
  Series phi_only = series(x, 1.0, 0.0);
  phi_only.present = {true, false, false, false};
  GateOptions psi;
  psi.judged = {false, true, false, false};
  const auto e = errors(phi_only, ref, 0.0);
  r = apply_gate(e, e, phi_only, ref, psi);
  EXPECT_EQ(r.verdict, Verdict::cannot_judge);
  EXPECT_TRUE(r.whole_run);
  EXPECT_NE(r.reason.find("none of the quantities judged (compare.quantities = \"Psi\")"),
            std::string::npos)
      << r.reason;

  // a whole-run reason: every quantity given cannot be judged, with that reason
  const auto away = errors(phi_only, ref, 5.0);
  r = apply_gate(away, e, phi_only, ref, GateOptions{});
  EXPECT_TRUE(r.whole_run);
  EXPECT_EQ(r.quantity_verdict[0], Verdict::cannot_judge);
  EXPECT_FALSE(r.quantity_pass[0]);
  EXPECT_EQ(r.quantity_reason[0], r.reason);
}

TEST(Metrics, NormsDoNotOverflowOrUnderflow) {
  // |r|² of a response of 1e300 (or 1e-300) overflows (underflows): rel_l2 was
  // NaN under a passing rel_max. The norms are scale-free now.
  std::vector<double> x;
  for (int i = -20; i <= 20; ++i) x.push_back(0.1 * i);
  const auto e = errors(series(x, 1.01, 0.0), series(x, 1.0, 0.0), 0.0);
  for (double scale : {1e300, 1e-300}) {
    const auto es = errors(series(x, 1.01 * scale, 0.0), series(x, scale, 0.0), 0.0);
    EXPECT_NEAR(es.q[0].rel_l2, e.q[0].rel_l2, 1e-12) << scale;
    EXPECT_NEAR(es.q[0].rel_max, e.q[0].rel_max, 1e-12) << scale;
  }
}
