// The stop on evidence's judgement (fem/src/steady_monitor.hpp) on windows
// whose transient is known: a constant Q∞ = 1 plus e(t) = a e^{−σ' t} at
// every checked point. The bound the monitor states must be at least what
// is left, |e| at the check that passes, whatever σ' is against the σ it
// assumes; a value that is not finite, or a quantity that vanishes in one
// check only, is never steady.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "steady_monitor.hpp"

using namespace tbeam;
using namespace tbeam::fem;

namespace {

constexpr int kSamples = 4;           // per window (ω = 0: the window's mean)
constexpr double kSampleDt = 0.01;    // [s]
const double kSigma = std::log(2.0);  // assumed: e halves per second, one check apart

FemSetup setup() {
  FemSetup s;
  s.sample_dt = kSampleDt;
  s.dt = kSampleDt;
  s.samples_per_period = kSamples;
  s.t_sample = 100.0;
  s.layout.h = 0.1;
  s.checks.window = kSamples * kSampleDt;
  for (int k = 0; k < 60; ++k) s.checks.starts.push_back(1.0 + k);
  s.checks.lag = 1;
  s.checks.decay_rate = kSigma;
  s.checks.tol = 1e-3;
  s.checks.points = {0, 1};
  return s;
}

struct Outcome {
  SteadyStop stop;
  double left = 0.0;  ///< |e| at the passing check's window
};

/// Feeds checks 0, 1, … of `value(t)` until the monitor is done or the checks
/// end, leaving out the samples `skip(t)` names.
template <class Value, class Skip>
Outcome feed(const FemSetup& s, Value value, Skip skip) {
  const std::vector<double> x1 = {-1.0, 1.0};
  SteadyMonitor m(s, x1, 0.0);
  Outcome out;
  for (double t0 : s.checks.starts) {
    for (int j = 0; j < 2 * kSamples; ++j) {
      const double t = t0 + j * kSampleDt;
      if (skip(t)) continue;
      const auto role = m.role(t);
      if (role == SteadyMonitor::Role::check) {
        for (std::size_t i = 0; i < 2; ++i) {
          const double q[4] = {value(t), value(t), value(t), value(t)};
          m.add_check(t, i, q);
        }
        m.end_check_sample(t);
      } else if (role == SteadyMonitor::Role::final && m.end_final_sample()) {
        out.stop = m.result();
        return out;
      }
    }
  }
  out.stop = m.result();
  return out;
}

template <class Value>
Outcome feed(const FemSetup& s, Value value) {
  return feed(s, value, [](double) { return false; });
}

double transient(double a, double rate, double t) {
  return a * std::exp(-rate * t);
}

}  // namespace

/// The mean of e over the window of samples from t0 (what its fit holds).
double window_mean(double a, double rate, double t0) {
  double sum = 0.0;
  for (int j = 0; j < kSamples; ++j) sum += transient(a, rate, t0 + j * kSampleDt);
  return sum / kSamples;
}

// Rounding of the bound's arithmetic against what is left (a pure exponential
// makes them equal when the observed decay sets ρ).
constexpr double kRound = 1e-9;

TEST(SteadyMonitor, TheBoundHoldsForTheAssumedDecayAndForASlowerOne) {
  for (double share : {1.0, 0.5, 0.2}) {  // σ' = share × σ
    SCOPED_TRACE(share);
    const double rate = share * kSigma;
    const Outcome o = feed(setup(), [&](double t) { return 1.0 + transient(0.5, rate, t); });
    ASSERT_TRUE(o.stop.on_evidence);
    ASSERT_GE(o.stop.checks, 2);  // judged once before the check that passed
    // In absolute terms: the bound is relative to the larger of the two
    // windows' |Q|, the earlier one's 1 + e_m.
    const double tk = o.stop.bound_time, tm = tk - 1.0;
    const double left = window_mean(0.5, rate, tk);
    const double scale = 1.0 + window_mean(0.5, rate, tm);
    EXPECT_GE(o.stop.bound[0] * scale * (1 + kRound), left);
    EXPECT_LE(o.stop.bound[0], 1e-3);
  }
}

