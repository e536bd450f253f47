#include "limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tbeam/core/error.hpp"
#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/range.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem {

void check(const FemOptions& o) {
  options_table().check(o);
  if (!(o.x1_max > o.x1_min))
    throw InputError(keys::kFemX1Max, "the x1 window [x1_min, x1_max] must have positive length");
  // x1 = 0 must be a grid point: the gate's away window and the functional Re Φ(0)
  // are placed around it.
  const double k0 = -o.x1_min / o.dx1;
  if (!(std::abs(k0 - std::round(k0)) <= 1e-9 * std::max(1.0, k0)))
    throw InputError(keys::kFemDx1,
                     fmt::format("{} m does not put a window point at x1 = 0: fem.x1_min "
                                 "= {} m must be a whole number of steps",
                                 o.dx1, o.x1_min));
  const double points = std::floor((o.x1_max - o.x1_min) / o.dx1 + 1e-9) + 1.0;
  if (!(points >= 5))
    throw InputError(keys::kFemDx1,
                     fmt::format("{} m leaves {} window points; allowed range (0, {:.6g}] "
                                 "m (at least 5 points)",
                                 o.dx1, points, (o.x1_max - o.x1_min) / 4));
  if (!(points <= kMaxWindowPoints))
    throw InputError(
        keys::kFemDx1,
        fmt::format("{} m gives {:.3g} window points, more than {:g} (every sample evaluates every "
                    "point): allowed range [{:.6g}, inf) m for the window [{}, {}] m",
                    o.dx1, points, kMaxWindowPoints, (o.x1_max - o.x1_min) / (kMaxWindowPoints - 1),
                    o.x1_min, o.x1_max));
}

std::vector<double> window_points(const FemOptions& o) {
  check(o);
  return decimal_grid(o.x1_min, o.x1_max, o.dx1);
}

