#include "steady_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tbeam::fem {

namespace {

/// The window points at least `exclude` from the load, each the first at
/// least `spacing` beyond the one before (the window's own spacing if finer).
std::vector<std::size_t> checked_points(const std::vector<double>& x1, double exclude,
                                        double spacing) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < x1.size(); ++j) {
    if (std::abs(x1[j]) < exclude) continue;
    if (out.empty() || x1[j] - x1[out.back()] >= spacing * (1 - 1e-9) ||
        (x1[j] > 0 && x1[out.back()] < 0))  // the front side starts afresh
      out.push_back(j);
  }
  return out;
}

}  // namespace

SteadyMonitor::SteadyMonitor(const FemSetup& s, const std::vector<double>& x1, double omega)
    : s_(s),
      points_(checked_points(x1, kSteadyCheckExclude * s.layout.h, s.checks.point_spacing)),
      omega_(omega),
      samples_(s.sample_dt > 0 ? static_cast<int>(std::lround(s.checks.window / s.sample_dt)) : 1),
      fit_(points_.size(), omega),
      fitted_(s.checks.starts.size()) {
  stop_.bound.fill(std::numeric_limits<double>::quiet_NaN());
  stop_.window_start = s.t_sample;
  if (points_.empty()) checks_off_ = true;
}

int SteadyMonitor::locate(double t, int& sample) const {
  const auto& starts = s_.checks.starts;
  const double eps = 1e-6 * s_.sample_dt;
  auto it = std::upper_bound(starts.begin(), starts.end(), t + eps);
  if (it == starts.begin()) return -1;
  const int k = static_cast<int>(it - starts.begin()) - 1;
  const long j = std::lround((t - starts[static_cast<std::size_t>(k)]) / s_.sample_dt);
  const double tj = static_cast<double>(j) * s_.sample_dt;
  if (j >= 2L * samples_ || std::abs(t - starts[static_cast<std::size_t>(k)] - tj) > eps) return -1;
  sample = static_cast<int>(j);
  return k;
}

SteadyMonitor::Role SteadyMonitor::role(double t) {
  if (final_ == -2 || t >= s_.t_sample - 1e-9 * s_.dt) {  // the planned final window
    final_ = -2;
    return Role::final;
  }
  if (checks_off_) return Role::none;
  int j = 0;
  const int k = locate(t, j);
  if (k < 0) return Role::none;
  if (j < samples_) {
    if (k != current_) {
      current_ = k;
      fit_ = PeriodFit<4>(points_.size(), omega_);
    }
    return Role::check;
  }
  return final_ == k ? Role::final : Role::none;
}

void SteadyMonitor::add_check(double t, std::size_t i, const double* q) {
  fit_.add(t, i, q);
}

void SteadyMonitor::end_check_sample(double t) {
  int j = 0;
  const int k = locate(t, j);
  if (k < 0 || j != samples_ - 1 || final_ != -1) return;
  auto& f = fitted_[static_cast<std::size_t>(k)];
  f.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) f[i] = fit_.result(i);
  judge(k);
}

void SteadyMonitor::judge(int k) {
  const int m = k - s_.checks.lag;
  if (m < 0) return;
  const auto& a = fitted_[static_cast<std::size_t>(k)];
  const auto& b = fitted_[static_cast<std::size_t>(m)];
  if (b.empty()) return;
  const auto& starts = s_.checks.starts;
  const double rho = std::exp(-s_.checks.decay_rate * (starts[static_cast<std::size_t>(k)] -
                                                       starts[static_cast<std::size_t>(m)]));
  bool steady = true;
  for (int q = 0; q < 4; ++q) {
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      scale = std::max(scale, std::abs(a[i][q]));
      diff = std::max(diff, std::abs(a[i][q] - b[i][q]));
    }
    const double bound = scale > 0 ? diff / scale * rho / (1.0 - rho) : 0.0;
    stop_.bound[static_cast<std::size_t>(q)] = bound;
    const double tol = s_.checks.tol * (q < 2 ? 1.0 : kForceSteadyFactor);
    if (!(bound <= tol)) steady = false;  // NaN is never steady
  }
  stop_.judged.push_back({starts[static_cast<std::size_t>(k)], stop_.bound[0], stop_.bound[1],
                          stop_.bound[2], stop_.bound[3]});
  ++stop_.checks;
  stop_.bound_time = starts[static_cast<std::size_t>(k)];
  if (!steady) return;
  final_ = k;
  stop_.on_evidence = true;
  stop_.window_start = starts[static_cast<std::size_t>(k)] + samples_ * s_.sample_dt;
}

bool SteadyMonitor::end_final_sample() {
  return ++final_samples_ == samples_ && final_ >= 0;
}

}  // namespace tbeam::fem