TEST(SteadyMonitor, AValueThatIsNotFiniteIsNeverSteady) {
  const Outcome o = feed(setup(), [](double) { return std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_FALSE(o.stop.on_evidence);
  EXPECT_GT(o.stop.checks, 0);
  EXPECT_TRUE(std::isnan(o.stop.bound[0]));
}

TEST(SteadyMonitor, AQuantityThatVanishesInOneCheckIsNotSteadyThere) {
  // 1 in check 0's window, 0 from check 1 on: check 1 changed by all of it
  const Outcome z = feed(setup(), [](double t) { return t < 1.5 ? 1.0 : 0.0; });
  ASSERT_FALSE(z.stop.judged.empty());
  EXPECT_EQ(z.stop.judged.front()[0], 2.0);  // check 1 (t = 2 s), the first judged
  EXPECT_GE(z.stop.judged.front()[1], 1.0);
}

TEST(SteadyMonitor, AWindowWithASampleMissingIsNotJudged) {
  // check 1 (t = 2 s) loses its third sample: neither it nor check 2, whose
  // partner it is, is judged; the checks after are
  const double missing = 2.0 + 2 * kSampleDt;
  const Outcome o = feed(
      setup(), [](double t) { return 1.0 + transient(0.5, kSigma, t); },
      [&](double t) { return std::abs(t - missing) < 1e-9; });
  for (const auto& row : o.stop.judged) {
    EXPECT_NE(row[0], 2.0);
    EXPECT_NE(row[0], 3.0);
  }
  EXPECT_TRUE(o.stop.on_evidence);
}

namespace {

/// Checks a quarter of a lag apart, each judged against the 1 … 4 before it.
FemSetup quarter_lag_setup() {
  FemSetup s = setup();
  s.checks.starts.clear();
  for (int k = 0; k < 240; ++k) s.checks.starts.push_back(1.0 + 0.25 * k);
  s.checks.lag = 4;
  return s;
}

}  // namespace

TEST(SteadyMonitor, EveryLagsBoundHolds) {
  // The smallest of the lags' bounds is the check's: it must still be at
  // least what is left, for the assumed decay, a slower one and one at the
  // slowest the observed-decay cap allows (0.9 per lag ln 2/σ: 0.152 σ).
  for (double share : {1.0, 0.5, 0.2, std::log(1 / kMaxObservedLagDecay) / std::log(2.0)}) {
    SCOPED_TRACE(share);
    const double rate = share * kSigma;
    const Outcome o =
        feed(quarter_lag_setup(), [&](double t) { return 1.0 + transient(0.5, rate, t); });
    ASSERT_TRUE(o.stop.on_evidence);
    const double tk = o.stop.bound_time;
    const double left = window_mean(0.5, rate, tk);
    // relative to the larger |Q| of a pair, at most the earliest partner's
    const double scale = 1.0 + window_mean(0.5, rate, tk - 1.0);
    EXPECT_GE(o.stop.bound[0] * scale * (1 + kRound), left);
    EXPECT_LE(o.stop.bound[0], 1e-3);
  }
}

TEST(SteadyMonitor, ChecksAShortLagApartStopNoLaterThanALagApart) {
  // A transient already a tenth of the tolerance at the first check (a
  // start close to the steady state) judged on checks a lag apart and a
  // quarter of one apart: a stop needs three checks, which the finer ones
  // hold four times sooner.
  const auto value = [](double t) { return 1.0 + transient(1e-4 * std::exp(kSigma), kSigma, t); };
  const Outcome coarse = feed(setup(), value);
  const Outcome fine = feed(quarter_lag_setup(), value);
  ASSERT_TRUE(coarse.stop.on_evidence);
  ASSERT_TRUE(fine.stop.on_evidence);
  EXPECT_DOUBLE_EQ(coarse.stop.bound_time, 3.0);
  EXPECT_DOUBLE_EQ(fine.stop.bound_time, 1.5);
  EXPECT_GE(fine.stop.bound[0] * (1 + kRound), window_mean(1e-4 * std::exp(kSigma), kSigma, 1.5));
}

TEST(SteadyMonitor, AFlickerThatDoesNotDecayIsInTheBound) {
  // A fit that flickers by ±δ from check to check (a ripple aliased into
  // it) never decays, and every second check is the same: at a lag of two
  // checks it is invisible. The bound still holds the change from the check
  // before, 2δ: a flicker of a fifth of the tolerance stops with a bound of
  // 2δ; one of the tolerance is never called steady.
  for (double delta : {2e-4, 1e-3}) {
    SCOPED_TRACE(delta);
    const Outcome o = feed(quarter_lag_setup(), [&](double t) {
      const long k = std::lround(std::floor((t - 1.0) / 0.25 + 1e-9));  // the check holding t
      return 1.0 + (k % 2 == 0 ? delta : -delta);
    });
    ASSERT_FALSE(o.stop.judged.empty());
    if (delta < 1e-3) {
      ASSERT_TRUE(o.stop.on_evidence);
      EXPECT_GE(o.stop.bound[0] * (1 + delta) * (1 + kRound), 2 * delta);
    } else {
      EXPECT_FALSE(o.stop.on_evidence);
      EXPECT_GT(o.stop.bound[0], 1e-3);
    }
  }
}

TEST(SteadyMonitor, AStartErrorInTheFirstCheckDoesNotHoldTheBoundUp) {
  // Check 0 is off by 5 × the tolerance (what a start leaves in its first
  // window), every later check the same: the lags that reach back to check
  // 0 bound that change by their ρ, the shorter ones show nothing left, and
  // the run stops at the third check after it (judged against the second,
  // which was judged against the first) instead of waiting until every lag
  // has passed check 0.
  const Outcome o = feed(quarter_lag_setup(), [](double t) { return t < 1.1 ? 1.005 : 1.0; });
  ASSERT_TRUE(o.stop.on_evidence);
  EXPECT_DOUBLE_EQ(o.stop.bound_time, 1.75);
  EXPECT_LE(o.stop.bound[0], 1e-3);
}

TEST(SteadyMonitor, NoCheckPassesBeforeAReflectedWaveCanHaveComeBack) {
  // Steady from the first check: with SteadyChecks::earliest_pass at 3 s (a
  // graded beam's junction return and a lag) the checks before are judged
  // and none passes; the first at or after it does.
  FemSetup s = quarter_lag_setup();
  s.checks.earliest_pass = 3.0;
  const Outcome o = feed(s, [](double) { return 1.0; });
  ASSERT_TRUE(o.stop.on_evidence);
  EXPECT_DOUBLE_EQ(o.stop.bound_time, 3.0);
  EXPECT_GT(o.stop.checks, 4);  // judged, not passed, before it
}
