// The moving domain (fem.domain = "moving"): the beam that follows the load,
// its shifts, its graded rear zone, and its answer against the long fixed beam.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "input_errors.hpp"
#include "rail_runs.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/fem/moving_load.hpp"

using namespace tbeam;
using namespace tbeam::test_fem;

namespace {

using test::expect_input_error;

/// A short beam with 1 m layers, for tests of its matrices and shifts.
fem::BeamLayout short_layout(double length, double x_start) {
  fem::BeamLayout b;
  b.h = 0.1;
  b.length = length;
  b.absorb_length = 1.0;
  b.absorb_strength = 100.0;
  b.x_start = x_start;
  return b;
}

/// ½ u̇ᵀ M u̇ + ½ uᵀ K u.
double energy(const fem::FeBeam& beam, const fem::Vector& u, const fem::Vector& v) {
  return 0.5 * v.dot(beam.M() * v) + 0.5 * u.dot(beam.K() * u);
}

}  // namespace

// The moving domain against the long fixed beam, with the same Newmark steps.
// The shift is an exact re-indexing except at the two ends, so what differs
// is what the ends change (the moving beam's front layer is also shorter,
// 23.5 m against 33.7 m: only waves faster than the load reach it); measured here
// 4.9e-8 (|x1| <= 5 m, all four quantities; docs/fem.md). The bound,
// kDomainTolerance, is 1e-3 of the gate's 1e-2.
TEST(MovingDomain, SameAnswerAsTheLongBeam) {
  constexpr double kDomainTolerance = 1e-5;
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  const auto moving =
      fem::run_moving_load(m, L, on_domain(window5("newmark"), fem::Domain::moving));
  const auto fixed = fem::run_moving_load(m, L, on_domain(window5("newmark"), fem::Domain::fixed));
  EXPECT_EQ(moving.setup.layout.shift_elements, 1);
  EXPECT_EQ(fixed.setup.layout.shift_elements, 0);
  EXPECT_LT(moving.stats.dofs, 0.85 * fixed.stats.dofs);  // the load runs 42 m of 174
  EXPECT_EQ(moving.stats.steps, fixed.stats.steps);
  const double d = largest_difference(moving, fixed);
  RecordProperty("moving_vs_fixed", sci(d));
  EXPECT_LT(d, kDomainTolerance);
}

namespace {

/// The graded layout of the shift tests: 10 m of h = 0.1 m, the first 3 m in
/// elements of 3 h (10 coarse elements, then 70 fine ones), shifted 3 at a time.
fem::BeamLayout graded_layout(int order) {
  fem::BeamLayout b = short_layout(10.0, 5.0);
  b.element_order = order;
  b.coarse_factor = 3;
  b.coarse_length = 3.0;
  b.shift_elements = 3;
  return b;
}

/// A shift by r = 3 elements moves each node's state to the node that now
/// stands where it stood: exactly the values at x + 3 h (the fine nodes the
/// junction passes are dropped), zero beyond the old end. The values are
/// copies; the expected ones are evaluated at node_x(i) + 0.3, which is the
/// source node's position to round-off, hence 1e-12 on values of order 1–100.
void expect_the_shift_takes_the_state_at_the_new_place(const fem::FeBeam& beam) {
  auto w = [](double x) { return 1.0 + x * x; };
  auto theta = [](double x) { return std::sin(x); };
  fem::Vector u(beam.dofs());
  for (int i = 0; i < beam.nodes(); ++i) {
    u(2 * i) = w(beam.node_x(i));
    u(2 * i + 1) = theta(beam.node_x(i));
  }
  beam.shift_state(u.data(), 3);
  for (int i = 0; i < beam.nodes(); ++i) {
    const double x = beam.node_x(i) + 0.3;
    const bool inside = x <= 10.0 + 1e-9;
    EXPECT_NEAR(u(2 * i), inside ? w(x) : 0.0, 1e-12) << "node " << i;
    EXPECT_NEAR(u(2 * i + 1), inside ? theta(x) : 0.0, 1e-12) << "node " << i;
  }
}

}  // namespace

