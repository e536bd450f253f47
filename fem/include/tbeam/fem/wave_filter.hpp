// tbeam/fem/wave_filter.hpp — the moving-frame filter of fem.wave_filter, which
// removes the mesh-scale wave a fast load trails (docs/fem.md, "Steady state
// and the wave filter").
#pragma once

#include <cmath>
#include <vector>

namespace tbeam::fem {

/// q̄(x1) = Σ w_i q(x1 + σ u_i), u_i = −4 … 4 in steps of ½, w_i = G(u_i)(a + b u_i²)
/// with G the Gaussian and a, b such that Σ w_i = 1 and Σ w_i u_i² = 0: exact
/// for quadratics, so a wave of wavenumber k is changed by O((kσ)⁴), while a
/// wave with kσ ≈ 3 keeps a few per cent of its amplitude.
struct WaveFilter {
  std::vector<double> u, w;  ///< stencil offsets (in σ) and weights
  double sigma = 0.0;        ///< [m]; 0: off
  /// The filter averages the window point x1 [m]: it is on and its kernel
  /// stays clear of the load (|x1| ≥ its reach, 4σ).
  bool applies_at(double x1) const { return sigma > 0 && std::abs(x1) >= u.back() * sigma; }
  /// The same with several loads at moving-frame `offsets` (a train): its
  /// kernel stays clear of every one.
  bool applies_at(double x1, const std::vector<double>& offsets) const {
    for (double o : offsets)
      if (!applies_at(x1 - o)) return false;
    return sigma > 0;
  }
};
WaveFilter wave_filter(double sigma);

}  // namespace tbeam::fem
