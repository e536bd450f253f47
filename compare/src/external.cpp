#include "tbeam/compare/external.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <sstream>

#include "tbeam/compare/options.hpp"
#include "tbeam/core/error.hpp"
#include "tbeam/core/period_fit.hpp"

namespace tbeam::compare {

namespace {

double lagrange4(const std::vector<double>& xs, const std::vector<double>& ys, double x,
                 const std::string& what) {
  const auto n = xs.size();
  if (n < 4)
    throw InputError("--fe-results", fmt::format("{}: fewer than 4 nodes at one time", what));
  if (x < xs.front() || x > xs.back())
    throw InputError("--fe-results",
                     fmt::format("{}: x = {} m lies outside the nodes given [{}, {}] m (the "
                                 "window is placed at x_start + v t with the case's load.v and "
                                 "compare.x_start: a file whose load moved at another speed, "
                                 "or started elsewhere, does not hold it)",
                                 what, x, xs.front(), xs.back()));
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - xs.begin() - 2, 0));
  i = std::min(i, n - 4);
  double s = 0;
  for (std::size_t a = i; a < i + 4; ++a) {
    double l = 1;
    for (std::size_t b = i; b < i + 4; ++b)
      if (b != a) l *= (x - xs[b]) / (xs[a] - xs[b]);
    s += l * ys[a];
  }
  return s;
}

}  // namespace

namespace {

/// Each quantity's scale for the evidence: max |Q| over the window.
std::array<double, kQuantities> amplitudes(const Series& s) {
  std::array<double, kQuantities> scale = {0, 0, 0, 0};
  for (int k = 0; k < kQuantities; ++k)
    for (const auto& z : s.q[k]) scale[k] = std::max(scale[k], std::abs(z));
  return scale;
}

/// The second pass over the fitted window: offsets and residuals against the fit.
template <class InWindow, class Sample>
SteadyEvidence steady_evidence(const ExternalHistory& h, const MovingLoad& L,
                               const std::vector<double>& x1, const PeriodFit<4>& fit,
                               const Series& s, const std::array<double, kQuantities>& scale,
                               const InWindow& in_window, const Sample& sample, double exclude,
                               const std::vector<double>& loads) {
  SteadyEvidence e;
  std::vector<std::array<double, 4>> offsets(x1.size());  // one 3 × 3 solve per point
  for (std::size_t j = 0; j < x1.size(); ++j) {
    offsets[j] = fit.offset(j);
    for (int k = 0; k < kQuantities; ++k)
      e.offset[k] = std::max(e.offset[k], std::abs(offsets[j][k]));
  }
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    const double t = h.times[k];
    if (!in_window(t)) continue;
    const std::complex<double> phase = std::polar(1.0, L.omega * t);
    for (std::size_t j = 0; j < x1.size(); ++j) {
      if (near_a_load(x1[j], loads, exclude)) continue;
      double q[4];
      sample(k, j, q);
      const auto& a = offsets[j];
      for (int c = 0; c < kQuantities; ++c) {
        const double model = L.omega > 0 ? a[c] + (s.q[c][j] * phase).real() : s.q[c][j].real();
        e.residual[c] = std::max(e.residual[c], std::abs(q[c] - model));
      }
    }
  }
  for (int k = 0; k < kQuantities; ++k) {
    e.offset[k] = scale[k] > 0 ? e.offset[k] / scale[k] : 0.0;
    e.residual[k] = scale[k] > 0 ? e.residual[k] / scale[k] : 0.0;
  }
  return e;
}

/// The largest |Q_first − Q_second| / scale over x1 (outside `exclude`); NaN
/// when a half holds fewer than kMinHalfSamples samples.
std::array<double, kQuantities> half_drift(const PeriodFit<4>& first, const PeriodFit<4>& second,
                                           const std::array<double, kQuantities>& scale,
                                           const std::vector<double>& x1, double exclude,
                                           const std::vector<double>& loads) {
  std::array<double, kQuantities> drift = {0, 0, 0, 0};
  if (first.samples() < kMinHalfSamples || second.samples() < kMinHalfSamples) {
    drift.fill(std::numeric_limits<double>::quiet_NaN());  // not measured: never a pass
    return drift;
  }
  for (std::size_t j = 0; j < x1.size(); ++j) {
    if (near_a_load(x1[j], loads, exclude)) continue;
    const auto a = first.result(j), b = second.result(j);
    for (int k = 0; k < kQuantities; ++k) drift[k] = std::max(drift[k], std::abs(a[k] - b[k]));
  }
  for (int k = 0; k < kQuantities; ++k) drift[k] = scale[k] > 0 ? drift[k] / scale[k] : 0.0;
  return drift;
}

}  // namespace

