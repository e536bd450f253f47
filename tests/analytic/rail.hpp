// Test data: the paper's UIC60 rail (§7), printed or unrounded moduli.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "uic60_rail.hpp"

namespace tbeam::test {

/// The closed form against the wavenumber integral, on damped cases (set
/// when the check was specified): the integral runs at rel_tol 1e-11 of its
/// response scale and the closed form (a single load, or a train's
/// superposition) is at round-off, so 1e-8 holds with three decades to spare
/// (measured ≤ 1e-11: test_wavenumber_integral.cpp, test_train_response.cpp).
inline constexpr double kIntegralAgreement = 1e-8;

/// printed = true: G = 7.69e10, J = 0.241 as printed; false: G = E/2.6, J = m I/A.
inline Model rail(bool printed = true, double ks = 1.6e7, double xi = 0.0) {
  return uic60_rail(printed ? Moduli::printed : Moduli::unrounded, ks, xi);
}

/// Euler–Bernoulli limit of the rail: shear stiffness ×1e6, no rotary inertia.
inline Model euler_bernoulli_rail(double ks = 1.6e7) {
  Model m = rail(true, ks);
  m.G *= 1e6;
  m.J = 0.0;
  return m;
}

inline double rel_diff(const Eigen::Matrix2cd& a, const Eigen::Matrix2cd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
}

}  // namespace tbeam::test
