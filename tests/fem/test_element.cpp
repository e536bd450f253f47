// Element: exact static stiffness, no shear locking, rigid-body modes.
#include <gtest/gtest.h>

#include "small_beam.hpp"
#include "tbeam/fem/element.hpp"

using namespace tbeam;
using namespace tbeam::fem;

TEST(Element, QuadratureReproducesFriedmanKosmatkaClosedForm) {
  for (double h : {0.01, 0.1, 1.0, 10.0}) {
    const TimoshenkoElement e(test::rail_beam(), h);
    const Matrix4 d = e.stiffness() - e.closed_form_stiffness();
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-12 * e.closed_form_stiffness().cwiseAbs().maxCoeff())
        << h;
  }
}

TEST(Element, ShapeFunctionsInterpolateNodalValues) {
  const TimoshenkoElement e(test::rail_beam(), 0.3);
  EXPECT_LT((e.deflection(0.0) - Vector4(1, 0, 0, 0)).norm(), 1e-15);
  EXPECT_LT((e.deflection(1.0) - Vector4(0, 0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((e.rotation(0.0) - Vector4(0, 1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((e.rotation(1.0) - Vector4(0, 0, 0, 1)).norm(), 1e-15);
}

TEST(Element, RigidBodyModesCarryNoStrainEnergy) {
  // Patch test: translation (w = 1, θ = 0) and rotation (w = x, θ = 1).
  const double h = 0.4;
  const TimoshenkoElement e(test::rail_beam(), h);
  const double scale = e.stiffness().cwiseAbs().maxCoeff();
  EXPECT_LT((e.stiffness() * Vector4(1, 0, 1, 0)).norm(), 1e-12 * scale);
  EXPECT_LT((e.stiffness() * Vector4(0, 1, h, 1)).norm(), 1e-12 * scale);
}

TEST(Element, CantileverTipIsExactForAnyMeshAndSlenderness) {
  // Closed form, Timoshenko cantilever with tip load P: w = Pℓ³/(3EI) + Pℓ/(k'AG),
  // θ = Pℓ²/(2EI). FK elements are exact (round-off) with one element or many,
  // and stay exact as k'AG → ∞ (no shear locking: the naive linear element
  // would stiffen without bound there).
  for (double shear_factor : {1.0, 1e3, 1e6}) {
    Model m = test::rail_beam();
    m.G *= shear_factor;
    const double ell = 2.0, P = 1e4;
    for (int ne : {1, 3, 10}) {
      const auto beam = test::finite_beam(m, ell, ne);
      const Eigen::MatrixXd K = test::reduce(beam.K(), {0, 1});  // clamp node 0
      Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
      f(K.rows() - 2) = P;
      const Eigen::VectorXd u = K.ldlt().solve(f);
      const double w = P * ell * ell * ell / (3 * m.EI()) + P * ell / m.kAG();
      const double th = P * ell * ell / (2 * m.EI());
      EXPECT_NEAR(u(K.rows() - 2) / w, 1.0, 1e-10) << "ne=" << ne << " shear x" << shear_factor;
      EXPECT_NEAR(u(K.rows() - 1) / th, 1.0, 1e-10);
    }
  }
}

// The Lagrange elements (orders 2, 3).
class HigherOrderElement : public ::testing::TestWithParam<int> {};

TEST_P(HigherOrderElement, ShapeFunctionsInterpolateNodalValuesAndSumToOne) {
  const int p = GetParam();
  const TimoshenkoElement e(test::rail_beam(), 0.3, p);
  ASSERT_EQ(e.dofs(), 2 * (p + 1));
  for (int j = 0; j <= p; ++j) {
    const ElementVector w = e.deflection(static_cast<double>(j) / p);
    const ElementVector t = e.rotation(static_cast<double>(j) / p);
    for (int i = 0; i < e.dofs(); ++i) {
      EXPECT_NEAR(w(i), i == 2 * j ? 1.0 : 0.0, 1e-14) << "node " << j << " dof " << i;
      EXPECT_NEAR(t(i), i == 2 * j + 1 ? 1.0 : 0.0, 1e-14) << "node " << j << " dof " << i;
    }
  }
  for (double xi : {0.13, 0.5, 0.77}) {
    EXPECT_NEAR(e.deflection(xi).sum(), 1.0, 1e-14);
    EXPECT_NEAR(e.deflection_slope(xi).sum(), 0.0, 1e-12);
  }
}

TEST_P(HigherOrderElement, RigidBodyModesCarryNoStrainEnergy) {
  const int p = GetParam();
  const double h = 0.4;
  const TimoshenkoElement e(test::rail_beam(), h, p);
  ElementVector translation = ElementVector::Zero(e.dofs()), rotation = translation;
  for (int j = 0; j <= p; ++j) {
    translation(2 * j) = 1.0;
    rotation(2 * j) = h * j / p;  // w = x, θ = 1: γ = 0, θ' = 0
    rotation(2 * j + 1) = 1.0;
  }
  const double scale = e.stiffness().cwiseAbs().maxCoeff();
  EXPECT_LT((e.stiffness() * translation).norm(), 1e-12 * scale);
  EXPECT_LT((e.stiffness() * rotation).norm(), 1e-12 * scale);
  // and the shear strain the element sees is zero for both, anywhere
  EXPECT_LT(std::abs(e.shear(0.3).dot(rotation)), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Orders, HigherOrderElement, ::testing::Values(2, 3));

TEST(Element, HigherOrderElementsGiveTheCantileverTipAndDoNotLock) {
  // The exact tip-loaded cantilever has w cubic, θ quadratic and γ = P/k'AG
  // constant. The order-3 element holds it (its shear projection onto degree 2
  // keeps a constant γ); the order-2 element does not (w quadratic), yet its
  // nodal values are exact too (measured, as for the two-node element: the
  // tip to round-off with one element or many). Round-off grows with the
  // shear stiffness, K's condition number following k'AG: bound 1e-12 ×
  // shear factor (measured up to 1.9e-13, 1.6e-10, 1.9e-7 at ×1, ×1e3, ×1e6).
  // A locking element would be stiffer by a factor growing with k'AG: an
  // error of order 1.
  for (double shear_factor : {1.0, 1e3, 1e6}) {
    Model m = test::rail_beam();
    m.G *= shear_factor;
    const double ell = 2.0, P = 1e4;
    const double w = P * ell * ell * ell / (3 * m.EI()) + P * ell / m.kAG();
    const double th = P * ell * ell / (2 * m.EI());
    for (int order : {2, 3})
      for (int ne : {1, 2, 4}) {
        const auto beam = test::finite_beam(m, ell, ne, order);
        const Eigen::MatrixXd K = test::reduce(beam.K(), {0, 1});  // clamp node 0
        Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
        f(K.rows() - 2) = P;
        const Eigen::VectorXd u = K.ldlt().solve(f);
        const double bound = 1e-12 * shear_factor;
        EXPECT_NEAR(u(K.rows() - 2) / w, 1.0, bound)
            << "order " << order << " ne=" << ne << " shear x" << shear_factor;
        EXPECT_NEAR(u(K.rows() - 1) / th, 1.0, bound)
            << "order " << order << " ne=" << ne << " shear x" << shear_factor;
      }
  }
}
