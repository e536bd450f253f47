#include "time_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tbeam/core/error.hpp"

namespace tbeam::fem::planning {

Decided<double> travel_time(const FemOptions& o, const Model& md, const MovingLoad& L) {
  if (!std::isnan(o.travel)) {
    if (!(L.v > 0))
      throw InputError(keys::kFemTravel,
                       "needs load.v > 0 (give the time through fem.ramp and defaults)");
    return {o.travel / L.v, {}};
  }
  Decided<double> d;
  const double sigma = md.cd / (2 * md.m);
  double t_travel;
  if (sigma > 0) {
    t_travel = std::log(1.0 / kDecayLevel) / sigma;
  } else {
    t_travel = 2.0;
    d.log.warn(keys::kFemTravel,
               "no foundation damping: transients do not decay; travel fixed at 2 s of load time");
  }
  if (L.v > 0) t_travel = std::max(t_travel, (-o.x1_min) / L.v);
  d.log.note(keys::kFemTravel,
             fmt::format("travel = {:.4g} s = ln(1e{})/(c_d/2m){}", t_travel,
                         std::lround(-std::log10(kDecayLevel)),
                         L.v > 0 ? fmt::format(" ({:.4g} m)", t_travel * L.v) : ""));
  d.value = t_travel;
  return d;
}

Decided<Sampling> sampling(const FemOptions& o, const MovingLoad& L, double hn, double T) {
  Decided<Sampling> d;
  int spp = o.samples_per_period;
  if (spp == 0) {
    spp = 32;
    // 16 per crossing: a sampling synchronous with node crossing only aliases
    // ripple harmonics ≥ 16 of the crossing frequency, which are negligible.
    if (T > 0 && L.v > 0) spp = std::max(spp, static_cast<int>(std::ceil(16.0 * T * L.v / hn)));
    spp = std::min(spp, 4096);
    d.log.note(keys::kFemSamplesPerPeriod,
               fmt::format("fem.samples_per_period = {}: at least 16 per element crossing", spp));
  }
  Sampling& s = d.value;
  s.samples_per_period = spp;
  s.samples = o.periods * spp;
  s.window_time = T > 0 ? o.periods * T : (L.v > 0 ? 4.0 * hn / L.v : 0.0);
  s.sample_dt = s.window_time > 0 ? s.window_time / s.samples : 0.0;
  return d;
}

// Near a resonance the response is sensitive to frequency errors by ~1/ξ, and
// Newmark's period error grows like (ω dt)²: (ω dt)²/ξ is kept fixed below
// ξ = 0.1. The crossing criterion is not scaled: the sampling step (16 per
// crossing, which the run takes whenever it is finer) already keeps the phase
// error of any resolved wave small (docs/fem.md, "Travel, sampling and step").
Decided<double> automatic_step(const Model& md, const MovingLoad& L, double hn, double T) {
  Decided<double> d;
  const double damping_factor = std::sqrt(std::clamp(md.xi() / 0.1, 0.05, 1.0));
  double target = 1e300;
  if (T > 0) target = std::min(target, T / 64 * damping_factor);
  if (L.v > 0) target = std::min(target, hn / (4 * L.v));
  if (target > 1e299) target = 1e-3 * damping_factor;
  if (damping_factor < 1.0)
    d.log.note(keys::kFemDt,
               fmt::format("Newmark's T/64 scaled by sqrt(xi/0.1) = {:.3g} for the low "
                           "damping",
                           damping_factor));
  if (md.xi() < 0.005)
    d.log.warn(keys::kFemDt,
               "damping ratio below 0.005: the response near resonance is sensitive to the time "
               "step; check convergence in fem.dt");
  d.value = target;
  return d;
}

Decided<double> phase_limited_step(const MovingLoad& L, const Scales& c, double dt) {
  if (!(L.v > 0) || !(c.pmax > 0)) return {dt, {}};
  const double limit = kPhasePerStep / (c.pmax * L.v);
  if (!(limit < dt)) return {dt, {}};
  Decided<double> d{limit, {}};
  d.log.note(keys::kFemDt,
             fmt::format("Newmark's step {:.4g} s: max|p| v dt = {:g} for the element of order > "
                         "1 (the shortest wave's phase per step)",
                         limit, kPhasePerStep));
  return d;
}

Decided<double> time_step(const FemOptions& o, const Model& md, const MovingLoad& L,
                          const Scales& c, int order, double hn, double T) {
  if (!std::isnan(o.dt)) return {o.dt, {}};
  Decided<double> d = automatic_step(md, L, hn, T);
  if (order > 1) d.value = take(phase_limited_step(L, c, d.value), d.log);
  return d;
}

// The steady state inherits the time error of the travel's last decay time, so
// the step is the run's, not only the sampling's. The automatic step is not
// made coarser than the samples.
Decided<TimeGrid> time_grid(const FemOptions& o, double dt, double t_travel, const Sampling& s) {
  Decided<TimeGrid> d;
  const bool interpolated = !std::isnan(o.dt) && s.sample_dt > 0 && dt > s.sample_dt * (1 + 1e-9);
  if (interpolated && o.integrator == Integrator::newmark)
    d.log.note(keys::kFemDt,
               fmt::format("fem.dt = {:.4g} s is coarser than the sample spacing {:.4g} s: "
                           "Newmark interpolates the samples (cubic Hermite)",
                           dt, s.sample_dt));
  else if (!interpolated && s.sample_dt > 0)
    dt = s.sample_dt / std::ceil(s.sample_dt / dt - 1e-9);
  TimeGrid& g = d.value;
  g.t_sample = std::ceil(t_travel / dt - 1e-9) * dt;
  g.t_end = g.t_sample + (s.samples - 1) * s.sample_dt;
  g.dt = dt;
  return d;
}

double ramp_time(const FemOptions& o, double t_travel) {
  return std::isnan(o.ramp) ? std::max(0.25 * t_travel, 1e-9) : o.ramp;
}

Decided<StopRule> stop_rule(const FemOptions& o, const Model& md, const Sampling& s) {
  const bool histories = !o.history_x.empty() || !o.history_x1.empty();
  if (o.stop == StopRule::evidence && histories)
    throw InputError(keys::kFemStop,
                     "\"evidence\" ends the run early, and the histories asked for would end "
                     "with it: allowed with histories: \"planned\" or \"auto\"");
  if (o.stop == StopRule::planned) return {StopRule::planned, {}};
  if (o.stop == StopRule::automatic && (!std::isnan(o.travel) || histories)) {
    Decided<StopRule> d{StopRule::planned, {}};
    d.log.note(keys::kFemStop, fmt::format("fem.stop = \"planned\" (auto): {} given",
                                           histories ? "histories" : "fem.travel"));
    return d;
  }
  Decided<StopRule> d{StopRule::evidence, {}};
  if (!(md.cd > 0) || !(s.sample_dt > 0)) {
    d.value = StopRule::planned;
    d.log.note(keys::kFemStop, !(md.cd > 0)
                                   ? "fem.stop = \"planned\": an undamped transient gives no decay "
                                     "to judge it by"
                                   : "fem.stop = \"planned\": a load at rest with omega = 0 has no "
                                     "windows to compare");
  }
  return d;
}

Decided<Start> start_rule(const FemOptions& o, StopRule stop) {
  Start start = o.start;
  if (start == Start::automatic)
    start = stop == StopRule::evidence && std::isnan(o.ramp) ? Start::moving_frame : Start::rest;
  if (start == Start::moving_frame && !std::isnan(o.ramp))
    throw InputError(keys::kFemRamp,
                     "the moving-frame start (fem.start) starts under the full load: a ramp has "
                     "nothing to do; allowed with fem.ramp: fem.start = \"rest\"");
  Decided<Start> d{start, {}};
  if (start == Start::moving_frame)
    d.log.note(keys::kFemStart,
               fmt::format("fem.start = \"moving_frame\"{}: from the FE model's own "
                           "moving-frame steady state, under the full load",
                           o.start == Start::automatic ? " (auto)" : ""));
  return d;
}

namespace {

/// Check starts from `first` to `last`, on the grid of `unit` steps (a sample
/// spacing) and no less than `spacing` apart: windows never overlap, whatever
/// the rounding, and every window's samples stand at the same phases of the
/// samples' grid; where the sampling is synchronous with the node crossing
/// (16 per crossing, a window of whole crossings) also of the crossing.
std::vector<double> check_starts(double first, double last, double spacing, double dt, double unit,
                                 std::size_t most) {
  const double steps = unit * std::ceil(spacing / (unit * dt) - 1e-9);
  const double start = unit * std::ceil(first / (unit * dt) - 1e-9);
  std::vector<double> starts;
  for (double k = 0; starts.size() < most; ++k) {
    const double t = (start + k * steps) * dt;
    if (t > last + 1e-9 * dt) break;
    starts.push_back(t);
  }
  return starts;
}

/// The checks' times for a lag of `lag` [s]: kChecksPerLag per lag, at least
/// kMinCheckSpacing windows and a sample apart; the spacing chosen.
/// `k.starts` empty: too few to judge (a stop needs a check judged against one
/// that was judged itself: three checks; steady_monitor.hpp).
double schedule_checks(SteadyChecks& k, double first, double last, double lag, double dt,
                       double unit, int samples) {
  const auto most = static_cast<std::size_t>(
      std::min<double>(kMaxSteadyChecks, kMaxCheckOutputs / (2.0 * std::max(samples, 1))));
  double spacing = std::max(least_check_spacing(k, unit * dt),
                            (last - first) / static_cast<double>(std::max<std::size_t>(most, 1)));
  k.starts = check_starts(first, last, spacing, dt, unit, most);
  spacing = k.starts.size() > 1 ? k.starts[1] - k.starts[0] : spacing;
  // the longest lag judged, in checks: the transient falls by kSteadyLagDecay over it
  k.lag = std::max(1, static_cast<int>(std::ceil(lag / spacing - 1e-9)));
  // a check that may pass, with two before it
  if (k.starts.size() < 3 || k.starts.back() < k.earliest_pass) k.starts.clear();
  return spacing;
}

}  // namespace

std::vector<std::size_t> checked_points(const std::vector<double>& x1, double exclude,
                                        double spacing, const std::vector<double>& offsets) {
  // Which gap between loads x lies in (the count of loads behind it).
  const auto gap = [&](double x) {
    return std::count_if(offsets.begin(), offsets.end(), [&](double o) { return o < x; });
  };
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < x1.size(); ++j) {
    if (std::any_of(offsets.begin(), offsets.end(),
                    [&](double o) { return std::abs(x1[j] - o) < exclude; }))
      continue;
    if (out.empty() || x1[j] - x1[out.back()] >= spacing * (1 - 1e-9) ||
        gap(x1[j]) != gap(x1[out.back()]))  // past a load the spacing starts afresh
      out.push_back(j);
  }
  return out;
}

