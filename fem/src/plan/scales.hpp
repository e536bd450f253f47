// fem/src/plan/scales.hpp — the case's scales that size the run: the
// moving-frame wave numbers' extremes (from pde_wave_numbers, plan.hpp), the
// speed factor, the longest wave that outruns the load, the static deflection.
#pragma once

#include "tbeam/core/model.hpp"

namespace tbeam::fem::planning {

/// The moving-frame wave numbers' scales. A root with Re p < 0 decays ahead of
/// the load, x1 → +∞: the front's; Re p ≥ 0 behind it: the rear's.
struct Scales {
  double pmax = 0, kmin = 1e300, decay_front = 1e300, decay_rear = 1e300;
  double pmax_rear = 0;       ///< max |p| of the rear's roots
  double kmin_front = 1e300;  ///< the front's longest wave, min |Im p|
  double beta = 0;            ///< v / shear-wave speed
  double speed_factor = 1;    ///< more elements per wave near the shear-wave speed
};

Scales wave_scales(const Model& model, const MovingLoad& load);

/// The elements-per-wave factor at β = v/c_shear: (1 − β0²)/(1 − β²) with
/// β0 = kSpeedAnchor, within [1, kMaxSpeedFactor] (continuous at β0; docs/fem.md,
/// "Element order and size").
double speed_factor(double beta);

/// The smallest wavenumber [1/m] of a free wave of the undamped beam (fixed
/// frame, lower branch) whose group velocity reaches v: the longest wave that
/// can outrun the load and so reach a moving beam's front end; 1e4 1/m when
/// none does (docs/fem.md, "Buffers and layers").
double outrunning_wavenumber(const Model& model, double v);

/// |F0| β/(2k_s) + |M0| β²/k_s, β = (k_s/4EI)^¼, the static deflection scale
/// of the tolerances; throws InputError outside [1e-150, 1e150] m or with no load.
double deflection_scale(const Model& model, const MovingLoad& load);

}  // namespace tbeam::fem::planning