// A graded moving beam (fem.coarse_factor): the rear zone in elements r h.
TEST(MovingDomain, GradedShiftTakesTheStateAtTheNewPlace) {
  const fem::BeamLayout b = graded_layout(1);
  const fem::FeBeam beam(rail(0.1), load(0.0), b);
  ASSERT_EQ(beam.nodes(), 81);
  EXPECT_EQ(fem::layout_nodes(b), 81);
  EXPECT_DOUBLE_EQ(beam.node_x(10), 3.0);
  EXPECT_DOUBLE_EQ(beam.node_x(11), 3.1);
  double xi = 0;
  EXPECT_EQ(beam.element_at(2.95, xi), 9);
  EXPECT_NEAR(xi, 2.95 / 0.3 - 9, 1e-12);
  EXPECT_EQ(beam.element_at(3.05, xi), 10);
  EXPECT_EQ(beam.node_at(3.3), 13);
  EXPECT_EQ(beam.node_at(3.15), -1);
  expect_the_shift_takes_the_state_at_the_new_place(beam);
}

/// max |q_FE − q| / max |q| of M (k = 2) or V (3) on |x1| ≥ exclude.
double away_error(const fem::FemResult& r, const Model& m, const MovingLoad& L, int k,
                  double exclude) {
  const analytic::MovingLoadSolution s(m, L, analytic::Formulation::corrected);
  double num = 0, den = 0;
  for (const auto& p : r.points) {
    if (std::abs(p.x1) < exclude) continue;
    const auto a = s.at(p.x1);
    const std::complex<double> exact = k == 2 ? a.M : a.V, fe = k == 2 ? p.M : p.V;
    num = std::max(num, std::abs(fe - exact));
    den = std::max(den, std::abs(exact));
  }
  return num / den;
}

// The three-node element on the moving load converges at its order, (kh)^4,
// in M and V away from the load (where the solution is smooth): v = 900 m/s,
// omega = 0, xi = 0.3 (its automatic element there), h = 0.2 -> 0.1 m with a
// fixed step fine enough that the time error is below both (2e-6 s). Measured
// (tbeam converge, the gate's own away window): 3.36 -> 4.05 in M, 3.74 ->
// 3.93 in V for h = 0.4 -> 0.2 -> 0.1 m. Here both runs are judged on the same
// points, |x1| >= 0.6 m (3 elements of the coarser h): measured 3.89 in M,
// 4.01 in V. Band [3.3, 4.7]: the order 4 less the pre-asymptotic shortfall
// measured at the coarser pair (3.36), and as much above.
TEST(HigherOrderElementOnTheMovingLoad, MAndVConvergeAtFourthOrderAwayFromTheLoad) {
  const Model m = rail(0.3);
  MovingLoad L = load(0.0);
  L.v = 900;
  double err[2][2];
  const double hs[2] = {0.2, 0.1};
  for (int i = 0; i < 2; ++i) {
    fem::FemOptions o = window5("newmark");
    o.element_order = 2;
    o.h = hs[i];
    o.dt = 2e-6;
    const auto r = fem::run_moving_load(m, L, o);
    for (int k = 0; k < 2; ++k) err[i][k] = away_error(r, m, L, 2 + k, 0.6);
  }
  for (int k = 0; k < 2; ++k) {
    const double observed = std::log2(err[0][k] / err[1][k]);
    RecordProperty(k == 0 ? "order_M" : "order_V", sci(observed));
    EXPECT_GT(observed, 3.3) << (k == 0 ? "M " : "V ") << err[0][k] << " -> " << err[1][k];
    EXPECT_LT(observed, 4.7) << (k == 0 ? "M " : "V ") << err[0][k] << " -> " << err[1][k];
  }
}

