// fem/src/drivers.hpp — the integrators driven over a planned run: from rest,
// through the plan's output times, shifting a moving beam when it is due, every
// output handed to the Observer (moving_load.cpp calls one of them).
#pragma once

#include <functional>
#include <initializer_list>
#include <vector>

#include "observer.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/moving_frame_start.hpp"
#include "tbeam/fem/moving_load.hpp"

namespace tbeam::fem {

/// Called with the model time reached (the run's ProgressSink, if any).
using Progress = std::function<void(double)>;

/// A moving beam's shift, due when the load has crossed its shift length:
/// moves each of `states` (nodal vectors of beam.dofs() values) and the beam,
/// and sets `due` to the next shift's time. Returns whether it shifted.
inline bool shift_if_due(FeBeam& beam, double t, double& due,
                         std::initializer_list<double*> states) {
  if (t < due * (1 - 1e-12)) return false;
  const int e = beam.layout().shift_elements;
  for (double* x : states) beam.shift_state(x, e);
  beam.shift(e);
  due = beam.next_shift_time(t);
  return true;
}

/// Newmark (or generalized-α, fem.rho_inf) at the plan's step; a moving beam
/// shifts at the first step past each crossing.
/// From `start` (null: rest).
void run_newmark(FeBeam& beam, const FemOptions& o, const FemSetup& s,
                 const std::vector<double>& outputs, const InitialState* start, Observer& observe,
                 const Progress& progress, FemStats& stats);

/// IDA at fem.rtol; a moving beam is integrated shift by shift.
/// From `start` (null: rest).
void run_ida(FeBeam& beam, const Model& md, const FemOptions& o, const FemSetup& s,
             const std::vector<double>& outputs, const InitialState* start, Observer& observe,
             const Progress& progress, FemStats& stats);

}  // namespace tbeam::fem
