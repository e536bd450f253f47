// tests/fem/rail_runs.hpp — the paper's rail and load for the FE run tests
// (test_moving_load.cpp, test_moving_domain.cpp, test_steady_stop.cpp), and
// the comparisons of two runs they share.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/fem/moving_load.hpp"
#include "uic60_rail.hpp"

namespace tbeam::test_fem {

// The acceptance bar set for the paper's rail (0.5 %), relative to max |Φ| on
// |x1| ≤ 5 m; measured 0.18–0.36 % (docs/fem.md).
inline constexpr double kPhiTolerance = 5e-3;

inline Model rail(double xi) {
  return uic60_rail(Moduli::printed, 1.6e7, xi);
}

inline MovingLoad load(double omega) {
  MovingLoad L;
  L.F0 = -1e4;
  L.v = 200;
  L.omega = omega;
  return L;
}

inline double omega_r() {
  Model m = rail(0.0);
  return analytic::lowest_resonant_frequency(m, 200.0);
}

inline double phi_error(const fem::FemResult& r, const Model& m, const MovingLoad& L,
                        analytic::Formulation f) {
  const analytic::MovingLoadSolution s(m, L, f);
  double num = 0, den = 0;
  for (const auto& p : r.points) {
    const auto a = s.at(p.x1);
    num = std::max(num, std::abs(a.Phi - p.Phi));
    den = std::max(den, std::abs(a.Phi));
  }
  return num / den;
}

/// The integrator by its case-file name, through the declared table.
inline fem::FemOptions window5(const std::string& integrator) {
  fem::FemOptions o;
  fem::options_table().fill({{"fem.integrator", integrator}}, o);
  o.x1_min = -5;
  o.x1_max = 5;
  o.dx1 = 0.1;
  return o;
}

/// max |Q_a − Q_b| / max |Q_b| over the window, the largest of Φ, Ψ, M, V.
inline double largest_difference(const fem::FemResult& a, const fem::FemResult& b) {
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    auto q = [k](const fem::SteadyPoint& p) {
      const std::complex<double> all[4] = {p.Phi, p.Psi, p.M, p.V};
      return all[k];
    };
    double num = 0.0, den = 0.0;
    for (std::size_t j = 0; j < a.points.size(); ++j) {
      num = std::max(num, std::abs(q(a.points[j]) - q(b.points[j])));
      den = std::max(den, std::abs(q(b.points[j])));
    }
    worst = std::max(worst, num / den);
  }
  return worst;
}

/// A figure for RecordProperty, in exponent form (std::to_string prints 0.000000).
inline std::string sci(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", x);
  return text;
}

inline fem::FemOptions on_domain(fem::FemOptions o, fem::Domain d) {
  o.domain = d;
  return o;
}

}  // namespace tbeam::test_fem
