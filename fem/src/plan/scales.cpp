#include "scales.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem {

using cplx = std::complex<double>;

std::vector<cplx> pde_wave_numbers(const Model& md, const MovingLoad& L) {
  // Symbol of eqs (5)–(6) for e^{p x1 + iωt}:
  //   A11 = −S p² − (c_d + 2imω) v p + k_s + iωc_d − mω²,  A12 = k'AG p
  //   A21 = −k'AG p,  A22 = −B p² − 2iJωv p + k'AG − Jω²;  det = A11 A22 + (k'AG)² p²
  const double v = L.v, w = L.omega;
  const double S = md.kAG() - md.N - md.m * v * v, B = md.EI() - v * v * md.J;
  const cplx a2 = -S, a1 = -cplx(md.cd, 2 * md.m * w) * v,
             a0 = cplx(md.ks - md.m * w * w, w * md.cd);
  const cplx b2 = -B, b1 = cplx(0, -2 * md.J * w * v), b0 = md.kAG() - md.J * w * w;
  // (a2 p² + a1 p + a0)(b2 p² + b1 p + b0) + kAG² p²
  cplx c[5] = {a0 * b0, a0 * b1 + a1 * b0, a0 * b2 + a1 * b1 + a2 * b0 + md.kAG() * md.kAG(),
               a1 * b2 + a2 * b1, a2 * b2};
  Eigen::Matrix4cd comp = Eigen::Matrix4cd::Zero();
  for (int i = 0; i < 3; ++i) comp(i + 1, i) = 1.0;
  for (int i = 0; i < 4; ++i) comp(i, 3) = -c[i] / c[4];
  Eigen::ComplexEigenSolver<Eigen::Matrix4cd> es(comp, false);
  std::vector<cplx> out;
  for (int i = 0; i < 4; ++i) out.push_back(es.eigenvalues()(i));
  return out;
}

namespace planning {

// Near the shear-wave speed the moving-frame equation's w'' coefficient
// S = k'AG − N − m v² = (k'AG − N)(1 − β²) vanishes and the element's error at
// a given count per wave grows; the count grows as 1/(1 − β²) above the anchor
// to hold the error near its value there (docs/fem.md, "Element order and size").
double speed_factor(double beta) {
  const double b2 = std::min(beta * beta, 1.0 - 1e-6);
  const double factor = (1.0 - kSpeedAnchor * kSpeedAnchor) / (1.0 - b2);
  return std::clamp(factor, 1.0, kMaxSpeedFactor);
}

Scales wave_scales(const Model& md, const MovingLoad& L) {
  Scales c;
  c.beta = md.shear_wave_speed() > 0 ? std::abs(L.v) / md.shear_wave_speed() : 0.0;
  c.speed_factor = speed_factor(c.beta);
  for (cplx q : pde_wave_numbers(md, L)) {
    c.pmax = std::max(c.pmax, std::abs(q));
    const bool wave = std::abs(q.imag()) > 1e-12 * std::abs(q);
    if (wave) c.kmin = std::min(c.kmin, std::abs(q.imag()));
    if (q.real() < 0) {
      c.decay_front = std::min(c.decay_front, -q.real());
      if (wave) c.kmin_front = std::min(c.kmin_front, std::abs(q.imag()));
    } else {
      c.decay_rear = std::min(c.decay_rear, q.real());
      c.pmax_rear = std::max(c.pmax_rear, std::abs(q));
    }
  }
  return c;
}

// The lower branch of
//   (S k² + k_s − m ω²)(EI k² + k'AG − J ω²) = (k'AG k)²,  S = k'AG − N,
// its group velocity rising from 0 (k → 0) towards the shear-wave speed; a
// log-spaced scan of k from 1e-3 1/m in steps of 1 %. The upper, rotational
// branch starts at √(k'AG/J), far above the load and the ramp on a rail; its
// waves are not counted.
double outrunning_wavenumber(const Model& md, double v) {
  const double S = md.kAG() - md.N, G = md.kAG(), EI = md.EI();
  auto omega = [&](double k) {
    const double a = md.m * md.J, b = -(md.m * (EI * k * k + G) + md.J * (S * k * k + md.ks));
    const double c0 = (S * k * k + md.ks) * (EI * k * k + G) - G * G * k * k;
    const double d = std::sqrt(std::max(b * b - 4 * a * c0, 0.0));
    return std::sqrt(std::max((-b - d) / (2 * a), 0.0));  // the lower root in ω²
  };
  for (double k = 1e-3; k < 1e4; k *= 1.01) {
    const double dk = 1e-4 * k;
    if ((omega(k + dk) - omega(k - dk)) / (2 * dk) >= v) return k / 1.01;
  }
  return 1e4;
}

double deflection_scale(const Model& md, const MovingLoad& L) {
  const double beta = std::pow(md.ks / (4 * md.EI()), 0.25);
  const double from_force = std::abs(L.F0) * beta / (2 * md.ks);
  const double from_couple = std::abs(L.M0) * beta * beta / md.ks;
  if (L.F0 == 0.0 && L.M0 == 0.0)
    throw InputError(keys::kLoadF0,
                     "the FE run needs a load to scale its tolerances: |F0| + |M0| must be > 0");
  // The tolerances, the matrix products (entries up to ~1e12) and their squared
  // norms must stay in the normal double range: deflections within 1e±150 m.
  const double scale = from_force + from_couple;
  if (!(scale >= 1e-150 && scale <= 1e150))
    throw InputError(from_force >= from_couple ? keys::kLoadF0 : keys::kLoadM0,
                     fmt::format("the static deflection scale |F0| β/(2 k_s) + |M0| β²/k_s = {} m "
                                 "is outside [1e-150, 1e150] m, where the FE run keeps its digits "
                                 "(F0 = {} N, M0 = {} N m, k_s = {} N/m²)",
                                 scale, L.F0, L.M0, md.ks));
  return scale;
}

}  // namespace planning
}  // namespace tbeam::fem
