// tbeam/analytic/wave_numbers.hpp — complex wave numbers and their side.
//
// The four roots p_j of D(p) = 0 (eq 13) are split between the two half-beams:
// the rear (x1 ≤ 0) takes the two that decay as x1 → −∞ (p1, p3: Re p > 0), the
// front (x1 ≥ 0) the two that decay as x1 → +∞ (p2, p4: Re p < 0).
//
// Without damping roots can sit exactly on the imaginary axis, where the sign
// rule says nothing (docs/theory.md, trap 2). Such a root is given the side it moves to
// for a vanishing positive damping (limiting absorption):
//   dp/dc_d = −(∂D/∂c_d)/(∂D/∂p),  side = sign Re(dp/dc_d).
// The same rule decides roots whose real part is lost in round-off at tiny
// damping, so the split is continuous as ξ → 0⁺.
#pragma once

#include "tbeam/analytic/coefficients.hpp"

namespace tbeam::analytic {

struct WaveNumbers {
  Coefficients coef;
  cplx p1, p3;                  ///< rear half-beam, x1 ≤ 0
  cplx p2, p4;                  ///< front half-beam, x1 ≥ 0
  double scale = 0.0;           ///< max |p_j|, the wave-number scale [1/m]
  int limiting_absorption = 0;  ///< how many roots were placed by limiting absorption
  bool used_companion = false;  ///< the quartic needed its eigenvalue fallback
  /// |p4 − p2| / scale and |p3 − p1| / scale: near 0 means confluent roots on
  /// one side (trap 7). The stiffness and shape-function formulas used by tbeam
  /// have no 0/0 there; these are reported for diagnostics.
  double front_separation = 0.0, rear_separation = 0.0;
};

/// Roots of eq (13) for (v, ω), polished and assigned to their sides.
/// Throws NumericalError when the split is not two-and-two (an unstable or
/// supersonic configuration) or when a front and a rear root coalesce on the
/// imaginary axis (a critical velocity / resonant frequency: K is singular).
WaveNumbers wave_numbers(const Model& model, double v, double omega);

/// Same, from precomputed coefficients.
WaveNumbers wave_numbers(const Coefficients& coef);

}  // namespace tbeam::analytic
