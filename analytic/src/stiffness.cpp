#include "tbeam/analytic/stiffness.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::analytic {
namespace {

struct AlphaBeta {
  double alpha, beta;
};

AlphaBeta coefficients_of(const Coefficients& k, Formulation f) {
  if (f == Formulation::paper) return {k.kAG - k.N, k.EI};  // eq (16) as printed
  return {k.S, k.B};  // from integrating eqs (5)-(6) across the load (trap 1)
}

// The half-beam matrix of a root pair in the symmetric form (see header).
Matrix2c pair_matrix(const Coefficients& k, cplx pa, cplx pb, Formulation f) {
  const auto [alpha, beta] = coefficients_of(k, f);
  const cplx s = pa + pb;
  const cplx P = pa * pb;
  const cplx den = k.h - P;
  // h − P = 0 means g_a = g_b with p_a ≠ p_b: the two waves of the half-beam
  // have the same rotation/deflection ratio, P⁺ of eq (14) is singular and no
  // finite K⁺ exists.
  if (!(std::abs(den) > 1e-13 * (std::abs(k.h) + std::abs(P))))
    throw NumericalError(
        fmt::format("v = {} m/s, omega = {} rad/s: the matrix P of eq (14) is singular (g_a = g_b "
                    "for roots {}{:+}i "
                    "and {}{:+}i); the half-beam stiffness is undefined",
                    k.v, k.omega, pa.real(), pa.imag(), pb.real(), pb.imag()));
  Matrix2c K;
  K(0, 0) = alpha * P * (s + k.g) / den;
  K(0, 1) = k.kAG + alpha * k.Q(pa) * k.Q(pb) / (k.e * den);
  K(1, 0) = -beta * k.e * P / den;
  K(1, 1) = -beta * (k.g * P + k.h * s) / den;
  return K;
}

}  // namespace

Matrix2c stiffness_front(const Coefficients& coef, cplx p2, cplx p4, Formulation f) {
  return pair_matrix(coef, p2, p4, f);  // eq (21)
}

Matrix2c stiffness_rear(const Coefficients& coef, cplx p1, cplx p3, Formulation f) {
  return -pair_matrix(coef, p1, p3, f);  // eq (22) = −(21) with 2→1, 4→3 (trap 3)
}

Stiffness stiffness(const WaveNumbers& w, Formulation f) {
  Stiffness s;
  s.plus = stiffness_front(w.coef, w.p2, w.p4, f);
  s.minus = stiffness_rear(w.coef, w.p1, w.p3, f);
  s.total = s.plus + s.minus;  // eq (23)
  s.det = s.total.determinant();
  return s;
}

Stiffness stiffness(const Model& model, double v, double omega, Formulation f) {
  return stiffness(wave_numbers(model, v, omega), f);
}

Matrix2c paper_eq21_verbatim(const Coefficients& k, cplx p2, cplx p4) {
  const cplx g2 = k.rotation_ratio(p2), g4 = k.rotation_ratio(p4);  // eq (12)
  const double kN = k.kAG - k.N;
  Matrix2c K;
  K(0, 0) = kN * (p4 * g2 - p2 * g4) / (g4 - g2);
  K(0, 1) = (kN * (p2 - p4) - k.kAG * (g2 - g4)) / (g4 - g2);
  K(1, 0) = -k.EI * g2 * g4 * (p2 - p4) / (g4 - g2);
  K(1, 1) = -k.EI * (p4 * g4 - p2 * g2) / (g4 - g2);
  return K;
}

Matrix2c paper_eq22_verbatim(const Coefficients& k, cplx p1, cplx p3) {
  const cplx g1 = k.rotation_ratio(p1), g3 = k.rotation_ratio(p3);  // eq (12)
  const double kN = k.kAG - k.N;
  Matrix2c K;
  K(0, 0) = kN * (p3 * g1 - p1 * g3) / (g1 - g3);
  K(0, 1) = (kN * (p1 - p3) - k.kAG * (g1 - g3)) / (g1 - g3);
  K(1, 0) = -k.EI * g1 * g3 * (p1 - p3) / (g1 - g3);
  K(1, 1) = -k.EI * (p3 * g3 - p1 * g1) / (g1 - g3);
  return K;
}

}  // namespace tbeam::analytic
