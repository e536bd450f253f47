// fem/src/plan/mesh.hpp — the mesh rules: the element order and size, the
// moving domain's shift, the graded rear zone, the beam's length (docs/fem.md,
// "Element order and size", "Domain and grading").
#pragma once

#include "decided.hpp"
#include "scales.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/fem/options.hpp"

namespace tbeam::fem::planning {

/// fem.elements_per_wave, or automatic: 60 elements for order 1,
/// kNodeSpacingsPerWave node spacings for orders ≥ 2.
double elements_per_wave(const FemOptions& o, int order = 1);

/// Order 1's automatic element size for waves up to |p| = pmax: 2π/pmax over
/// elements_per_wave × the speed factor, at most 0.1 m.
double automatic_h(const FemOptions& o, const Scales& c, double pmax);

/// Orders ≥ 2: `order` node spacings of 2π/max|p| over elements_per_wave ×
/// (speed factor)^kHigherOrderSpeedExponent, each at most 0.1 m.
double automatic_h_higher_order(const FemOptions& o, const Scales& c, int order);

/// fem.element_order, or automatic: 2 above β = kSpeedAnchor, 1 below (noted).
Decided<int> element_order(const FemOptions& o, const Scales& c);

/// fem.h, or the automatic h of `order` (noted), made finer to a whole number
/// of element crossings per fitted window (whole_crossings); refused coarser
/// than half the window or than 4 node spacings per shortest wave, warned
/// below 10 elements per shortest wave for order 1. `window_travel` is what
/// the load travels over the fitted window, fem.periods × v T [m] (0: none).
Decided<double> element_size(const FemOptions& o, const Scales& c, int order, double window_travel);

/// h made finer to window_travel / n, n = ⌈window_travel / h⌉, where that is
/// at most kMaxCrossingRefinement finer (noted); h unchanged otherwise.
Decided<double> whole_crossings(double h, double window_travel);

/// fem.domain: the moving beam's shift in elements (whole multiples of the
/// coarse factor `coarse`), 0 for a fixed beam, with the note that says which.
/// `run` is what the load travels over the whole run [m].
Decided<int> domain_shift(const FemOptions& o, const MovingLoad& L, double h, double run,
                          int coarse);

/// A graded zone: the rear [0, length) in elements factor × h.
struct Grading {
  int factor = 1;
  double length = 0.0;
};

/// The candidate graded zone: fem.coarse_factor or the rear's automatic h over
/// the window's, and the zone up to a junction behind the window edge by
/// ln(1/kJunctionAttenuation) / (the front's slowest decay), at least
/// kJunctionMinMargin and 10 coarse elements, on a whole coarse element;
/// length 0 (no zone) for factor 1, a front that does not decay, or no room.
/// x_start is the load's position at t = 0.
Grading graded_zone(const FemOptions& o, const Scales& c, double h, double x_start);

/// The zone a beam keeps: `zone` on a moving beam (noted), none on a fixed one.
Decided<Grading> grading(const FemOptions& o, const Grading& zone, bool moving, double h,
                         double x_start);

/// Layers, buffers and the run, or fem.length (refused shorter than that).
double beam_length(const FemOptions& o, double La, double La_front, double rear, double front,
                   double run);

}  // namespace tbeam::fem::planning
