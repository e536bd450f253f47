#include "tbeam/compare/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tbeam::compare {

std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& e) {
  std::vector<double> p;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    if (!(e[i] > 0 && e[i + 1] > 0) || h[i] == h[i + 1]) {
      p.push_back(std::nan(""));
      continue;
    }
    p.push_back(std::log(e[i] / e[i + 1]) / std::log(h[i] / h[i + 1]));
  }
  return p;
}

double fitted_order(const std::vector<double>& h, const std::vector<double>& e) {
  std::vector<double> X, Y;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] > 0 && e[i] > 0) X.push_back(std::log(h[i])), Y.push_back(std::log(e[i]));
  if (X.size() < 2) return std::nan("");
  const double n = static_cast<double>(X.size());
  const double mx = std::accumulate(X.begin(), X.end(), 0.0) / n,
               my = std::accumulate(Y.begin(), Y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < X.size(); ++i)
    sxy += (X[i] - mx) * (Y[i] - my), sxx += (X[i] - mx) * (X[i] - mx);
  return sxx > 0 ? sxy / sxx : std::nan("");
}

std::optional<Richardson> richardson(std::vector<double> h, std::vector<double> f) {
  if (h.size() < 3) return std::nullopt;
  std::vector<std::size_t> idx(h.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return h[a] < h[b]; });
  const double h1 = h[idx[0]], h2 = h[idx[1]], h3 = h[idx[2]];
  const double f1 = f[idx[0]], f2 = f[idx[1]], f3 = f[idx[2]];
  const double r21 = h2 / h1, r32 = h3 / h2, e21 = f2 - f1, e32 = f3 - f2;
  if (e21 == 0.0 || e32 == 0.0 || !(r21 > 1) || !(r32 > 1)) return std::nullopt;
  const double s = (e32 / e21) >= 0 ? 1.0 : -1.0;
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);
  for (int it = 0; it < 100; ++it) {  // fixed point for unequal ratios
    const double q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
    const double pn = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    if (!std::isfinite(pn)) break;
    if (std::abs(pn - p) < 1e-12) {
      p = pn;
      break;
    }
    p = pn;
  }
  Richardson r;
  r.order = p;
  const double rp = std::pow(r21, p);
  r.extrapolated = (rp * f1 - f2) / (rp - 1.0);
  r.gci_fine = 1.25 * std::abs(e21 / f1) / (rp - 1.0);
  r.oscillatory = s < 0;
  return r;
}

}  // namespace tbeam::compare
