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
      changes_(s.checks.starts.size(),
               std::vector<std::array<double, 4>>(
                   static_cast<std::size_t>(std::max(s.checks.lag, 1)), {kNaN, kNaN, kNaN, kNaN})) {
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

/// The largest ratio of a change over the change one lag before that the
/// bound takes over a lag of `dt`: kMaxObservedLagDecay per lag
/// ln(1/kSteadyLagDecay)/σ, i.e. the decay rate that stands for, over dt.
double observed_decay_cap(double sigma, double dt) {
  return std::pow(kMaxObservedLagDecay, sigma * dt / std::log(1.0 / kSteadyLagDecay));
}

}  // namespace

void SteadyMonitor::judge(int k) {
  const auto& starts = s_.checks.starts;
  const auto& a = fitted_[static_cast<std::size_t>(k)];
  auto& changes = changes_[static_cast<std::size_t>(k)];
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> best{inf, inf, inf, inf};    // the smallest bound of a seen decay
  std::array<double, 4> any{inf, inf, inf, inf};     // the smallest of any
  std::array<double, 4> spread{0.0, 0.0, 0.0, 0.0};  // the larger change D of lags 1 and 2
  std::array<bool, 4> finite{true, true, true, true};
  bool judged = false;
  // Every lag of 1 … SteadyChecks::lag checks gives a bound on a decaying
  // transient; each holds, so the smallest does. What does not decay (a
  // flicker from window to window, hidden at a lag that is its period) is in
  // the change from the check before, or the one before that: the bound is
  // at least the larger of those two changes (the longer lags' changes hold
  // the start's own, which their bounds already weigh).
  for (int lag = 1; lag <= s_.checks.lag; ++lag) {
    const int m = k - lag;
    if (m < 0) break;
    const auto& b = fitted_[static_cast<std::size_t>(m)];
    if (b.empty() || a.size() != b.size()) continue;  // a check not fitted is never a partner
    judged = true;
    const double span = starts[static_cast<std::size_t>(k)] - starts[static_cast<std::size_t>(m)];
    const double rho = std::exp(-s_.checks.decay_rate * span);
    const double cap = observed_decay_cap(s_.checks.decay_rate, span);
    // The judgement of m at the same lag shows the decay the checks see.
    const auto& before = changes_[static_cast<std::size_t>(m)][static_cast<std::size_t>(lag - 1)];
    const bool seen = !std::isnan(before[0]);
    auto& change = changes[static_cast<std::size_t>(lag - 1)];
    for (std::size_t i = 0; i < 4; ++i) {
      change[i] = relative_change(a, b, static_cast<int>(i));
      double r = rho;
      if (seen && before[i] > 0) r = std::max(rho, std::min(change[i] / before[i], cap));
      const double bound = change[i] * r / (1.0 - r);
      if (std::isnan(bound)) finite[i] = false;  // a value not finite: never steady
      if (lag <= 2) spread[i] = std::max(spread[i], change[i]);
      any[i] = std::min(any[i], bound);
      if (seen) best[i] = std::min(best[i], bound);
    }
  }
  if (!judged) return;
  // before a reflected start-up wave can have come back (SteadyChecks::earliest_pass)
  bool steady = starts[static_cast<std::size_t>(k)] >= s_.checks.earliest_pass;
  for (std::size_t i = 0; i < 4; ++i) {
    // stated: the smallest bound of a decay seen, else the smallest of any
    const double bound = std::max(best[i] < inf ? best[i] : any[i], spread[i]);
    stop_.bound[i] = finite[i] ? bound : kNaN;
    const double tol = s_.checks.tol * (i < 2 ? 1.0 : kForceSteadyFactor);
    // no decay seen yet, or a value not finite: not steady
    if (!finite[i] || !(best[i] < inf) || !(bound <= tol)) steady = false;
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
