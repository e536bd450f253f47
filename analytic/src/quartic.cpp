#include "tbeam/analytic/quartic.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace tbeam::analytic {
namespace {

using cplx = std::complex<double>;

/// Largest-modulus root of the monic cubic t³ + a2 t² + a1 t + a0 (Cardano, then Newton).
cplx cubic_largest_root(cplx a2, cplx a1, cplx a0) {
  const cplx p = a1 - a2 * a2 / 3.0;
  const cplx q = (2.0 * a2 * a2 * a2 - 9.0 * a2 * a1) / 27.0 + a0;
  const cplx disc = std::sqrt(q * q / 4.0 + p * p * p / 27.0);
  cplx u3 = -q / 2.0 + disc;
  const cplx u3b = -q / 2.0 - disc;
  if (std::abs(u3b) > std::abs(u3)) u3 = u3b;
  cplx best = -a2 / 3.0;
  if (std::abs(u3) > 0.0) {
    const cplx u = std::polar(std::cbrt(std::abs(u3)), std::arg(u3) / 3.0);  // principal cube root
    const cplx w(-0.5, std::sqrt(3.0) / 2.0);
    double best_abs = -1.0;
    cplx uk = u;
    for (int k = 0; k < 3; ++k, uk *= w) {
      const cplx t = uk - p / (3.0 * uk) - a2 / 3.0;
      if (std::norm(t) > best_abs) {
        best_abs = std::norm(t);
        best = t;
      }
    }
  }
  for (int it = 0; it < 4; ++it) {
    const cplx f = ((best + a2) * best + a1) * best + a0;
    const cplx df = (3.0 * best + 2.0 * a2) * best + a1;
    if (df == cplx(0.0)) break;
    const cplx step = f / df;
    best -= step;
    if (std::norm(step) <= 1e-32 * std::norm(best)) break;
  }
  return best;
}

/// Both roots of y² + B y + C = 0 without cancellation.
void quadratic(cplx B, cplx C, cplx& y1, cplx& y2) {
  const cplx s = std::sqrt(B * B - 4.0 * C);
  cplx qq = -0.5 * (B + ((std::real(std::conj(B) * s) >= 0.0) ? s : -s));
  if (std::abs(qq) == 0.0) {
    y1 = y2 = 0.0;
    return;
  }
  y1 = qq;
  y2 = C / qq;
}

cplx eval(const std::array<cplx, 4>& c, cplx p) {
  return (((p + c[3]) * p + c[2]) * p + c[1]) * p + c[0];
}
cplx deriv(const std::array<cplx, 4>& c, cplx p) {
  return ((4.0 * p + 3.0 * c[3]) * p + 2.0 * c[2]) * p + c[1];
}

void polish(const std::array<cplx, 4>& c, std::array<cplx, 4>& r) {
  for (auto& x : r) {
    for (int it = 0; it < 8; ++it) {
      const cplx d = deriv(c, x);
      if (d == cplx(0.0)) break;
      const cplx step = eval(c, x) * std::conj(d) / std::norm(d);  // no __divdc3 on the hot path
      if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) break;
      x -= step;
      // |step| ≤ 4e-16 max(1, |x|), in squared norms (std::abs is hypot: slow)
      if (std::norm(step) <= 1.6e-31 * std::max(1.0, std::norm(x))) break;
    }
  }
}

/// Relative mismatch of e1..e4 (scaled problem: coefficients are O(1)).
double vieta(const std::array<cplx, 4>& c, const std::array<cplx, 4>& r) {
  const cplx e1 = r[0] + r[1] + r[2] + r[3];
  const cplx e2 = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
  const cplx e3 = r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3];
  const cplx e4 = r[0] * r[1] * r[2] * r[3];
  const double m = 1.0 + std::max({std::abs(r[0]), std::abs(r[1]), std::abs(r[2]), std::abs(r[3])});
  return std::max({std::abs(e1 + c[3]) / m, std::abs(e2 - c[2]) / (m * m),
                   std::abs(e3 + c[1]) / (m * m * m), std::abs(e4 - c[0]) / (m * m * m * m)});
}

std::array<cplx, 4> ferrari(const std::array<cplx, 4>& c) {
  const cplx a = c[3], b = c[2], cc = c[1], d = c[0];
  // depressed quartic y⁴ + P y² + Q y + R, p = y − a/4
  const cplx P = b - 3.0 * a * a / 8.0;
  const cplx Q = cc - a * b / 2.0 + a * a * a / 8.0;
  const cplx R = d - a * cc / 4.0 + a * a * b / 16.0 - 3.0 * a * a * a * a / 256.0;
  std::array<cplx, 4> y;
  const cplx mres = cubic_largest_root(P, P * P / 4.0 - R, -Q * Q / 8.0);
  if (std::abs(mres) < 1e-300) {
    // Q = 0 and P²/4 = R: (y² + P/2)² = 0
    const cplx s = std::sqrt(-P / 2.0);
    y = {s, s, -s, -s};
  } else {
    const cplx s = std::sqrt(2.0 * mres);
    const cplx t = Q / (2.0 * s);
    quadratic(-s, P / 2.0 + mres + t, y[0], y[1]);
    quadratic(s, P / 2.0 + mres - t, y[2], y[3]);
  }
  for (auto& yi : y) yi -= a / 4.0;
  return y;
}

std::array<cplx, 4> companion(const std::array<cplx, 4>& c) {
  Eigen::Matrix4cd M = Eigen::Matrix4cd::Zero();
  for (int i = 0; i < 3; ++i) M(i + 1, i) = 1.0;
  for (int i = 0; i < 4; ++i) M(i, 3) = -c[static_cast<std::size_t>(i)];
  Eigen::ComplexEigenSolver<Eigen::Matrix4cd> es(M, false);
  std::array<cplx, 4> r;
  for (int i = 0; i < 4; ++i) r[static_cast<std::size_t>(i)] = es.eigenvalues()(i);
  return r;
}

}  // namespace

QuarticRoots solve_quartic(cplx c3, cplx c2, cplx c1, cplx c0) {
  // Scale p = s q so that the root moduli are O(1).
  const double s = std::max({std::abs(c3), std::sqrt(std::abs(c2)), std::cbrt(std::abs(c1)),
                             std::sqrt(std::sqrt(std::abs(c0))), 1e-300});
  const std::array<cplx, 4> cs = {c0 / (s * s * s * s), c1 / (s * s * s), c2 / (s * s), c3 / s};
  QuarticRoots out;
  std::array<cplx, 4> r = ferrari(cs);
  polish(cs, r);
  out.vieta_residual = vieta(cs, r);
  constexpr double kVietaTolerance = 1e-11;  // ~ 1e5 ulp on O(1) scaled coefficients
  if (!(out.vieta_residual <= kVietaTolerance)) {
    std::array<cplx, 4> r2 = companion(cs);
    polish(cs, r2);
    const double v2 = vieta(cs, r2);
    if (v2 < out.vieta_residual || !std::isfinite(out.vieta_residual)) {
      r = r2;
      out.vieta_residual = v2;
      out.used_companion = true;
    }
  }
  for (std::size_t i = 0; i < 4; ++i) out.roots[i] = r[i] * s;
  return out;
}

}  // namespace tbeam::analytic