// The same with three-node elements: twice the nodes, the mid-nodes on the
// same line (a node every h/2 in the fine zone, every 3h/2 in the coarse one).
TEST(MovingDomain, GradedShiftOfThreeNodeElements) {
  const fem::BeamLayout b = graded_layout(2);
  const fem::FeBeam beam(rail(0.1), load(0.0), b);
  ASSERT_EQ(beam.nodes(), 161);
  EXPECT_EQ(fem::layout_nodes(b), 161);
  EXPECT_EQ(beam.elements(), 80);
  EXPECT_DOUBLE_EQ(beam.node_x(20), 3.0);
  EXPECT_DOUBLE_EQ(beam.node_x(21), 3.05);
  EXPECT_EQ(beam.first_dof(10), 40);
  EXPECT_EQ(beam.node_at(3.15), 23);
  EXPECT_EQ(beam.node_at(2.85), 19);
  EXPECT_EQ(beam.node_at(2.9), -1);  // inside a coarse element, between its nodes
  expect_the_shift_takes_the_state_at_the_new_place(beam);
  // the field interpolates the quadratic w exactly inside an element
  auto w = [](double x) { return 1.0 + x * x; };
  fem::Vector q(beam.dofs());
  for (int i = 0; i < beam.nodes(); ++i) q(2 * i) = w(beam.node_x(i)), q(2 * i + 1) = 0.0;
  EXPECT_NEAR(beam.field(q, 5.123).w, w(5.123), 1e-12);
  EXPECT_NEAR(beam.field(q, 5.123).dw, 2 * 5.123, 1e-10);
}

// The graded beam against the uniform moving beam, same steps: fast enough
// (v = 900 m/s, xi = 0.3) that the rear's waves are several times longer than
// the front's, so the rear zone is coarse. Two things differ. The junction's
// disturbance at each shift reaches the window decayed by kJunctionAttenuation.
// And the start-up's short waves, which the coarse zone cannot carry, are
// reflected at the junction instead of entering the rear layer, and catch up
// with the load: a transient, decayed by the travel like every other one (to
// the plan's 1e-4), but not the same transient. Measured here 6.6e-5 with
// two-node elements and 5.9e-5 with three-node ones (the automatic order at
// this speed), the junction kJunctionMinMargin = 20 m behind the window; with
// two-node elements earlier 2.7e-4 with it 15 m behind (M at x1 = -3 m, Phi
// 2.9e-5) and still 1.3e-4 at 46 m, so what is left is the transient;
// shifting the uniform beam 3 elements at a time instead of 1 changed it by
// 3e-7. The bound, kGradingTolerance, is what grading may cost: a tenth of
// the gate's 1e-2.
TEST(MovingDomain, GradedBeamGivesTheUniformBeamsAnswer) {
  constexpr double kGradingTolerance = 1e-3;
  const Model m = rail(0.3);
  MovingLoad L = load(0.0);
  L.v = 900;
  for (int order : {1, 2}) {  // 2 is the automatic order at this speed
    fem::FemOptions o = window5("newmark");
    o.element_order = order;
    o.stop = fem::StopRule::planned;  // the same travel for both: the same transient's decay
    const auto graded = fem::run_moving_load(m, L, o);
    o.coarse_factor = 1;
    const auto uniform = fem::run_moving_load(m, L, o);
    EXPECT_GE(graded.setup.layout.coarse_factor, 2) << order;
    EXPECT_GT(graded.setup.layout.coarse_length, 0.0) << order;
    EXPECT_EQ(uniform.setup.layout.coarse_length, 0.0) << order;
    EXPECT_LT(graded.stats.dofs, 0.85 * uniform.stats.dofs) << order;
    EXPECT_EQ(graded.stats.steps, uniform.stats.steps) << order;
    const double d = largest_difference(graded, uniform);
    const std::string tag = "_order" + std::to_string(order);
    RecordProperty("graded_vs_uniform" + tag, sci(d));
    RecordProperty("dofs_graded" + tag, std::to_string(graded.stats.dofs));
    RecordProperty("dofs_uniform" + tag, std::to_string(uniform.stats.dofs));
    EXPECT_LT(d, kGradingTolerance) << order;
  }
}

// IDA stops at each shift (200 elements here, two in the run) and restarts
// from the shifted state. Its answer moves by IDA's own time error, not by
// the domain (Newmark's moving and fixed beams agree to 4e-8, above): measured
// here 1.8e-4 against the fixed beam under IDA, and Φ 1.7e-3 against the
// closed form (load point included). The bound is the acceptance bar of this
// file.
TEST(MovingDomain, IdaRestartsAtEachShiftAndStaysRight) {
  const Model m = rail(0.1);
  const MovingLoad L = load(omega_r());
  const auto moving = fem::run_moving_load(m, L, on_domain(window5("ida"), fem::Domain::moving));
  EXPECT_EQ(moving.setup.layout.shift_elements, fem::kIdaShiftElements);
  const double e = phi_error(moving, m, L, analytic::Formulation::corrected);
  RecordProperty("phi_error_moving", sci(e));
  EXPECT_LT(e, kPhiTolerance);
  const auto fixed = fem::run_moving_load(m, L, on_domain(window5("ida"), fem::Domain::fixed));
  const double d = largest_difference(moving, fixed);
  RecordProperty("moving_vs_fixed", sci(d));
  EXPECT_LT(d, kPhiTolerance);
}

