#include "tbeam/compare/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"

namespace tbeam::compare {
namespace {

/// max that keeps a NaN: std::max(a, NaN) silently drops it.
double nan_max(double a, double b) {
  return (std::isnan(a) || std::isnan(b)) ? std::nan("") : std::max(a, b);
}

}  // namespace

bool near_a_load(double x1, const std::vector<double>& loads, double exclude) {
  for (double o : loads)
    if (std::abs(x1 - o) < exclude) return true;
  return false;
}

WindowErrors errors(const Series& test, const Series& ref, double exclude) {
  if (test.x1.size() != ref.x1.size())
    throw InputError("x1", fmt::format("the two responses have {} and {} points", test.x1.size(),
                                       ref.x1.size()));
  for (std::size_t j = 0; j < ref.x1.size(); ++j)
    if (std::abs(test.x1[j] - ref.x1[j]) > 1e-9 * (1.0 + std::abs(ref.x1[j])))
      throw InputError("x1", fmt::format("the two responses are on different grids (x1 = {} vs {})",
                                         test.x1[j], ref.x1[j]));
  WindowErrors w;
  w.exclude = exclude;
  std::vector<std::size_t> idx;
  for (std::size_t j = 0; j < ref.x1.size(); ++j)
    if (!near_a_load(ref.x1[j], ref.loads, exclude)) idx.push_back(j);
  w.points = idx.size();
  for (int k = 0; k < kQuantities; ++k) {
    if (!test.present[k] || !ref.present[k]) continue;
    const auto& a = test.q[k];
    const auto& r = ref.q[k];
    double maxerr = 0, maxref = 0, re = 0, im = 0, amp = 0;
    for (std::size_t j : idx) {
      const auto d = a[j] - r[j];
      maxerr = nan_max(maxerr, std::abs(d));
      maxref = nan_max(maxref, std::abs(r[j]));
      re = nan_max(re, std::abs(d.real()));
      im = nan_max(im, std::abs(d.imag()));
      amp = nan_max(amp, std::abs(std::abs(a[j]) - std::abs(r[j])));
    }
    double phase = 0;
    for (std::size_t j : idx)
      if (!(std::abs(r[j]) < 0.1 * maxref) && std::abs(a[j]) > 0)
        phase = nan_max(phase, std::abs(std::arg(a[j] / r[j])) * 180.0 / M_PI);
    QuantityError& e = w.q[k];
    // A relative error needs a reference: against an all-zero (or empty)
    // reference every norm is NaN, which the gate reports as "cannot judge".
    const double m = maxref > 0 ? maxref : std::nan("");
    // The L2 sums scaled by max|r| first: |r|² of a 1e300 (or 1e-300) response
    // overflows (underflows) and made rel_l2 NaN under a passing rel_max.
    double num2 = 0, den2 = 0;
    for (std::size_t j : idx) {
      num2 += std::norm((a[j] - r[j]) / m);
      den2 += std::norm(r[j] / m);
    }
    e.rel_l2 = den2 > 0 ? std::sqrt(num2 / den2) : std::nan("");
    e.rel_max = maxerr / m;
    e.re_max = re / m;
    e.im_max = im / m;
    e.amp_max = amp / m;
    e.phase_max_deg = phase;
  }
  return w;
}

}  // namespace tbeam::compare
