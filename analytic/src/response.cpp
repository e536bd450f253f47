#include "tbeam/analytic/response.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::analytic {
namespace {

/// e^z − 1 for complex z without cancellation at small |z|.
cplx expm1c(cplx z) {
  const double x = z.real(), y = z.imag();
  const double s = std::sin(0.5 * y);
  return {std::expm1(x) * std::cos(y) - 2.0 * s * s, std::exp(x) * std::sin(y)};
}

/// E(x) = (e^{pb x} − e^{pa x})/(pb − pa), confluence-safe; also returns e^{pa x}, e^{pb x}.
struct Exps {
  cplx ea, eb, E;
};
Exps divided_exp(cplx pa, cplx pb, double x) {
  Exps r;
  r.ea = std::exp(pa * x);
  r.eb = std::exp(pb * x);
  const cplx dp = pb - pa;
  const cplx z = dp * x;
  if (std::abs(z) < 0.5) {
    if (z == cplx(0.0)) {
      r.E = x * r.ea;
    } else {
      r.E = r.ea * expm1c(z) / dp;  // = x e^{pa x} (e^z − 1)/z
    }
  } else {
    r.E = (r.eb - r.ea) / dp;
  }
  return r;
}

// Singular-K threshold: |det K| relative to the product of the largest entries.
// K's entries carry relative errors of ~1e-14 (polished roots, few operations);
// a determinant below 1e-12 of the scale has no significant digit left.
constexpr double kSingularDetTolerance = 1e-12;

}  // namespace

MovingLoadSolution::MovingLoadSolution(const Model& model, const MovingLoad& load, Formulation f)
    : model_(model), load_(load), formulation_(f) {
  validate(model, load);
  waves_ = analytic::wave_numbers(model, load.v, load.omega);
  K_ = analytic::stiffness(waves_, f);
  const double scale = K_.total.cwiseAbs().maxCoeff();
  if (!(std::abs(K_.det) > kSingularDetTolerance * scale * scale))
    throw NumericalError(
        fmt::format("v = {} m/s, omega = {} rad/s: the dynamic stiffness matrix is singular (|det "
                    "K| = {} against "
                    "|K|^2 = {}); this is a critical velocity / resonant frequency (eq 28)",
                    load.v, load.omega, std::abs(K_.det), scale * scale));
  delta_ = K_.total.partialPivLu().solve(Eigen::Vector2cd(load.F0, load.M0));
}

ShapeFunctions MovingLoadSolution::shape_functions(double x1) const {
  const bool front = x1 >= 0.0;
  const cplx pa = front ? waves_.p2 : waves_.p1;
  const cplx pb = front ? waves_.p4 : waves_.p3;
  const Coefficients& k = waves_.coef;
  const cplx Qa = k.Q(pa), Qb = k.Q(pb);
  const cplx ga = -k.e * pa / Qa, gb = -k.e * pb / Qb;  // eq (12)
  const cplx G = -k.e * (k.h - pa * pb) / (Qa * Qb);    // (g_b − g_a)/(p_b − p_a)
  const Exps ex = divided_exp(pa, pb, x1);
  ShapeFunctions s;
  s.phi2 = ex.E / G;  // eq (27), divided-difference form
  s.phi1 = ex.ea - ga * s.phi2;
  s.psi1 = -ga * gb * s.phi2;
  s.psi2 = ex.eb + ga * s.phi2;
  s.dphi2 = pb * s.phi2 + ex.ea / G;
  s.dphi1 = pa * ex.ea - ga * s.dphi2;
  s.dpsi1 = -ga * gb * s.dphi2;
  s.dpsi2 = pb * ex.eb + ga * s.dphi2;
  // E'' = pb² E + (pa + pb) e^{pa x}, so φ2'' = pb² φ2 + (pa + pb) e^{pa x}/G
  const cplx d2phi2 = pb * pb * s.phi2 + (pa + pb) * ex.ea / G;
  s.d2psi1 = -ga * gb * d2phi2;
  s.d2psi2 = pb * pb * ex.eb + ga * d2phi2;
  return s;
}

ResponsePoint MovingLoadSolution::at(double x1) const {
  const ShapeFunctions s = shape_functions(x1);
  const cplx d1 = delta_(0), d2 = delta_(1);
  ResponsePoint r;
  r.x1 = x1;
  r.Phi = s.phi1 * d1 + s.phi2 * d2;  // eq (26)
  r.Psi = s.psi1 * d1 + s.psi2 * d2;
  const cplx dPhi = s.dphi1 * d1 + s.dphi2 * d2;
  const cplx dPsi = s.dpsi1 * d1 + s.dpsi2 * d2;
  const cplx d2Psi = s.d2psi1 * d1 + s.d2psi2 * d2;
  const Model& m = model_;
  const double v = load_.v, w = load_.omega;
  r.M = m.EI() * dPsi;  // M = EI Ψ'
  // eq (16) through eq (6): k'AG(Ψ − Φ') = B Ψ'' + 2iJωv Ψ' + Jω² Ψ (header)
  r.V = (m.EI() - v * v * m.J) * d2Psi + cplx(0.0, 2.0 * m.J * w * v) * dPsi + m.J * w * w * r.Psi +
        m.N * dPhi;
  return r;
}

std::vector<ResponsePoint> MovingLoadSolution::sample(const std::vector<double>& x1) const {
  std::vector<ResponsePoint> out;
  out.reserve(x1.size());
  for (double x : x1) out.push_back(at(x));
  return out;
}

}  // namespace tbeam::analytic
