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
