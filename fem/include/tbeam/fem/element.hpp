// tbeam/fem/element.hpp — the 2-node locking-free Timoshenko beam element.
//
// Solves, weakly, on one element of length h (fixed frame, eqs 1–2 of the paper):
//   m ẅ + c_d ẇ + k_s w − [k'AG (w' − θ)]' + N w'' = q
//   J θ̈ − [EI θ']' − k'AG (w' − θ)               = μ
// DOFs (w1, θ1, w2, θ2); θ is the rotation α of the paper (shear strain w' − θ).
// Interpolation: Friedman & Kosmatka (1993), "An improved two-node Timoshenko
// beam finite element", Comput. Struct. 47: cubic w and quadratic θ that solve
// the homogeneous static Timoshenko equations exactly, with φ = 12 EI/(k'AG h²).
// The element stiffness is therefore exact for static end loads and free of
// shear locking (φ → 0 recovers the Euler–Bernoulli element). Mass (m and J),
// foundation (k_s, c_d) and geometric (N, compression > 0) matrices are the
// consistent ones, integrated exactly by 4-point Gauss (integrands ≤ degree 6).
#pragma once

#include <Eigen/Core>

#include "tbeam/core/model.hpp"

namespace tbeam::fem {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

class TimoshenkoElement {
 public:
  TimoshenkoElement(const Model& model, double h);

  double length() const { return h_; }
  double phi() const { return phi_; }

  /// Deflection shape functions N_w(ξ), ξ = (x − x_left)/h ∈ [0, 1]: w = N_w · u_e.
  Vector4 deflection(double xi) const;
  /// dN_w/dx.
  Vector4 deflection_slope(double xi) const;
  /// Rotation shape functions N_θ(ξ): θ = N_θ · u_e.
  Vector4 rotation(double xi) const;
  /// dN_θ/dx.
  Vector4 rotation_slope(double xi) const;
  /// Shear strain w' − θ at the midpoint, N_w'(½) − N_θ(½) (constant over the
  /// element for FK interpolation; superconvergent at the midpoint).
  const Vector4& midpoint_shear() const { return midpoint_shear_; }

  Matrix4 stiffness() const { return K_; }  ///< bending + shear, ∫ EI θ'θ' + k'AG γγ
  Matrix4 mass() const { return M_; }       ///< ∫ m N_wᵀN_w + J N_θᵀN_θ
  Matrix4 winkler() const { return W_; }    ///< ∫ N_wᵀ N_w (times k_s or c_d)
  Matrix4 rotary() const { return R_; }     ///< ∫ N_θᵀ N_θ
  Matrix4 geometric() const { return G_; }  ///< ∫ N_w'ᵀ N_w' (times −N)
  /// Friedman–Kosmatka's closed-form stiffness (for tests of the quadrature).
  Matrix4 closed_form_stiffness() const;

 private:
  Model model_;
  double h_, phi_;
  Matrix4 K_, M_, W_, R_, G_;
  Vector4 midpoint_shear_;
};

}  // namespace tbeam::fem
