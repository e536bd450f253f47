#include <gtest/gtest.h>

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
