// fem/src/plan/buffer_probe.hpp — buffers as long as the FE model's own steady
// state needs (docs/fem.md, "Buffers and layers").
//
// The steady field decays into each buffer at that side's slowest rate; what a
// shorter buffer changes in the window is what the absorbing layer then
// reflects, carried back across the buffer. The probe measures it on the FE
// model itself: the moving-frame steady state U of (∗) in
// moving_frame_start.hpp on a uniform moving beam whose buffers reach
// kBufferLevel (the reference) and on beams whose buffers reach the
// kProbeLevels, shortest first. The first whose window quantities w, θ, M, V
// (at the stop's checked points) differ from the reference's by at most
// kProbeShare of the stop's bound — fem.steady_tol for w and θ,
// kForceSteadyFactor times it for M and V, relative to the reference's
// largest value over those points — is taken. Nothing here comes from the
// closed form.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "decided.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/fem/beam.hpp"
#include "tbeam/fem/options.hpp"

namespace tbeam::fem::planning {

/// The buffer levels tried, shortest buffers first.
inline constexpr double kProbeLevels[] = {1.0, 0.3, 1e-1, 1e-2, 1e-3};
/// The share of the stop's bound the buffers may move the steady state by: a
/// run's error then moves by at most a tenth of what the stop may leave
/// (docs/fem.md, "Measured basis of the planner's constants").
inline constexpr double kProbeShare = 0.1;
/// Above this many DOFs the reference is not solved (its memory grows with
/// its DOFs; docs/fem.md, "Measured basis of the planner's constants") and the
/// buffers reach kBufferLevel.
inline constexpr double kMaxProbeDofs = 1e6;

/// A pair of buffers [m]: from the load (or the train's foremost / rearmost
/// load) to the front and the rear absorbing layer.
struct Buffers {
  double level = 0.0;  ///< the field's level at their ends (ln(1/level) decay lengths)
  double front = 0.0, rear = 0.0;
};

struct ProbedBuffers {
  Buffers taken;
  /// Its window quantities' difference from the reference (w, θ, M, V),
  /// relative to the reference's largest value; zeros for the reference
  /// itself, NaN where nothing was solved (every level gives the reference's
  /// buffers, the beam is too large, or the solve failed; noted).
  std::array<double, 4> difference = {NAN, NAN, NAN, NAN};
};

/// The shortest of `candidates` (aligned to whole elements of `base.h` shorter
/// than the reference's rear buffer, so that the load stands where it does in
/// its element) within the stop's bound of `reference`, or the reference.
/// `base` gives the probe beam's element, layers, absorbing strength and loads.
Decided<ProbedBuffers> probe_buffers(const Model& md, const MovingLoad& L, const FemOptions& o,
                                     const BeamLayout& base, const Buffers& reference,
                                     const std::vector<Buffers>& candidates);

}  // namespace tbeam::fem::planning
