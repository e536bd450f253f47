// tbeam/analytic/stiffness.hpp — dynamic stiffness matrices K⁺, K⁻, K (eqs 14–23).
//
// Nodal displacements Δ = (Φ(0), Ψ(0)). A half-beam's end forces are
//   front (x1 ≥ 0):  F⁺ = ( k'AG Ψ(0) − α Φ'(0⁺),  −β Ψ'(0⁺) ) = K⁺ Δ
//   rear  (x1 ≤ 0):  F⁻ = (−k'AG Ψ(0) + α Φ'(0⁻),   β Ψ'(0⁻) ) = K⁻ Δ
// and the load is carried by K Δ = (F0, M0), K = K⁺ + K⁻ (eq 23).
//
//   Formulation::paper      α = k'AG − N,        β = EI         (eqs 16–22 as printed)
//   Formulation::corrected  α = k'AG − N − m v², β = EI − v² J
//
// The corrected coefficients are what integrating eqs (5)–(6) across x1 = 0
// gives: −(k'AG − N − m v²)[Φ'] = F0 and −(EI − v²J)[Ψ'] = M0, the convective
// terms m v² Φ'' and J v² Ψ'' of the moving frame included (docs/theory.md, trap 1). With
// α, β printed, a transverse load's response is off by (1 − m v²/(k'AG − N)).
//
// Computation. Eq (21) divides by g4 − g2, which vanishes (0/0) when p2 → p4
// (trap 7). tbeam evaluates the algebraically identical symmetric form: with
// s = pa + pb, P = pa pb, Q(p) = p² + g p + h and using g_j of eq (12),
//   (g_b − g_a)/(p_b − p_a) = −e (h − P) / (Q(pa) Q(pb)),
// so that, for a pair (pa, pb),
//   K11 = α P (s + g)/(h − P)          K12 = k'AG + α Q(pa)Q(pb) / (e (h − P))
//   K21 = −β e P/(h − P)               K22 = −β (g P + h s)/(h − P)
// with K⁺ = K(p2, p4) and K⁻ = −K(p1, p3). Eq (22) is exactly −eq (21) with
// 2 → 1, 4 → 3: a plain relabelling of (21) has the wrong sign (trap 3). The
// verbatim printed eqs (21)–(22) are kept (paper_eq21_verbatim, …) and tests
// prove the two forms equal where both are defined.
#pragma once

#include <Eigen/Core>
#include <string>

#include "tbeam/analytic/wave_numbers.hpp"
#include "tbeam/core/formulation.hpp"

namespace tbeam::analytic {

using Matrix2c = Eigen::Matrix2cd;

/// The formulation and its names (core/formulation.hpp: one name table).
using tbeam::Formulation;
using tbeam::parse_formulation;
using tbeam::to_string;

/// K⁺ of the front half-beam from its two roots (order irrelevant), eq (21).
Matrix2c stiffness_front(const Coefficients& coef, cplx p2, cplx p4, Formulation f);
/// K⁻ of the rear half-beam from its two roots (order irrelevant), eq (22).
Matrix2c stiffness_rear(const Coefficients& coef, cplx p1, cplx p3, Formulation f);

struct Stiffness {
  Matrix2c plus, minus, total;  ///< K⁺, K⁻, K = K⁺ + K⁻ (eq 23)
  cplx det;                     ///< |K|, eq (28)
};

Stiffness stiffness(const WaveNumbers& w, Formulation f);
Stiffness stiffness(const Model& model, double v, double omega, Formulation f);

/// Eqs (21) and (22) literally as printed (paper coefficients, g_j from eq 12).
/// 0/0 at confluent roots; for tests and comparison with the paper only.
Matrix2c paper_eq21_verbatim(const Coefficients& coef, cplx p2, cplx p4);
Matrix2c paper_eq22_verbatim(const Coefficients& coef, cplx p1, cplx p3);

}  // namespace tbeam::analytic
