// tbeam/compare/metrics.hpp — error norms between two moving-frame responses.
//
// For each quantity q ∈ {Φ, Ψ, M, V} on a common x1 grid, relative to the
// reference r (the closed form):
//   rel_l2  = ‖q − r‖₂ / ‖r‖₂            rel_max = max|q − r| / max|r|
//   re_max, im_max: the same max error of the real and imaginary parts / max|r|
//   amp_max = max| |q| − |r| | / max|r|
//   phase_max_deg = max |arg(q/r)| over points where |r| ≥ 10 % of max|r|
// "full" uses every point; "away" drops |x1| < exclude, the few elements where
// the shear kink under the load limits any C⁰/C¹ element to O(h).
// NaN-aware: a non-finite value anywhere in the window makes the norms NaN
// (never dropped, as std::max would), and so does an all-zero reference.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace tbeam::compare {

inline constexpr int kQuantities = 4;
inline const std::array<const char*, kQuantities> kQuantityNames = {"Phi", "Psi", "M", "V"};

/// A moving-frame response: x1 and the complex amplitudes of Φ, Ψ, M, V.
/// `present[q]` is false for a quantity the source does not provide (e.g. an
/// external code that reports deflections only).
struct Series {
  std::vector<double> x1;
  std::array<std::vector<std::complex<double>>, kQuantities> q;
  std::array<bool, kQuantities> present = {true, true, true, true};
  /// The loads' moving-frame positions (one load: x1 = 0; a train: its
  /// offsets, core/train.hpp). A reference's loads are where the away window
  /// leaves out its zone, around each.
  std::vector<double> loads = {0.0};
};

/// x1 lies within `exclude` of one of `loads` (the away window leaves it out).
bool near_a_load(double x1, const std::vector<double>& loads, double exclude);

struct QuantityError {
  double rel_l2 = 0, rel_max = 0, re_max = 0, im_max = 0, amp_max = 0, phase_max_deg = 0;
};

struct WindowErrors {
  double exclude = 0.0;  ///< half-width left out around each load (x1 = 0: one load) [m]
  std::size_t points = 0;
  std::array<QuantityError, kQuantities> q;
};

/// Errors of `test` against `reference` (same x1 grid, checked), leaving out
/// the points within `exclude` of each of the reference's loads.
WindowErrors errors(const Series& test, const Series& reference, double exclude);

}  // namespace tbeam::compare