namespace planning {

namespace {

/// The key that makes a counted step count too long, when no fem.dt is given
/// in range: the fitted window, fem.travel, fem.h, the window's rear edge, or
/// the damping (the automatic travel follows it).
[[noreturn]] void refuse_step_count(const FemOptions& o, const Model& md, double v,
                                    const std::string& what, double t_travel, double t_window,
                                    double T) {
  if (t_window > t_travel)  // the fit over fem.periods load periods is what is long
    throw InputError(std::isnan(o.dt) ? keys::kLoadOmega : keys::kFemPeriods,
                     fmt::format("{}: fem.periods = {} periods of 2π/ω = {:.6g} s are too long to "
                                 "sample (a larger omega, or fewer fem.periods)",
                                 what, o.periods, T));
  if (!std::isnan(o.travel))
    throw InputError(keys::kFemTravel, fmt::format("{}: shorten fem.travel", what));
  // The automatic step is h/(4v) (or T/64) scaled by the damping: a small fem.h
  // is what makes the steps many when dt is set by the element crossing.
  const bool crossing_limited = v > 0 && (T == 0 || o.h / (4 * v) < T / 64);
  if (!std::isnan(o.h) && crossing_limited)
    throw InputError(keys::kFemH,
                     fmt::format("{}: the automatic step follows fem.h = {} m (a quarter "
                                 "element crossing); coarsen fem.h or give fem.dt",
                                 what, o.h));
  // The travel is at least the time to carry the rear window edge past the start.
  if (v > 0 && -o.x1_min / v >= t_travel * (1 - 1e-12))
    throw InputError(keys::kFemX1Min, fmt::format("{}: the travel carries the rear window edge "
                                                  "fem.x1_min = {} m past the start",
                                                  what, o.x1_min));
  throw InputError(keys::kFoundationXi,
                   fmt::format("{}: the automatic travel ln(1e4)/(c_d/2m) follows the damping "
                               "ratio {:.3g} (give fem.travel, or more damping)",
                               what, md.xi()));
}

}  // namespace

void check_time_step(const FemOptions& o, const Model& md, double v, double dt, double t_travel,
                     double t_window, double T) {
  double dt_max = t_travel / 10.0;
  if (T > 0) dt_max = std::min(dt_max, T / 2.0);
  const double dt_min = (t_travel + t_window) / kMaxSteps;
  if (!std::isnan(o.dt) && !(o.dt <= dt_max))
    throw InputError(keys::kFemDt,
                     fmt::format("{} s is too coarse; allowed range [{:.6g}, {:.6g}] s (at "
                                 "least 10 steps before sampling and 2 per load period)",
                                 o.dt, dt_min, dt_max));
  const double steps = (t_travel + t_window) / dt;
  const bool counts = !std::isnan(o.dt) || o.integrator == Integrator::newmark;
  if (!counts || steps <= kMaxSteps) return;
  const std::string what = fmt::format(
      "{:.3g} steps of {:.6g} s (travel {:.6g} s + fitted window {:.6g} s), more than the cap {:g}",
      steps, dt, t_travel, t_window, kMaxSteps);
  if (!std::isnan(o.dt) && dt_min <= dt_max)
    throw InputError(keys::kFemDt,
                     fmt::format("{}; allowed range [{:.6g}, {:.6g}] s", what, dt_min, dt_max));
  refuse_step_count(o, md, v, what, t_travel, t_window, T);
}

void check_ramp_and_export(const FemOptions& o, double hn, int samples, double t_sample) {
  if (!std::isnan(o.ramp) && !(o.ramp <= t_sample))
    throw InputError(keys::kFemRamp,
                     fmt::format("{} s is out of range: the ramp must end before sampling starts; "
                                 "allowed range (0, {:.6g}] s",
                                 o.ramp, t_sample));
  if (!o.export_history) return;
  const double rows = samples * ((o.x1_max - o.x1_min) / hn + 9.0);
  if (!(rows <= kMaxExportRows))
    throw InputError(keys::kFemPeriods,
                     fmt::format("the exported history would have {:.3g} rows (periods × "
                                 "samples_per_period × window nodes), more than {:g}: lower "
                                 "fem.periods or fem.samples_per_period, or narrow the window",
                                 rows, kMaxExportRows));
}

void check_size_and_work(const FemOptions& o, double elements, double length,
                         const BeamLayout& layout, double t_end, double dt,
                         const std::string& not_capped) {
  const double h = layout.h;
  if (!(elements * layout.element_order <= kMaxElements)) {  // node spacings: the memory
    const char* key = !std::isnan(o.h)        ? keys::kFemH
                      : !std::isnan(o.length) ? keys::kFemLength
                      : !std::isnan(o.travel) ? keys::kFemTravel
                                              : keys::kFemH;
    throw InputError(
        key, fmt::format("the planned beam has {:.4g} elements ({:.6g} m of h = {:.4g} m), more "
                         "than the cap {:g} (~{:.0f} GB): coarsen fem.h, shorten fem.travel or "
                         "fem.length{}",
                         elements, length, h, kMaxElements, kMaxElements * 2 * 0.5e-6,
                         std::isnan(o.h) ? " (the automatic h and travel follow the case's wave "
                                           "numbers and damping)"
                                         : ""));
  }
  const double dofs = 2.0 * static_cast<double>(layout_nodes(layout));
  const double work = dofs * (t_end / dt);
  if (!(work <= o.work_limit))
    throw InputError(
        keys::kFemWorkLimit,
        fmt::format("the run would take {:.3g} DOF-steps ({:.0f} DOFs × {:.3g} steps of {:.4g} s), "
                    "more than fem.work_limit = {:g} (~{:.0f} min at the measured 15-50 ns per "
                    "DOF-step){}: raise fem.work_limit to run it, or coarsen fem.h / shorten the "
                    "travel",
                    work, dofs, t_end / dt, dt, o.work_limit, o.work_limit * 30e-9 / 60.0,
                    not_capped.empty() ? "" : "; " + not_capped));
}

}  // namespace planning
}  // namespace tbeam::fem
