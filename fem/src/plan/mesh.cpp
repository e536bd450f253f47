#include "mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tbeam/core/error.hpp"
#include "tbeam/fem/plan.hpp"

namespace tbeam::fem::planning {

double elements_per_wave(const FemOptions& o, int order) {
  if (!std::isnan(o.elements_per_wave)) return o.elements_per_wave;
  return order == 1 ? kElementsPerWave : kNodeSpacingsPerWave;
}

double automatic_h(const FemOptions& o, const Scales& c, double pmax) {
  return std::min(0.1, 2 * M_PI / (elements_per_wave(o) * c.speed_factor * pmax));
}

double automatic_h_higher_order(const FemOptions& o, const Scales& c, int order) {
  const double factor = std::pow(c.speed_factor, kHigherOrderSpeedExponent);
  return order * std::min(0.1, 2 * M_PI / (elements_per_wave(o, order) * factor * c.pmax));
}

Decided<int> element_order(const FemOptions& o, const Scales& c) {
  if (o.element_order > 0) return {o.element_order, {}};
  if (!(c.beta > kOrderAnchor)) return {1, {}};
  Decided<int> d{2, {}};
  d.log.note(
      keys::kFemElementOrder,
      fmt::format("fem.element_order = 2 (auto): v/c_shear = {:.3g} > {:g}, where the "
                  "two-node element's h^2 error grows; the three-node element's falls as h^4",
                  c.beta, kOrderAnchor));
  return d;
}

namespace {

/// The automatic h of `order` and the note that says how it was chosen.
Decided<double> automatic_element_size(const FemOptions& o, const Scales& c, int order) {
  Decided<double> d;
  if (order > 1) {
    const double h = d.value = automatic_h_higher_order(o, c, order);
    d.log.note(keys::kFemH,
               fmt::format("fem.h = {:.4g} m: {} node spacings of 2π/({:.4g} max|p|), max|p| = "
                           "{:.4g} 1/m{}",
                           h, order, 2 * M_PI / (h / order * c.pmax), c.pmax,
                           c.speed_factor > 1
                               ? fmt::format(" (× {:.3g}^{:g} for the speed, v/c_shear = {:.3g})",
                                             c.speed_factor, kHigherOrderSpeedExponent, c.beta)
                               : ""));
    return d;
  }
  const double per_wave = elements_per_wave(o) * c.speed_factor;
  const double h = d.value = automatic_h(o, c, c.pmax);
  d.log.note(keys::kFemH,
             fmt::format(
                 "fem.h = {:.4g} m: 2π/({:.4g} max|p|), max|p| = {:.4g} 1/m{}", h, per_wave, c.pmax,
                 c.speed_factor > 1 ? fmt::format(" ({:g} elements per wave × {:.3g} for the "
                                                  "speed, v/c_shear = {:.3g})",
                                                  elements_per_wave(o), c.speed_factor, c.beta)
                                    : ""));
  return d;
}

}  // namespace

Decided<double> whole_crossings(double h, double window_travel) {
  const double crossings = window_travel / h;
  // whole already, to round-off: unchanged (never coarser)
  if (!(crossings >= 1.0) || std::abs(crossings - std::round(crossings)) <= 1e-9 * crossings)
    return {h, {}};
  const double whole = std::ceil(crossings);
  if (whole / crossings > kMaxCrossingRefinement) return {h, {}};
  Decided<double> d{window_travel / whole, {}};
  d.log.note(keys::kFemH, fmt::format("fem.h = {:.6g} m: made finer by {:.4g} for {:g} whole "
                                      "element crossings per fitted window",
                                      d.value, h / d.value, whole));
  return d;
}

Decided<double> element_size(const FemOptions& o, const Scales& c, int order,
                             double window_travel) {
  Decided<double> d{o.h, {}};
  if (std::isnan(o.h)) {
    d = automatic_element_size(o, c, order);
    d.value = take(whole_crossings(d.value, window_travel), d.log);
  }
  const double h = d.value;
  if (!(h <= 0.5 * (o.x1_max - o.x1_min)))
    throw InputError(keys::kFemH, fmt::format("{} m is too coarse for the x1 window [{}, {}] m", h,
                                              o.x1_min, o.x1_max));
  // Fewer than 4 elements per shortest wave cannot represent it at all; fewer
  // than 10 gives errors of several per cent (the element converges at O(h²)).
  // (In node spacings h/p for an element of order p.)
  const double shortest = 2 * M_PI / c.pmax;
  if (h / order > shortest / 4)
    throw InputError(
        keys::kFemH,
        fmt::format("{} m is too coarse: the shortest wave of this case is {:.4g} m long "
                    "(allowed range (0, {:.4g}] m, 4 node spacings per wave)",
                    h, shortest, order * shortest / 4));
  if (order == 1 && h > shortest / 10)
    d.log.warn(keys::kFemH,
               fmt::format("fem.h = {} m resolves the shortest wave ({:.4g} m) with fewer than 10 "
                           "elements: expect errors of several per cent",
                           h, shortest));
  return d;
}

namespace {

/// fem.domain, with "auto" resolved: moving unless the load stands still,
/// fixed-point histories are asked for, or fem.length is given; "moving"
/// refused where it cannot apply.
Domain resolved_domain(const FemOptions& o, const MovingLoad& L) {
  Domain d = o.domain;
  if (d == Domain::automatic)
    d = L.v > 0 && o.history_x.empty() && std::isnan(o.length) ? Domain::moving : Domain::fixed;
  if (d != Domain::moving) return d;
  if (!(L.v > 0))
    throw InputError(keys::kFemDomain,
                     "\"moving\" follows the load and needs load.v > 0; "
                     "allowed: \"fixed\" or \"auto\"");
  if (!o.history_x.empty())
    throw InputError(keys::kFemDomain,
                     "\"moving\" drops the beam behind the load, so fixed points (--history-x) "
                     "leave it; allowed with --history-x: \"fixed\" or \"auto\"");
  if (!std::isnan(o.length))
    throw InputError(keys::kFemLength,
                     "sets the length of a fixed beam; with fem.domain = "
                     "\"moving\" the length follows from the window");
  return d;
}

}  // namespace

Decided<int> domain_shift(const FemOptions& o, const MovingLoad& L, double h, double run,
                          int coarse) {
  Decided<int> d{0, {}};
  const char* automatic = o.domain == Domain::automatic ? " (auto)" : "";
  if (resolved_domain(o, L) == Domain::fixed) {
    d.log.note(keys::kFemDomain,
               fmt::format("fem.domain = \"fixed\"{}: one beam the load crosses", automatic));
    return d;
  }
  // Newmark shifts by one element at the first step past each crossing: no
  // cost but a copy. IDA restarts after each shift (order 1, its last step
  // size), so it shifts by kIdaShiftElements at once.
  // A graded beam shifts by whole coarse elements (coarse of h).
  const int base = o.integrator == Integrator::newmark ? 1 : kIdaShiftElements;
  const int chunk = coarse * ((base + coarse - 1) / coarse);
  if (chunk >= std::ceil(run / h)) {
    d.log.note(keys::kFemDomain,
               fmt::format("fem.domain = \"fixed\"{}: the load runs {:.4g} m, not more than one "
                           "shift of {} elements",
                           o.domain == Domain::automatic ? " (auto)" : " (\"moving\" asked for)",
                           run, chunk));
    return d;
  }
  d.value = chunk;
  d.log.note(keys::kFemDomain,
             fmt::format("fem.domain = \"moving\"{}: the beam follows the load, {} "
                         "element{} dropped behind and added ahead every {:.4g} m",
                         automatic, chunk, chunk == 1 ? "" : "s", chunk * h));
  return d;
}

Grading graded_zone(const FemOptions& o, const Scales& c, double h, double x_start) {
  Grading g;
  // The automatic factor follows the case, not a given fem.h (a convergence
  // study in fem.h refines both zones alike).
  if (o.coarse_factor > 0) {
    g.factor = o.coarse_factor;
  } else {
    const double ratio = automatic_h(o, c, c.pmax_rear) / automatic_h(o, c, c.pmax);
    g.factor = std::clamp(static_cast<int>(std::floor(ratio + 1e-9)), 1, 64);
  }
  // A shift turns `factor` fine elements at the junction into one coarse one;
  // what of that disturbance reaches the load travels as the front's waves,
  // decaying forward at least at the front's slowest rate.
  if (g.factor <= 1) return g;
  const double hc = g.factor * h;
  if (!(c.decay_front > 1e-9)) return g;
  const double margin =
      std::max({std::log(1.0 / kJunctionAttenuation) / c.decay_front, kJunctionMinMargin, 10 * hc});
  const double junction = x_start + o.x1_min - margin;
  g.length = junction >= 10 * hc ? std::floor(junction / hc) * hc : 0.0;
  return g;
}

Decided<Grading> grading(const FemOptions& o, const Grading& zone, bool moving, double h,
                         double x_start) {
  if (!(moving && zone.length > 0)) return {Grading{}, {}};
  Decided<Grading> d{zone, {}};
  d.log.note(keys::kFemCoarseFactor,
             fmt::format("fem.coarse_factor = {}{}: the rear {:.4g} m (from {:.4g} m behind the "
                         "load) in elements of {:.4g} m; the junction {:.4g} m behind the window, "
                         "over which the front decays by at least {:g}",
                         zone.factor, o.coarse_factor > 0 ? "" : " (auto)", zone.length,
                         x_start - zone.length, zone.factor * h, x_start + o.x1_min - zone.length,
                         kJunctionAttenuation));
  return d;
}

double beam_length(const FemOptions& o, double La, double La_front, double rear, double front,
                   double run) {
  const double length = La + rear + run + front + La_front;
  if (std::isnan(o.length)) return length;
  if (o.length < length)
    throw InputError(
        keys::kFemLength,
        fmt::format("{} m is too short for the travel and window: needs >= {:.6g} m "
                    "(absorbing layers 2 × {:.4g}, buffers {:.4g} + {:.4g}, run {:.4g})",
                    o.length, length, La, rear, front, run));
  return o.length;
}

}  // namespace tbeam::fem::planning