Series extract_steady_state(const ExternalHistory& h, const MovingLoad& L,
                            const std::vector<double>& x1, int periods, SteadyEvidence* evidence,
                            double exclude, const std::vector<double>& loads) {
  const double t_last = h.times.back();
  const double t_first = L.omega > 0 ? t_last - periods * 2 * M_PI / L.omega : h.times.front();
  const double t_half = 0.5 * (t_first + t_last);
  auto in_window = [&](double t) { return !(t < t_first - 1e-12 * std::abs(t_last)); };
  auto sample = [&](std::size_t k, std::size_t j, double* q) {
    const double t = h.times[k];
    const double x = h.x_start + L.v * t + x1[j];
    const std::string what = fmt::format("t = {} s", t);
    q[0] = lagrange4(h.x[k], h.w[k], x, what);
    q[1] = h.has_theta ? lagrange4(h.x[k], h.theta[k], x, what) : 0.0;
    q[2] = h.has_M ? lagrange4(h.x[k], h.M[k], x, what) : 0.0;
    q[3] = h.has_V ? lagrange4(h.x[k], h.V[k], x, what) : 0.0;
  };
  PeriodFit<4> fit(x1.size(), L.omega), first(x1.size(), L.omega), second(x1.size(), L.omega);
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    if (!in_window(h.times[k])) continue;
    PeriodFit<4>& half = h.times[k] < t_half ? first : second;
    for (std::size_t j = 0; j < x1.size(); ++j) {
      double q[4];
      sample(k, j, q);
      fit.add(h.times[k], j, q);
      half.add(h.times[k], j, q);
    }
  }
  if (fit.samples() < 2 * kMinHalfSamples)  // ω = 0 too: the drift needs both halves
    throw CannotJudge(fmt::format(
        "only {} time samples in the {}; need >= {} (the steady-state "
        "evidence compares the window's two halves)",
        fit.samples(),
        L.omega > 0 ? fmt::format("last {} load period(s)", periods) : std::string("file"),
        2 * kMinHalfSamples));
  Series s;
  s.x1 = x1;
  for (auto& q : s.q) q.resize(x1.size());
  for (std::size_t j = 0; j < x1.size(); ++j) {
    const auto r = fit.result(j);
    for (int c = 0; c < kQuantities; ++c) s.q[c][j] = r[c];
  }
  s.present = {true, h.has_theta, h.has_M, h.has_V};
  s.loads = loads;
  if (evidence) {
    const auto scale = amplitudes(s);
    *evidence = steady_evidence(h, L, x1, fit, s, scale, in_window, sample, exclude, loads);
    evidence->drift = half_drift(first, second, scale, x1, exclude, loads);
    const auto in = std::find_if(h.times.begin(), h.times.end(), in_window);
    if (in != h.times.end()) evidence->window_start = *in;
  }
  return s;
}

ExternalHistory from_time(ExternalHistory h, double t_min) {
  if (std::isnan(t_min)) return h;
  std::size_t first = 0;
  while (first < h.times.size() && h.times[first] < t_min) ++first;
  if (first == h.times.size())
    throw InputError(keys::kCompareTMin,
                     fmt::format("{} s leaves no time of the file (its last is {} s)", t_min,
                                 h.times.empty() ? 0.0 : h.times.back()));
  const auto cut = [first](auto& v) { v.erase(v.begin(), v.begin() + static_cast<long>(first)); };
  cut(h.times);
  cut(h.x);
  cut(h.w);
  if (!h.theta.empty()) cut(h.theta);
  if (!h.M.empty()) cut(h.M);
  if (!h.V.empty()) cut(h.V);
  return h;
}

}  // namespace tbeam::compare
