// tbeam/analytic/wavenumber_integral.hpp — the suite's independent check of
// its own closed form: the moving-frame response by the inverse Fourier
// (wavenumber) integral of eqs (5)–(6). It uses no roots and no K.
//
// With Φ(x1) = (1/2π) ∫ Φ̂(κ) e^{iκx1} dκ, eqs (5)–(6) for e^{iωt} become
//   [ S κ² + (2mωv − i c_d v) κ + k_s − mω² + iωc_d ]  Φ̂ + i k'AG κ Ψ̂ = F0
//   [ B κ² + 2Jωv κ + k'AG − Jω² ]                     Ψ̂ − i k'AG κ Φ̂ = M0
// (S = k'AG − N − m v², B = EI − v² J). Φ̂, Ψ̂, M̂ = EI iκ Ψ̂ and
// V̂ = k'AG Ψ̂ − (k'AG − N) iκ Φ̂ are rational in κ and decay only like κ⁻¹…κ⁻³.
// Their slow tails (the kinks and jumps at the load) are removed exactly: with
// u = 1/(λ + iκ), λ > 0, each transform is expanded R = Σ_{n≥1} c_n uⁿ + O(u^{T+1})
// (series division of the polynomials), and Σ c_n uⁿ is inverted in closed form,
//   uⁿ  ↔  x^{n−1} e^{−λx} H(x) / (n−1)!        (H(0) taken as 1: the 0⁺ limit).
// The remainder decays like κ^{−T−1}; it is integrated on [−K, K] by adaptive
// Gauss–Kronrod (7/15) with a local error criterion, all x1 and all four
// quantities at once, K chosen so the neglected tail is below the tolerance.
// Requires c_d > 0: without damping the integrand has poles on the real axis.
#pragma once

#include <vector>

#include "tbeam/analytic/response.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/train.hpp"

namespace tbeam::analytic {

/// Work is bounded twice: by a deterministic budget of integrand evaluations
/// times output points, and by wall-clock seconds as a backstop
/// (docs/verification.md, work bounds, gives the cost per evaluation-point and
/// what the cases need). Past either the integral throws NotChecked, which
/// callers report as "not checked: …".
struct WavenumberIntegralOptions {
  double rel_tol = 1e-11;             ///< target error relative to the response scale
  int series_terms = 8;               ///< T, terms of the tail subtracted in closed form
  long max_evaluations = 20'000'000;  ///< integrand evaluations before giving up
  double max_work = 2.5e8;            ///< evaluations × x1 points before giving up
  double max_seconds = 6.0;           ///< wall-clock budget [s]
};

/// The integral stopped at its work or time budget: the check was not made.
/// A NumericalError (exit 3 where the numbers themselves were asked for).
class NotChecked : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

struct WavenumberIntegralResult {
  std::vector<ResponsePoint> points;
  double cutoff = 0.0;          ///< K [1/m]
  long evaluations = 0;         ///< integrand evaluations (κ nodes)
  double error_estimate = 0.0;  ///< summed |K15 − G7| over accepted intervals (absolute)
  double scale = 0.0;           ///< response scale the tolerance was relative to
};

/// Response at `x1` by the wavenumber integral. Throws InputError when c_d = 0
/// and NumericalError when the quadrature does not converge.
WavenumberIntegralResult wavenumber_integral(const Model& model, const MovingLoad& load,
                                             const std::vector<double>& x1,
                                             const WavenumberIntegralOptions& options = {});

/// The response of a train (core/train.hpp) by the same integral with the
/// train's load spectrum Σ s_i e^{iφ_i} e^{−iκ o_i} in the integrand, its
/// subtracted tails shifted to each load: one integral of the whole train,
/// not a sum of single-load integrals. The tolerance is relative to the
/// train's response scale. A single train is the single load's integral.
WavenumberIntegralResult wavenumber_integral(const Model& model, const MovingLoad& load,
                                             const LoadTrain& train, const std::vector<double>& x1,
                                             const WavenumberIntegralOptions& options = {});

}  // namespace tbeam::analytic