// Why the moving beam's front end is held (FeBeam::clamp_last_node): with a
// free end, a shift puts an element between the moving last node and a new
// one at rest, and adds its energy; held, the element added ahead is at rest
// and the shift adds nothing (to round-off). A state that moves only near the
// front end, so that nothing is dropped behind. (The energy ratios show the
// mechanism; what fails without the hold is the decoupling checked last.)
TEST(MovingDomain, ShiftAddsNoEnergyAheadWhenTheFrontEndIsHeld) {
  const Model m = rail(0.1);
  fem::BeamLayout b = short_layout(5.0, 2.0);
  auto shifted_energy_ratio = [&](int shift_elements) {
    b.shift_elements = shift_elements;
    const fem::FeBeam beam(m, load(0.0), b);
    const int n = beam.dofs();
    fem::Vector u = fem::Vector::Zero(n), v = fem::Vector::Zero(n);
    for (int i = n - 8; i < n - 2; ++i) u(i) = v(i) = 1e-3 * (1 + i % 3);  // held: the last node
    if (shift_elements == 0) u(n - 2) = v(n - 2) = 1e-3;  // free: the last node moves too
    const double before = energy(beam, u, v);
    fem::shift_state(u.data(), n, 1);
    fem::shift_state(v.data(), n, 1);
    return energy(beam, u, v) / before;
  };
  EXPECT_NEAR(shifted_energy_ratio(1), 1.0, 1e-12);  // held front end: round-off
  EXPECT_GT(shifted_energy_ratio(0), 1.01);          // free end: the shift adds energy
  // Held means decoupled: the last node's rows are the identity's in M and K
  // and zero in C, and no other row sees it, so a node at rest stays at rest.
  b.shift_elements = 1;
  const fem::FeBeam beam(m, load(0.0), b);
  const int n = beam.dofs();
  fem::Vector u = fem::Vector::LinSpaced(n, 1.0, 2.0);
  const fem::Vector Mu = beam.M() * u, Ku = beam.K() * u, Cu = beam.C() * u;
  for (int i = n - 2; i < n; ++i) {
    EXPECT_EQ(Mu(i), u(i));
    EXPECT_EQ(Ku(i), u(i));
    EXPECT_EQ(Cu(i), 0.0);
  }
  fem::Vector e = fem::Vector::Zero(n);
  e.tail(2).setOnes();
  EXPECT_EQ((beam.K() * e).head(n - 2).norm(), 0.0);
  EXPECT_EQ((beam.M() * e).head(n - 2).norm(), 0.0);
}

TEST(MovingDomain, RefusedWhereItCannotApplyAndAutoFallsBack) {
  const Model m = rail(0.1);
  auto o = on_domain(window5("newmark"), fem::Domain::moving);
  MovingLoad still = load(0.0);
  still.v = 0.0;
  expect_input_error([&] { fem::plan(m, still, o); }, "fem.domain");
  o.history_x = {10.0};
  expect_input_error([&] { fem::plan(m, load(0.0), o); }, "fem.domain");
  o.history_x.clear();
  o.length = 500.0;
  expect_input_error([&] { fem::plan(m, load(0.0), o); }, "fem.length");
  auto a = window5("newmark");  // auto: fixed for fixed-point histories, moving otherwise
  EXPECT_EQ(fem::plan(m, load(0.0), a).layout.shift_elements, 1);
  a.history_x = {10.0};
  EXPECT_EQ(fem::plan(m, load(0.0), a).layout.shift_elements, 0);
}

// fem.defect_input: the FE run of the case with one input wrong is the run of
// that case, whole: its plan, its load and its moving frame (FeCase).
