// tbeam/analytic/coefficients.hpp — moving-frame ODE coefficients.
//
// With y1 = Φ(x1) e^{iωt}, α1 = Ψ(x1) e^{iωt}, eqs (5)–(6) of the paper become
//   Φ'' + f Φ' + c Φ − d Ψ' = −F0 δ(x1) / S,        S = k'AG − N − m v²
//   Ψ'' + g Ψ' + h Ψ + e Φ' = −M0 δ(x1) / B,        B = EI − v² J
// with (eq 9)
//   c = (mω² − i c_d ω − k_s)/S,  d = k'AG/S,  e = k'AG/B,
//   f = (c_d + 2imω) v / S,       g = 2iJωv / B, h = (Jω² − k'AG)/B,
// and b = c h. Both Φ and Ψ satisfy the quartic ODE (8) whose characteristic
// polynomial is (eq 13)
//   D(p) = p⁴ + A1 p³ + a p² + A2 p + b = (p² + f p + c)(p² + g p + h) + d e p².
// h = b/c is computed directly, never as b divided by c (docs/theory.md trap 4: c = 0 at
// v = 0, ω = √(k_s/m)).
#pragma once

#include <array>
#include <complex>

#include "tbeam/core/model.hpp"

namespace tbeam::analytic {

using cplx = std::complex<double>;

struct Coefficients {
  double S = 0.0;  ///< k'AG − N − m v²  (> 0 below the shear-wave speed)
  double B = 0.0;  ///< EI − v² J       (> 0 below the bar speed)
  double kAG = 0.0, EI = 0.0, N = 0.0;
  double v = 0.0, omega = 0.0, m = 0.0, J = 0.0;
  cplx c, d, e, f, g, h, b;
  cplx A1, a, A2;  ///< eq (9): A1 = f + g, a = c + h + de + fg, A2 = c g + h f
  /// Absolute round-off of c and h: both are differences (mω² − k_s, Jω² − k'AG)
  /// that cancel near √(k_s/m) and √(k'AG/J).
  double c_roundoff = 0.0, h_roundoff = 0.0;

  /// D(p) of eq (13).
  cplx characteristic(cplx p) const;
  /// dD/dp.
  cplx characteristic_derivative(cplx p) const;
  /// ∂D/∂c_d at fixed p: (p v − iω)/S · (p² + g p + h). Used for limiting absorption.
  cplx characteristic_damping_derivative(cplx p) const;
  /// First-order estimate of the round-off in evaluating D(p), including the
  /// cancellation in c and h. |D(p)| below a small multiple of it is zero to
  /// working precision.
  double characteristic_roundoff(cplx p) const;
  /// Q(p) = p² + g p + h.
  cplx Q(cplx p) const { return (p + g) * p + h; }
  /// g_j of eq (12), second form: D_j = g_j C_j, g_j = −e p / (p² + g p + h).
  cplx rotation_ratio(cplx p) const { return -e * p / Q(p); }
};

/// Eq (9). Throws InputError when v is at/above the shear-wave or bar speed (trap 5).
Coefficients coefficients(const Model& model, double v, double omega);

}  // namespace tbeam::analytic
