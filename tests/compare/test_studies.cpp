// Convergence of the FE model against the closed form, with the observed order
// asserted in bands around the measured rates (constant load, paper rail).
#include <gtest/gtest.h>

#include "study_rail.hpp"
#include "tbeam/compare/convergence.hpp"
#include "tbeam/compare/verify.hpp"

using namespace tbeam;
using namespace tbeam::compare;

TEST(Study, ElementSizeConvergence) {
  const Model m = test::study_rail();
  const MovingLoad L = test::constant_load();
  const std::vector<double> h = {0.16, 0.08, 0.04};
  std::vector<double> away, full, f;
  double exact = 0;
  for (double hi : h) {
    fem::FemOptions o;
    o.integrator = fem::Integrator::newmark;
    o.stop = fem::StopRule::planned;  // as converge runs them: the finest error above the transient
    o.h = hi;
    const auto r = fem::run_moving_load(m, L, o);
    const auto v = verify(m, L, from_fem(r), r.setup.layout.h, GateOptions{});
    away.push_back(v.away.q[0].rel_max);
    full.push_back(v.full.q[0].rel_max);
    const auto j =
        static_cast<std::size_t>(std::find(v.fe.x1.begin(), v.fe.x1.end(), 0.0) - v.fe.x1.begin());
    f.push_back(v.fe.q[0][j].real());
    exact = v.corrected.q[0][j].real();
  }
  // Away from the load Φ converges at O(h²) (the element's modal order; measured
  // 2.03, 1.92); over the full window the kink under the load limits it to O(h)
  // (measured 0.98, 0.99). Bands: ±0.25 and ±0.15.
  for (double p : observed_orders(h, away)) EXPECT_NEAR(p, 2.0, 0.25);
  for (double p : observed_orders(h, full)) EXPECT_NEAR(p, 1.0, 0.15);
  // Richardson on Re Φ(0) must land far closer to the closed form than the
  // finest run (measured: 2.4e-5 with h down to 0.02; the finest run 1.8e-3 off).
  const auto rich = richardson(h, f);
  ASSERT_TRUE(rich.has_value());
  EXPECT_LT(std::abs(rich->extrapolated - exact), 0.1 * std::abs(f.back() - exact));
  EXPECT_NEAR(rich->order, 1.0, 0.2);
}

TEST(Study, GateCatchesAWrongDampingSign) {
  // The deliberately broken FE variant (fem.defect) must fail the gate.
  const Model m = test::study_rail();
  const MovingLoad L = test::constant_load();
  fem::FemOptions o;
  o.integrator = fem::Integrator::newmark;
  o.defect = fem::Defect::foundation_damping_sign;
  const auto r = fem::run_moving_load(m, L, o);
  const auto v = verify(m, L, from_fem(r), r.setup.layout.h, GateOptions{});
  EXPECT_FALSE(v.gate.pass);
  o.defect = fem::Defect::none;
  const auto ok = fem::run_moving_load(m, L, o);
  EXPECT_TRUE(verify(m, L, from_fem(ok), ok.setup.layout.h, GateOptions{}).gate.pass);
}
