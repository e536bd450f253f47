// tbeam/analytic/quartic.hpp — roots of a monic complex quartic.
//
//   p⁴ + c3 p³ + c2 p² + c1 p + c0 = 0
//
// Ferrari's method on the scaled, depressed quartic (resolvent-cubic root of
// largest modulus), each root then polished by Newton's method on the original
// polynomial. The roots feed exponentials e^{p x} over tens of metres, so they
// are polished to round-off. If the polished set fails a Vieta check (which
// catches Newton steps that converged onto a neighbouring root), the roots are
// recomputed as eigenvalues of the companion matrix and polished again.
#pragma once

#include <array>
#include <complex>

namespace tbeam::analytic {

struct QuarticRoots {
  std::array<std::complex<double>, 4> roots;
  double vieta_residual = 0.0;  ///< max relative mismatch of the elementary symmetric functions
  bool used_companion = false;  ///< true when the eigenvalue fallback was needed
};

QuarticRoots solve_quartic(std::complex<double> c3, std::complex<double> c2,
                           std::complex<double> c1, std::complex<double> c0);

}  // namespace tbeam::analytic
