// tbeam/analytic/response.hpp — shape functions (eq 27) and the moving-frame
// steady-state response to F0 e^{iωt} δ(x − vt) and M0 e^{iωt} δ(x − vt).
//
//   K Δ = (F0, M0)                                   (eq 23 with the load vector)
//   Φ(x1) = φ1 Δ1 + φ2 Δ2,  Ψ(x1) = ψ1 Δ1 + ψ2 Δ2     (eq 26)
//   M = EI Ψ',  V = k'AG (Ψ − Φ') + N Φ'              (eq 16)
// V is evaluated through the rotation equation (eq 6 in the moving frame,
// each homogeneous term e^{p x1} obeys k'AG(ψ − pφ) = (B p² + 2iJωv p + Jω²)ψ):
//   V = B Ψ'' + 2iJωv Ψ' + Jω² Ψ + N Φ',   B = EI − v² J,
// algebraically eq (16) but free of its cancellation: k'AG(Ψ − Φ') is a small
// difference of large terms when k' is large (the Euler–Bernoulli limit).
//
// The shape functions of a side with roots (pa, pb) are written with the
// divided difference E(x) = (e^{pb x} − e^{pa x})/(pb − pa) and
// G = (g_b − g_a)/(p_b − p_a) = −e (h − pa pb)/(Q(pa) Q(pb)):
//   φ2 = E/G,  φ1 = e^{pa x} − g_a φ2,  ψ1 = −g_a g_b φ2,  ψ2 = e^{pb x} + g_a φ2,
// algebraically eq (27), with no 0/0 at confluent roots (trap 7): E is taken as
// x e^{pa x} (e^z − 1)/z, z = (pb − pa) x, through a cancellation-free expm1.
// At x1 = 0 the front-side limit 0⁺ is returned (Φ' and Ψ' jump under the load).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tbeam/analytic/stiffness.hpp"

namespace tbeam::analytic {

struct ShapeFunctions {
  cplx phi1, phi2, psi1, psi2;      ///< eq (27)
  cplx dphi1, dphi2, dpsi1, dpsi2;  ///< their x1-derivatives
  cplx d2psi1, d2psi2;              ///< second x1-derivatives of ψ1, ψ2
};

struct ResponsePoint {
  double x1 = 0.0;
  cplx Phi, Psi, M, V;
};

/// The closed-form solution for one model and one moving load.
class MovingLoadSolution {
 public:
  MovingLoadSolution(const Model& model, const MovingLoad& load, Formulation formulation);

  const WaveNumbers& wave_numbers() const { return waves_; }
  const Stiffness& stiffness() const { return K_; }
  /// Δ = K⁻¹ (F0, M0). Throws NumericalError if K is singular (eq 28).
  const Eigen::Vector2cd& nodal_displacements() const { return delta_; }
  Formulation formulation() const { return formulation_; }

  ShapeFunctions shape_functions(double x1) const;
  ResponsePoint at(double x1) const;
  std::vector<ResponsePoint> sample(const std::vector<double>& x1) const;

 private:
  Model model_;
  MovingLoad load_;
  Formulation formulation_;
  WaveNumbers waves_;
  Stiffness K_;
  Eigen::Vector2cd delta_;
};

}  // namespace tbeam::analytic
