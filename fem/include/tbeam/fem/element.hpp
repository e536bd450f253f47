// tbeam/fem/element.hpp — the Timoshenko beam elements: the 2-node locking-free
// element (order 1) and the 3- and 4-node Lagrange elements (orders 2 and 3).
//
// Solves, weakly, on one element of length h (fixed frame, eqs 1–2 of the paper):
//   m ẅ + c_d ẇ + k_s w − [k'AG (w' − θ)]' + N w'' = q
//   J θ̈ − [EI θ']' − k'AG (w' − θ)               = μ
// DOFs (w_0, θ_0, w_1, θ_1, …) node by node from the left; θ is the rotation α
// of the paper (shear strain w' − θ).
//
// Order 1: Friedman & Kosmatka (1993), "An improved two-node Timoshenko beam
// finite element", Comput. Struct. 47: cubic w and quadratic θ that solve the
// homogeneous static Timoshenko equations exactly, with φ = 12 EI/(k'AG h²).
// The element stiffness is therefore exact for static end loads and free of
// shear locking (φ → 0 recovers the Euler–Bernoulli element). For h ≪ the
// shear length √(EI/k'AG) (φ ≫ 1) it is in effect a linear element: its
// wavenumber error falls as (kh)².
//
// Order p = 2, 3: w and θ both Lagrange polynomials of degree p on p + 1
// equally spaced nodes. Bending, mass, foundation and geometric matrices are
// integrated exactly (p + 1 Gauss points); the shear term with p points, which
// replaces γ = w' − θ by its L2 projection onto degree p − 1 on the element (a
// mixed method with a discontinuous shear strain: no locking as k'AG → ∞, no
// spurious modes). Eigenvalue and wavenumber errors fall as (kh)^2p.
//
// Mass (m and J), foundation (k_s, c_d) and geometric (N, compression > 0)
// matrices are the consistent ones.
#pragma once

#include <Eigen/Core>

#include "tbeam/core/model.hpp"

namespace tbeam::fem {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;
/// An element vector / matrix: 2 (order + 1) entries, at most 8 (no heap).
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;

/// The highest element order (fem.element_order).
constexpr int kMaxElementOrder = 3;

class TimoshenkoElement {
 public:
  /// order 1: Friedman–Kosmatka; 2, 3: Lagrange (see the file header).
  TimoshenkoElement(const Model& model, double h, int order = 1);

  double length() const { return h_; }
  double phi() const { return phi_; }
  int order() const { return order_; }
  int dofs() const { return 2 * (order_ + 1); }

  /// Deflection shape functions N_w(ξ), ξ = (x − x_left)/h ∈ [0, 1]: w = N_w · u_e.
  ElementVector deflection(double xi) const;
  /// dN_w/dx.
  ElementVector deflection_slope(double xi) const;
  /// Rotation shape functions N_θ(ξ): θ = N_θ · u_e.
  ElementVector rotation(double xi) const;
  /// dN_θ/dx.
  ElementVector rotation_slope(double xi) const;
  /// The shear strain the element's stiffness sees, γ_h(ξ) · u_e: order 1 its
  /// constant N_w' − N_θ (superconvergent at the midpoint); orders 2, 3 the L2
  /// projection of w' − θ onto degree p − 1 (interpolation through its p
  /// Gauss points, where it is superconvergent).
  ElementVector shear(double xi) const;
  /// Order 1: the shear strain at the midpoint, N_w'(½) − N_θ(½).
  const ElementVector& midpoint_shear() const { return midpoint_shear_; }
  /// Orders 2, 3: w, θ, θ', w' and γ_h at ξ from the element's DOFs u_e, the
  /// basis evaluated once (what the field recovery calls at every sample).
  void interpolate(double xi, const double* ue, double out[5]) const;

  ElementMatrix stiffness() const { return K_; }  ///< bending + shear, ∫ EI θ'θ' + k'AG γγ
  ElementMatrix mass() const { return M_; }       ///< ∫ m N_wᵀN_w + J N_θᵀN_θ
  ElementMatrix winkler() const { return W_; }    ///< ∫ N_wᵀ N_w (times k_s or c_d)
  ElementMatrix rotary() const { return R_; }     ///< ∫ N_θᵀ N_θ
  ElementMatrix geometric() const { return G_; }  ///< ∫ N_w'ᵀ N_w' (times −N)
  /// Friedman–Kosmatka's closed-form stiffness (order 1, for tests of the quadrature).
  Matrix4 closed_form_stiffness() const;

 private:
  /// Lagrange basis of degree order_ on equally spaced nodes, at ξ (values or d/dξ).
  void lagrange(double xi, double* value, double* slope) const;
  /// Orders ≥ 2: the basis (or its d/dx) on the w (offset 0) or θ (1) DOFs.
  ElementVector lagrange_dofs(double xi, bool slope, int offset) const;
  Model model_;
  double h_, phi_;
  int order_;
  ElementMatrix K_, M_, W_, R_, G_;
  ElementVector midpoint_shear_;
  double shear_points_[kMaxElementOrder] = {};  ///< order ≥ 2: ξ of the shear's Gauss points
  ElementVector shear_at_[kMaxElementOrder];    ///< γ rows there
};

}  // namespace tbeam::fem
