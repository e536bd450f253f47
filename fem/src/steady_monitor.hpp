// fem/src/steady_monitor.hpp — the stop on evidence (docs/fem.md, "Stop on
// evidence"): the plan's check windows fitted on a few window points, each
// judged against each of the 1 … SteadyChecks::lag checks before it, and the
// final window chosen: the one after the first check that passes, else the
// planned.
//
// With Q_k the window fitted at check k and e_k = Q_k − Q_∞ what is left of the
// transient, |e_k| ≤ ρ |e_m| for ρ = e^{−σ (t_k − t_m)} (σ the envelope's
// slowest decay), so D = |Q_k − Q_m| ≥ |e_m| − |e_k| ≥ |e_k| (1/ρ − 1), whatever
// the transient's phase: |e_k| ≤ D ρ/(1 − ρ). Every partner's bound holds; the
// check's is the smallest, never below its changes from the two checks before
// (a flicker aliased into the fit, hidden at a lag that is its period). The
// decay assumed is checked against the one the checks show: at each lag ρ is
// at least D_k / D_{k−lag} (up to kMaxObservedLagDecay), so a check is only
// passed at a lag once the check that lag before it was judged at it too; and
// none before SteadyChecks::earliest_pass (a graded beam's junction).
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <vector>

#include "tbeam/core/period_fit.hpp"
#include "tbeam/fem/moving_load.hpp"

namespace tbeam::fem {

class SteadyMonitor {
 public:
  /// `x1`: the window points; the checks use SteadyChecks::points of them.
  SteadyMonitor(const FemSetup& s, const std::vector<double>& x1, double omega);

  enum class Role { none, check, final };
  /// What the sample at output time t is for.
  Role role(double t);
  /// The checked window points (indices into x1).
  const std::vector<std::size_t>& points() const { return points_; }
  /// The quantities (Φ, Ψ, M, V) of checked point i at the check sample of t.
  void add_check(double t, std::size_t i, const double* q);
  /// After the check sample of t: judges the check when it was its last.
  void end_check_sample(double t);
  /// After a final sample: the run is done when it was the last.
  bool end_final_sample();
  /// The decision and its evidence.
  SteadyStop result() const { return stop_; }

 private:
  /// The index of the check whose window or final window holds t (-1: none),
  /// and the sample's index in the pair.
  int locate(double t, int& sample) const;
  /// Whether t is a sample of check k's window or final window, and which.
  bool locate_in(int k, double t, int& sample) const;
  void judge(int check);

  const FemSetup& s_;
  std::vector<std::size_t> points_;
  double omega_;
  int samples_;
  int current_ = -1;  ///< the check being fitted
  int final_ = -1;    ///< the check whose final window is the run's; -2: the planned one
  int final_samples_ = 0;
  bool checks_off_ = false;  ///< no point to check: the planned end
  PeriodFit<4> fit_;
  /// Each check's fitted window at the checked points.
  std::vector<std::vector<std::array<std::complex<double>, 4>>> fitted_;
  /// Each judged check's change D against its partner lag checks earlier, for
  /// lag = 1 … SteadyChecks::lag (Φ, Ψ, M, V); NaN: not judged at that lag.
  std::vector<std::vector<std::array<double, 4>>> changes_;
  SteadyStop stop_;
};

}  // namespace tbeam::fem
