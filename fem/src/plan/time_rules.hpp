// fem/src/plan/time_rules.hpp — the time rules: the travel before sampling, the
// sampling of the fitted window, the step and the grid that holds them, the
// output times (docs/fem.md, "Travel, sampling and step").
#pragma once

#include <vector>

#include "decided.hpp"
#include "scales.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/fem/options.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem::planning {

/// The time run before sampling [s]: transients, decaying like e^{−σt},
/// σ = c_d/2m, fall to kDecayLevel, and the rear window edge has entered the
/// beam (noted; with no damping 2 s, warned); or fem.travel / v.
Decided<double> travel_time(const FemOptions& o, const Model& md, const MovingLoad& L);

/// The samples of the fitted window.
struct Sampling {
  int samples_per_period = 0;  ///< fem.samples_per_period, or max(32, 16 per crossing) ≤ 4096
  int samples = 0;             ///< fem.periods × samples_per_period
  double window_time = 0.0;    ///< fem.periods load periods, or 4 node crossings at ω = 0 [s]
  double sample_dt = 0.0;      ///< window_time / samples; 0 for a load at rest at ω = 0 [s]
};

/// The sampling for node spacing hn and load period T (0: ω = 0); the
/// automatic samples per period noted.
Decided<Sampling> sampling(const FemOptions& o, const MovingLoad& L, double hn, double T);

/// Newmark's automatic step: ≥ 64 steps per load period, scaled down by
/// sqrt(ξ/0.1) within [sqrt(0.05), 1] at low damping (noted), and ≥ 4 per node
/// crossing; ξ < 0.005 is warned of.
Decided<double> automatic_step(const Model& md, const MovingLoad& L, double hn, double T);

/// Orders ≥ 2: `dt`, or less, so that max|p| v dt ≤ kPhasePerStep (noted).
Decided<double> phase_limited_step(const MovingLoad& L, const Scales& c, double dt);

/// The step asked for: fem.dt, or the automatic step, phase-limited for
/// elements of order ≥ 2.
Decided<double> time_step(const FemOptions& o, const Model& md, const MovingLoad& L,
                          const Scales& c, int order, double hn, double T);

/// The run's time grid.
struct TimeGrid {
  double dt = 0.0;        ///< the step [s]
  double t_sample = 0.0;  ///< sampling starts, a whole number of steps [s]
  double t_end = 0.0;     ///< the last sample [s]
};

/// One step for the whole run, a whole number of steps per sample (a given
/// fem.dt coarser than the samples is kept: Newmark interpolates them, noted);
/// the travel rounded up to whole steps so that samples lie on the grid.
Decided<TimeGrid> time_grid(const FemOptions& o, double dt, double t_travel, const Sampling& s);

/// The load's ramp [s]: fem.ramp, or a quarter of the travel.
double ramp_time(const FemOptions& o, double t_travel);

/// fem.stop resolved: "auto" is evidence unless fem.travel or histories are
/// given; evidence needs a damped foundation and a moving or oscillating
/// load (noted when it falls back to the planned end).
Decided<StopRule> stop_rule(const FemOptions& o, const Model& md, const Sampling& s);

/// fem.start resolved: "auto" is the moving-frame start when the run stops
/// on evidence and no fem.ramp is given, from rest otherwise (noted);
/// fem.ramp with the moving-frame start is refused (it starts under the full
/// load).
Decided<Start> start_rule(const FemOptions& o, StopRule stop);

/// The checks of the stop on evidence, from the ramp's end (and the rear
/// window edge's entry) to the planned final window, kChecksPerLag per lag
/// ln(1/kSteadyLagDecay)/σ and at least kMinCheckSpacing windows apart (a
/// whole number of steps; at most kMaxSteadyChecks, kMaxCheckOutputs samples),
/// on the checked_points; σ = c_d/(2m)
/// scaled by m/(m + J max|p|²), the share of a wave's kinetic energy the
/// dashpot acts on (noted). Empty when fewer than 3 checks fit (a stop needs
/// a check judged against one that was judged itself).
/// `offsets`: the loads' moving-frame positions (a train; {0} one load);
/// `junction`: a graded beam's junction, its distance [m] behind the
/// window's rear edge (or the rearmost load), 0 for none: no check passes
/// before junction_return() of it and a lag more.
Decided<SteadyChecks> steady_checks(const FemOptions& o, const Model& md, const MovingLoad& L,
                                    const Scales& c, const Sampling& s, const TimeGrid& g,
                                    double ramp, double h, const std::vector<double>& offsets,
                                    double junction = 0.0);

/// The lag [s] over which the transient falls by kSteadyLagDecay at k.decay_rate.
double steady_lag(const SteadyChecks& k);
/// The checks' least spacing [s]: kChecksPerLag per lag ln(1/kSteadyLagDecay)/σ
/// (k.decay_rate), or a fitted window (k.window) and one sample step, the longer.
double least_check_spacing(const SteadyChecks& k, double sample_step);

/// The time [s] a wave from the window's rear edge takes to reach a
/// reflector `distance` [m] behind it and come back at the beam's fastest
/// wave speed c (√(EI/J) or √((k'AG − N)/m), the larger; the second for
/// J = 0): d/(c + v) + d/(c − v); infinite when c ≤ v (it never returns).
double junction_return(const Model& md, double v, double distance);

/// The window points `x1` at least `exclude` from every load (at `offsets`),
/// each the first at least `spacing` beyond the one before between the same
/// two loads.
std::vector<std::size_t> checked_points(const std::vector<double>& x1, double exclude,
                                        double spacing, const std::vector<double>& offsets = {0.0});

/// The run's output times, strictly ascending: the samples (each check's
/// window and the final window after it, which the next check's window
/// overlaps, and the planned final window), and the whole run on the
/// travel's step grid when histories are asked for.
std::vector<double> output_times(const FemOptions& o, const FemSetup& s);

}  // namespace tbeam::fem::planning
