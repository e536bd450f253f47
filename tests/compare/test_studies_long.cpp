// Long studies (CTest label `long`, outside the default run): the shear force's
// convergence with and without numerical damping of the mesh's own radiation
// (docs/verification.md, "Convergence studies"). Constant load, paper rail, Newmark.
#include <gtest/gtest.h>

#include "study_rail.hpp"
#include "tbeam/compare/convergence.hpp"
#include "tbeam/compare/verify.hpp"

using namespace tbeam;
using namespace tbeam::compare;

namespace {

/// V's rel_max away from the load (gate window) for element size h, Newmark's
/// ρ∞ and the moving-frame filter's width (fem.wave_filter).
double v_away(double h, double rho_inf, double wave_filter) {
  const Model m = test::study_rail();
  const MovingLoad L = test::constant_load();
  fem::FemOptions o;
  o.integrator = fem::Integrator::newmark;
  o.h = h;
  o.rho_inf = rho_inf;
  o.wave_filter = wave_filter;
  const auto r = fem::run_moving_load(m, L, o);
  return verify(m, L, from_fem(r), r.setup.layout.h, GateOptions{}).away.q[3].rel_max;
}

}  // namespace

TEST(StudyLong, DampingTheMeshRadiationKeepsTheShearConverging) {
  // The model without fem.wave_filter (which removes mesh-scale waves of its
  // own): the radiation is the integrator's to damp. Measured: ρ∞ = 1 gives V
  // away 1.10e-3 at h = 0.02 (the radiation floor); ρ∞ = 0 gives 9.99e-4,
  // 5.47e-4 at h = 0.04, 0.02 (order 0.87; docs/verification.md).
  // Asserted: with ρ∞ = 0 the order is 0.87 ± 0.25, and at h = 0.02 m the
  // damped run is at least 1.5× closer (measured 2.0×).
  const double damped[2] = {v_away(0.04, 0.0, 0.0), v_away(0.02, 0.0, 0.0)};
  const double undamped_fine = v_away(0.02, 1.0, 0.0);
  EXPECT_NEAR(std::log2(damped[0] / damped[1]), 0.87, 0.25);
  EXPECT_GT(undamped_fine / damped[1], 1.5);
}
