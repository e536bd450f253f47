#include "tbeam/fem/wave_filter.hpp"

#include <cmath>

namespace tbeam::fem {

WaveFilter wave_filter(double sigma) {
  WaveFilter f;
  f.sigma = sigma;
  if (!(sigma > 0)) return f;
  double g0 = 0, g2 = 0, g4 = 0;
  for (int i = -8; i <= 8; ++i) {
    const double u = 0.5 * i, g = std::exp(-0.5 * u * u);
    f.u.push_back(u);
    g0 += g, g2 += g * u * u, g4 += g * u * u * u * u;
  }
  // a g0 + b g2 = 1, a g2 + b g4 = 0
  const double det = g0 * g4 - g2 * g2, a = g4 / det, b = -g2 / det;
  for (const double u : f.u) f.w.push_back(std::exp(-0.5 * u * u) * (a + b * u * u));
  return f;
}

}  // namespace tbeam::fem
