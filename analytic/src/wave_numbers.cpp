#include "tbeam/analytic/wave_numbers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/analytic/quartic.hpp"
#include "tbeam/core/error.hpp"

namespace tbeam::analytic {
namespace {

// A root whose |Re p| is below this fraction of the wave-number scale is taken
// as lying on the imaginary axis and is assigned by limiting absorption. The
// polished roots carry a relative error of a few ulp (~1e-15); 1e-10 leaves five
// decades of margin. Below it the real part is not trusted for the side.
constexpr double kImaginaryAxisTolerance = 1e-10;
// Front/rear pairs closer than this fraction of the scale are examined for
// coalescence (below). Farther apart they cannot be a split double root.
constexpr double kCoalescenceCandidate = 1e-3;
// A pair is a double root split by round-off when |D| at its midpoint is within
// this multiple of D's round-off there (a genuine pair at distance δ has
// |D(midpoint)| ≈ |D''| δ²/8, far above round-off unless δ ~ √round-off).
constexpr double kCoalescenceRoundoffFactor = 64.0;

}  // namespace

WaveNumbers wave_numbers(const Model& model, double v, double omega) {
  return wave_numbers(coefficients(model, v, omega));
}

WaveNumbers wave_numbers(const Coefficients& coef) {
  WaveNumbers w;
  w.coef = coef;
  const QuarticRoots q = solve_quartic(coef.A1, coef.a, coef.A2, coef.b);  // eq (13)
  w.used_companion = q.used_companion;
  double scale = 0.0;
  for (const auto& p : q.roots) scale = std::max(scale, std::norm(p));
  scale = std::sqrt(scale);  // squared norms: std::abs is hypot, slow on this path
  w.scale = scale;
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw NumericalError(
        fmt::format("wave numbers at v = {} m/s, omega = {} rad/s: quartic (13) has "
                    "no finite non-zero roots",
                    coef.v, coef.omega));

  cplx rear[4], front[4];
  int nr = 0, nf = 0;
  bool is_rear[4] = {false, false, false, false};
  for (std::size_t j = 0; j < 4; ++j) {
    const cplx p = q.roots[j];
    double side;  // > 0: rear
    if (std::abs(p.real()) > kImaginaryAxisTolerance * scale) {
      side = p.real();
    } else {
      ++w.limiting_absorption;
      const cplx dp =
          -coef.characteristic_damping_derivative(p) / coef.characteristic_derivative(p);
      side = dp.real();
      if (!(std::abs(side) > 0.0) || !std::isfinite(side))
        throw NumericalError(
            fmt::format("wave numbers at v = {} m/s, omega = {} rad/s: root p = {}{:+}i lies on "
                        "the imaginary axis and "
                        "limiting absorption cannot assign it to a side (dp/dc_d = {}{:+}i)",
                        coef.v, coef.omega, p.real(), p.imag(), dp.real(), dp.imag()));
    }
    is_rear[j] = side > 0.0;
    if (side > 0.0) {
      if (nr < 4) rear[nr] = p;
      ++nr;
    } else {
      if (nf < 4) front[nf] = p;
      ++nf;
    }
  }
  // A front and a rear root coalescing: the double-root condition of a critical
  // velocity / resonant frequency (trap 6). Under round-off a double root splits
  // in any direction (e.g. into ±δ real at v = 0, ω = √(k_s/m), where c itself is
  // a cancellation), so the test is "D vanishes to working precision between
  // them", not a fixed distance. (Two roots of one side may coincide: trap 7,
  // handled by the confluence-safe formulas downstream.)
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      if (is_rear[i] == is_rear[j] ||
          std::norm(q.roots[i] - q.roots[j]) >
              kCoalescenceCandidate * kCoalescenceCandidate * scale * scale)
        continue;
      const cplx mid = 0.5 * (q.roots[i] + q.roots[j]);
      if (std::abs(coef.characteristic(mid)) <=
          kCoalescenceRoundoffFactor * coef.characteristic_roundoff(mid))
        throw NumericalError(fmt::format(
            "v = {} m/s, omega = {} rad/s is (within round-off of) a critical velocity / resonant "
            "frequency: a front and a rear wave number coalesce at p = {}{:+}i and the dynamic "
            "stiffness "
            "matrix is singular (eq 28)",
            coef.v, coef.omega, mid.real(), mid.imag()));
    }
  if (nr != 2 || nf != 2)
    throw NumericalError(fmt::format(
        "wave numbers at v = {} m/s, omega = {} rad/s: {} roots decay to the rear and {} to the "
        "front; "
        "the half-beam solution needs two and two (unstable foundation, buckling axial force or a "
        "speed beyond the wave speeds?)",
        coef.v, coef.omega, nr, nf));
  // Deterministic order within a side: by imaginary part.
  if (rear[0].imag() > rear[1].imag()) std::swap(rear[0], rear[1]);
  if (front[0].imag() > front[1].imag()) std::swap(front[0], front[1]);
  w.p1 = rear[0];
  w.p3 = rear[1];
  w.p2 = front[0];
  w.p4 = front[1];
  w.front_separation = std::abs(w.p4 - w.p2) / scale;
  w.rear_separation = std::abs(w.p3 - w.p1) / scale;
  return w;
}

}  // namespace tbeam::analytic
