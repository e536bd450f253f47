// The probed buffers (fem.buffer_level = auto; fem/src/plan/buffer_probe.hpp,
// docs/fem.md, "Buffers and layers"), checked against what the probe does not
// use: a beam whose buffers reach 1e-6 instead of its 1e-4 reference, built
// here, and the time-stepped runs themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "plan/buffer_probe.hpp"
#include "plan_cases.hpp"
#include "rail_runs.hpp"
#include "tbeam/fem/moving_frame_start.hpp"
#include "tbeam/fem/plan.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

/// The run's layout with `rear` and `front` more whole elements in its buffers.
fem::BeamLayout lengthened(fem::BeamLayout b, long rear, long front) {
  b.x_start += static_cast<double>(rear) * b.h;
  b.length += static_cast<double>(rear + front) * b.h;
  b.ramp = 0.0;
  return b;
}

/// Whole elements that take a buffer of `length` [m] to where a field decaying
/// at `decay` [1/m] has fallen to `level`.
long elements_to(double level, double decay, double length, double h) {
  return std::max(0L, static_cast<long>(std::ceil((std::log(1 / level) / decay - length) / h)));
}

/// max |w_a − w_b| / max |w_b| and the same for M = EI θ' over the window
/// points at least 3 elements from the load, U from (∗) on each beam.
std::array<double, 2> steady_difference(const Model& m, const MovingLoad& L,
                                        const fem::BeamLayout& a, const fem::BeamLayout& b) {
  const fem::FeBeam beam_a(m, L, a), beam_b(m, L, b);
  const Eigen::VectorXcd Ua = fem::moving_frame_field(beam_a), Ub = fem::moving_frame_field(beam_b);
  const fem::Vector ar = Ua.real(), ai = Ua.imag(), br = Ub.real(), bi = Ub.imag();
  double dw = 0, sw = 0, dm = 0, sm = 0;
  for (double x1 = -5.0; x1 <= 5.0 + 1e-9; x1 += 0.1) {
    if (std::abs(x1) < 3 * a.h) continue;
    const auto fa = beam_a.field(ar, a.x_start + x1), ga = beam_a.field(ai, a.x_start + x1);
    const auto fb = beam_b.field(br, b.x_start + x1), gb = beam_b.field(bi, b.x_start + x1);
    const std::complex<double> wa(fa.w, ga.w), wb(fb.w, gb.w);
    const std::complex<double> ma(fa.dtheta, ga.dtheta), mb(fb.dtheta, gb.dtheta);
    dw = std::max(dw, std::abs(wa - wb));
    sw = std::max(sw, std::abs(wb));
    dm = std::max(dm, std::abs(ma - mb));
    sm = std::max(sm, std::abs(mb));
  }
  return {dw / sw, dm / sm};
}

/// max |Q_a − Q_b| / max |Q_b| over the window for Q = Φ, Ψ, M, V (k = 0 … 3).
double quantity_difference(const fem::FemResult& a, const fem::FemResult& b, int k) {
  double num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < a.points.size(); ++j) {
    const fem::SteadyPoint &p = a.points[j], &q = b.points[j];
    const std::complex<double> pa[4] = {p.Phi, p.Psi, p.M, p.V}, qb[4] = {q.Phi, q.Psi, q.M, q.V};
    num = std::max(num, std::abs(pa[k] - qb[k]));
    den = std::max(den, std::abs(qb[k]));
  }
  return num / den;
}

}  // namespace

// v = 600 m/s, ω = 0, ξ = 0.1: the static-like field decays slowly and the
// layers reflect some of it; the probe takes a level it measured, and against
// a beam whose buffers reach 1e-6 (not the probe's 1e-4 reference) the taken
// beam's steady state is within the probe's bound (kProbeShare of the stop's:
// w fem.steady_tol, M 10 × it); the shortest buffers the probe refused are not.
TEST(BufferProbe, TakenBuffersKeepTheSteadyStateOfMuchLongerOnes) {
  const Model m = rail(0.1);
  MovingLoad L = load(0.0);
  L.v = 600;
  const fem::FemOptions o = window5("newmark");
  const fem::FemSetup s = fem::plan(m, L, o);
  ASSERT_FALSE(std::isnan(s.buffer_probe[0]));
  ASSERT_EQ(s.layout.coarse_length, 0.0);  // the lengthening below is of a uniform beam
  const double h = s.layout.h;
  const double rear_decay = test::slowest_decay(m, L, false);
  const double front_decay = test::slowest_decay(m, L, true);
  const fem::BeamLayout long_beam =
      lengthened(s.layout, elements_to(1e-6, rear_decay, s.buffer_rear, h),
                 elements_to(1e-6, front_decay, s.buffer_front, h));
  const double bound = fem::planning::kProbeShare * fem::kDefaultSteadyTol;
  const auto taken = steady_difference(m, L, s.layout, long_beam);
  EXPECT_LE(taken[0], bound);
  EXPECT_LE(taken[1], fem::kForceSteadyFactor * bound);
  RecordProperty("buffer_level", sci(s.buffer_level));
  RecordProperty("w_M_against_1e-6", sci(taken[0]) + " " + sci(taken[1]));
  // the floor (the window edge + 2 m), refused: its difference is over the bound
  ASSERT_LT(s.buffer_level, 1.0);
  const long rear_cut = static_cast<long>(std::floor((s.buffer_rear - 7.0) / h));
  const long front_cut = static_cast<long>(std::floor((s.buffer_front - 7.0) / h));
  const fem::BeamLayout floor_beam = lengthened(s.layout, -rear_cut, -front_cut);
  const auto at_floor = steady_difference(m, L, floor_beam, long_beam);
  EXPECT_GT(std::max(at_floor[0] / bound, at_floor[1] / (fem::kForceSteadyFactor * bound)), 1.0);
  RecordProperty("w_M_at_the_floor", sci(at_floor[0]) + " " + sci(at_floor[1]));
}

// The time-stepped run on the probed beam gives the steady state of the run
// on the rule's (fem.buffer_level = 1e-4): each run's transient is within the
// stop's bound and the domain's difference within it too, so the two differ
// by at most 3 × the bound (ξ = 0.1, ω = ω_r, 200 m/s; the probe takes
// shorter buffers here).
TEST(BufferProbe, TheRunOnTheProbedBeamGivesTheRulesSteadyState) {
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  fem::FemOptions o = window5("newmark");
  const fem::FemSetup probed = fem::plan(m, L, o);
  ASSERT_GT(probed.buffer_level, fem::kBufferLevel);
  o.buffer_level = fem::kBufferLevel;
  const fem::FemSetup rule = fem::plan(m, L, o);
  EXPECT_LT(probed.layout.length, rule.layout.length);
  const auto a = fem::run_moving_load(m, L, window5("newmark"), probed, nullptr);
  const auto b = fem::run_moving_load(m, L, o, rule, nullptr);
  std::string figures;
  for (int k = 0; k < 4; ++k) {
    const double bound = (k < 2 ? 1.0 : fem::kForceSteadyFactor) * fem::kDefaultSteadyTol;
    const double d = quantity_difference(a, b, k);
    EXPECT_LE(d, 3 * bound) << k;
    figures += sci(d) + " ";
  }
  RecordProperty("lengths", sci(probed.layout.length) + " " + sci(rule.layout.length));
  RecordProperty("Phi_Psi_M_V_difference", figures);
}
