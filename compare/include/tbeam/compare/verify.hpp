// tbeam/compare/verify.hpp — one cross-validation: closed form (corrected and
// as printed) against an FE steady state, on the case's x1 window.
//
// The gate judges the FE result against the `reference` formulation (the
// case's analytic.formulation, "corrected" by default); the other formulation
// is reported beside it as the comparison column, never gated.
#pragma once

#include "tbeam/analytic/response.hpp"
#include "tbeam/compare/gate.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/core/train.hpp"
#include "tbeam/fem/moving_load.hpp"

namespace tbeam::compare {

struct Verification {
  analytic::Formulation reference = analytic::Formulation::corrected;  ///< what the gate used
  Series corrected, paper;
  Series fe;  ///< the FE series as judged: a quantity left out by compare.quantities is absent
  WindowErrors full, away;                      ///< FE against the reference formulation
  WindowErrors other_full, other_away;          ///< FE against the other formulation
  WindowErrors paper_full, paper_away;          ///< FE against the printed formulation (always)
  WindowErrors corrected_full, corrected_away;  ///< FE against the corrected one (always)
  GateResult gate;
  double h = 0.0;  ///< element size that set the excluded zone [m]
};

/// Closed-form (or wavenumber-integral) response points as a Series.
Series from_points(const std::vector<analytic::ResponsePoint>& points);
/// Closed form on `x1` for both formulations.
Series closed_form(const Model& m, const MovingLoad& L, analytic::Formulation f,
                   const std::vector<double>& x1);
/// The same for a train (its superposition, analytic/train_response.hpp),
/// the series' loads at the train's offsets.
Series closed_form(const Model& m, const MovingLoad& L, const LoadTrain& train,
                   analytic::Formulation f, const std::vector<double>& x1);
/// tbeam's own FE result as a Series.
Series from_fem(const fem::FemResult& r);

/// The series of the reference formulation.
const Series& reference_series(const Verification& v);

/// Compares `fe` with the closed form, gating against `reference`; `h` is the
/// FE element size (for the excluded zone).
/// `steady`: the steadiness evidence of another code's history (gate.hpp).
Verification verify(const Model& m, const MovingLoad& L, const Series& fe, double h,
                    const GateOptions& g,
                    analytic::Formulation reference = analytic::Formulation::corrected,
                    const SteadyEvidence* steady = nullptr);
/// The same for a train (core/train.hpp): the closed forms are its
/// superposition, the away window leaves out the zone around each load.
Verification verify(const Model& m, const MovingLoad& L, const LoadTrain& train, const Series& fe,
                    double h, const GateOptions& g, analytic::Formulation reference,
                    const SteadyEvidence* steady = nullptr);

}  // namespace tbeam::compare