double steady_lag(const SteadyChecks& k) {
  return std::log(1.0 / kSteadyLagDecay) / k.decay_rate;
}

double least_check_spacing(const SteadyChecks& k, double sample_step) {
  return std::max(steady_lag(k) / kChecksPerLag, kMinCheckSpacing * k.window + sample_step);
}

double junction_return(const Model& md, double v, double distance) {
  const double c =
      md.J > 0 ? std::max(md.bar_speed(), md.shear_wave_speed()) : md.shear_wave_speed();
  if (!(c > v)) return std::numeric_limits<double>::infinity();
  return distance / (c + v) + distance / (c - v);
}

Decided<SteadyChecks> steady_checks(const FemOptions& o, const Model& md, const MovingLoad& L,
                                    const Scales& c, const Sampling& s, const TimeGrid& g,
                                    double ramp, double h, const std::vector<double>& offsets,
                                    double junction) {
  Decided<SteadyChecks> d;
  SteadyChecks& k = d.value;
  k.tol = std::isnan(o.steady_tol) ? kDefaultSteadyTol : o.steady_tol;
  k.window = s.samples * s.sample_dt;
  k.decay_rate = md.cd / (2 * md.m) * md.m / (md.m + md.J * c.pmax * c.pmax);
  k.point_spacing = 2 * M_PI / (kSteadyCheckPointsPerWave * c.pmax);
  k.points = checked_points(window_points(o), kSteadyCheckExclude * h, k.point_spacing, offsets);
  if (k.points.empty()) {
    d.log.note(keys::kFemStop,
               "fem.stop = \"planned\": no window point is far enough from the "
               "load to check");
    return d;
  }
  const double lag = steady_lag(k);
  // What the start sends towards a graded beam's junction comes back
  // (waves the coarse zone cannot carry are reflected there): the checks
  // see it arrive, and a lag more shows its decay, before a stop.
  if (junction > 0) k.earliest_pass = junction_return(md, L.v, junction) + lag;
  // From rest the wake behind the load forms as the load passes: the checks
  // wait until the window's rear edge is over ground it has crossed. A
  // moving-frame start has the wake in it (ramp 0); one step in at the
  // earliest (an output is after the run's start).
  const double first = ramp == 0.0 ? g.dt : std::max(ramp, L.v > 0 ? -o.x1_min / L.v : 0.0);
  const double last = g.t_sample - 2 * k.window;  // a check and its final window before the plan's
  // the samples' spacing in steps (1 when the samples are interpolated between steps)
  const double unit = std::max(1.0, std::round(s.sample_dt / g.dt));
  const double spacing = schedule_checks(k, first, last, lag, g.dt, unit, s.samples);
  if (k.starts.empty()) {
    d.log.note(keys::kFemStop,
               k.earliest_pass > 0
                   ? fmt::format("fem.stop = \"planned\": the travel holds too few checks after "
                                 "{:.4g} s, when a start-up wave reflected at the junction has "
                                 "come back and a lag passed",
                                 k.earliest_pass)
                   : std::string("fem.stop = \"planned\": the travel holds too few checks"));
    return d;
  }
  if (k.earliest_pass > 0)
    d.log.note(keys::kFemStop,
               fmt::format("no stop before {:.4g} s: a start-up wave reflected at the junction, "
                           "{:.4g} m behind the window, is back by {:.4g} s at the beam's "
                           "fastest wave speed, and a lag more shows its decay",
                           k.earliest_pass, junction, k.earliest_pass - lag));
  d.log.note(
      keys::kFemStop,
      fmt::format("fem.stop = \"evidence\"{}: {} checks of the window every {:.4g} s "
                  "from {:.4g} s, each against the {} before it (up to {:.4g} s, over "
                  "which the transient falls by >= {:.3g} at {:.4g} 1/s); stop when what "
                  "is left is below fem.steady_tol = {:g}",
                  o.stop == StopRule::automatic ? " (auto)" : "", k.starts.size(), spacing,
                  k.starts.front(), k.lag == 1 ? std::string("one") : fmt::format("{}", k.lag),
                  k.lag * spacing, std::exp(k.decay_rate * k.lag * spacing), k.decay_rate, k.tol));
  return d;
}

