#include "steady_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tbeam::fem {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

SteadyMonitor::SteadyMonitor(const FemSetup& s, const std::vector<double>& x1, double omega)
    : s_(s),
      points_(s.checks.points),
      omega_(omega),
      samples_(s.sample_dt > 0 ? static_cast<int>(std::lround(s.checks.window / s.sample_dt)) : 1),
      fit_(points_.size(), omega),
      fitted_(s.checks.starts.size()),
      changes_(s.checks.starts.size(), {kNaN, kNaN, kNaN, kNaN}) {
  stop_.bound.fill(std::numeric_limits<double>::quiet_NaN());
  stop_.window_start = s.t_sample;
  for (std::size_t j : points_)
    if (j >= x1.size()) throw std::logic_error("SteadyMonitor: a checked point outside the window");
  if (points_.empty()) checks_off_ = true;
}

bool SteadyMonitor::locate_in(int k, double t, int& sample) const {
  const double t0 = s_.checks.starts[static_cast<std::size_t>(k)];
  const double eps = 1e-6 * s_.sample_dt;
  const long j = std::lround((t - t0) / s_.sample_dt);
  if (j < 0 || j >= 2L * samples_ || std::abs(t - t0 - static_cast<double>(j) * s_.sample_dt) > eps)
    return false;
  sample = static_cast<int>(j);
  return true;
}

int SteadyMonitor::locate(double t, int& sample) const {
  const auto& starts = s_.checks.starts;
  auto it = std::upper_bound(starts.begin(), starts.end(), t + 1e-6 * s_.sample_dt);
  if (it == starts.begin()) return -1;
  const int k = static_cast<int>(it - starts.begin()) - 1;
  return locate_in(k, t, sample) ? k : -1;
}

SteadyMonitor::Role SteadyMonitor::role(double t) {
  if (final_ == -2 || t >= s_.t_sample - 1e-9 * s_.dt) {  // the planned final window
    final_ = -2;
    return Role::final;
  }
  if (checks_off_) return Role::none;
  int j = 0;
  if (final_ >= 0 && locate_in(final_, t, j) && j >= samples_) return Role::final;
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
  // A window with a sample missing is not fitted: no judgement rests on it.
  if (k != current_ || fit_.samples() != static_cast<std::size_t>(samples_)) return;
  auto& f = fitted_[static_cast<std::size_t>(k)];
  f.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) f[i] = fit_.result(i);
  judge(k);
}

namespace {

/// max |a − b| over max(|a|, |b|) of quantity q over the checked points: NaN if
/// any value is not finite, +inf if they differ where both scales are 0.
double relative_change(const std::vector<std::array<std::complex<double>, 4>>& a,
                       const std::vector<std::array<std::complex<double>, 4>>& b, int q) {
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto x = a[i][static_cast<std::size_t>(q)], y = b[i][static_cast<std::size_t>(q)];
    if (!std::isfinite(x.real()) || !std::isfinite(x.imag()) || !std::isfinite(y.real()) ||
        !std::isfinite(y.imag()))
      return std::numeric_limits<double>::quiet_NaN();
    scale = std::max({scale, std::abs(x), std::abs(y)});
    diff = std::max(diff, std::abs(x - y));
  }
  if (scale > 0) return diff / scale;
  return diff > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

void SteadyMonitor::judge(int k) {
  const int m = k - s_.checks.lag;
  if (m < 0) return;
  const auto& a = fitted_[static_cast<std::size_t>(k)];
  const auto& b = fitted_[static_cast<std::size_t>(m)];
  if (b.empty() || a.size() != b.size()) return;  // (every check is fitted; never judged without)
  const auto& starts = s_.checks.starts;
  const double rho = std::exp(-s_.checks.decay_rate * (starts[static_cast<std::size_t>(k)] -
                                                       starts[static_cast<std::size_t>(m)]));
  // The previous judgement a lag earlier shows the decay the checks see.
  const auto& before = changes_[static_cast<std::size_t>(m)];
  const bool seen = !std::isnan(before[0]);
  bool steady = seen;  // the assumed decay checked once before any stop
  auto& change = changes_[static_cast<std::size_t>(k)];
  for (int q = 0; q < 4; ++q) {
    const auto i = static_cast<std::size_t>(q);
    change[i] = relative_change(a, b, q);
    double r = rho;
    if (seen && before[i] > 0)
      r = std::max(rho, std::min(change[i] / before[i], kMaxObservedLagDecay));
    const double bound = change[i] * r / (1.0 - r);
    stop_.bound[i] = bound;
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
