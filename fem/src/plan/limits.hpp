// fem/src/plan/limits.hpp — the checks that refuse a plan, each naming the key
// that caused it and its allowed range (docs/fem.md, "Limits and cost"). The
// options' own checks (fem::check, options.hpp) are in limits.cpp too.
#pragma once

#include <string>

#include "tbeam/core/model.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/options.hpp"

namespace tbeam::fem::planning {

/// A given fem.dt must take at least 10 steps before sampling and resolve the
/// load period T (≥ 2 steps); any counted step (given, or Newmark's) must keep
/// (t_travel + t_window)/dt within kMaxSteps, else the key that makes it long
/// is named.
void check_time_step(const FemOptions& o, const Model& md, double v, double dt, double t_travel,
                     double t_window, double T);

/// A given fem.ramp must end before sampling (t_sample); an exported history
/// of `samples` samples over node spacing hn must fit kMaxExportRows.
void check_ramp_and_export(const FemOptions& o, double hn, int samples, double t_sample);

/// The beam's `elements` (`length` m of the layout's h) within kMaxElements
/// node spacings, and DOFs × t_end/dt within fem.work_limit (`not_capped`:
/// why a stop on evidence could not be planned within it, for the message).
void check_size_and_work(const FemOptions& o, double elements, double length,
                         const BeamLayout& layout, double t_end, double dt,
                         const std::string& not_capped = "");

}  // namespace tbeam::fem::planning