std::vector<double> output_times(const FemOptions& o, const FemSetup& s) {
  const int nsamples = o.periods * s.samples_per_period;
  std::vector<double> outputs;
  const double step_out = s.sample_dt > 0 ? s.sample_dt : s.dt;
  if (!o.history_x.empty() || !o.history_x1.empty()) {
    // on the travel step grid (Newmark observes only at its steps)
    const long stride = std::max(1L, std::lround(step_out / s.dt));
    for (long k = stride; static_cast<double>(k) * s.dt < s.t_sample - 1e-9 * s.dt; k += stride)
      outputs.push_back(static_cast<double>(k) * s.dt);
  }
  // The stop on evidence's checks, each a window and the final window after it.
  for (double t0 : s.checks.starts)
    for (int k = 0; k < 2 * nsamples; ++k) outputs.push_back(t0 + k * s.sample_dt);
  for (int k = 0; k < nsamples; ++k) {
    // On the Newmark grid when dt ≤ sample_dt (the plan makes t_sample and
    // sample_dt whole numbers of steps); interpolated by Newmark otherwise.
    outputs.push_back(s.sample_dt > 0 ? s.t_sample + k * s.sample_dt : s.t_sample);
    if (s.sample_dt == 0) break;
  }
  // A check's final window is the next check's window a sample later: the
  // times they share (on the same sample grid) are one output, ascending.
  std::sort(outputs.begin(), outputs.end());
  const double same = 1e-6 * std::min(s.dt, s.sample_dt > 0 ? s.sample_dt : s.dt);
  outputs.erase(std::unique(outputs.begin(), outputs.end(),
                            [same](double a, double b) { return b - a < same; }),
                outputs.end());
  return outputs;
}

}  // namespace tbeam::fem::planning
