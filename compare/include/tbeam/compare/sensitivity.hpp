// tbeam/compare/sensitivity.hpp — what a case can detect: for each physical
// input of the model and the load, how much the closed form's gated
// quantities change when the input is wrong by a few per cent, measured with
// the gate's own norm and window (gate.hpp). A gate is only as strong as
// what its case is sensitive to: an input whose error moves no gated
// quantity past its tolerance is an error this case cannot detect
// (docs/verification.md, "What a case can detect").
//
// For input p and factor f: Δ_k(f) = norm_k(q(p f) − q(p)) on the gated window,
// relative to max|q(p)| as the gate's norms are (metrics.hpp). The input is
// detectable at f when Δ_k(f) > tol_k for some gated quantity k.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tbeam/analytic/response.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/compare/options.hpp"
#include "tbeam/core/model.hpp"
#include "tbeam/core/physical_input.hpp"
#include "tbeam/core/train.hpp"

namespace tbeam::compare {

// The physical inputs were declared here before core/ held them: the old
// names stay valid for code built against this header.
using tbeam::physical_inputs;
using tbeam::PhysicalInput;

/// The input error a case is asked to detect (physical_input.hpp).
inline constexpr double kDetectFactor = kInputErrorFactor;
/// The change reported per unit: 1 %.
inline constexpr double kSensitivityFactor = 1.01;

struct InputSensitivity {
  PhysicalInput input;
  double value = 0.0;                             ///< the case's value
  bool zero = false;                              ///< the value is 0: no relative error exists
  std::array<double, kQuantities> per_percent{};  ///< Δ_k(1.01)
  std::array<double, kQuantities> at_detect{};    ///< Δ_k(kDetectFactor)
  bool detectable = false;                        ///< Δ_k(kDetectFactor) > tol_k for a gated k
  /// max over gated k of Δ_k(kDetectFactor) − tol_k: a code whose own error
  /// exceeds it may hide this input's error (it can cancel the change); NaN
  /// for a zero input or a change not known (the perturbed case singular)
  double margin = 0.0;
};

struct CaseSensitivity {
  std::vector<InputSensitivity> inputs;
  std::vector<std::string>
      undetectable;  ///< names of the inputs (not zero) this case cannot detect
  std::array<bool, kQuantities> gated{};
  /// The detectable input with the smallest margin (its index in inputs; -1: none).
  int smallest_margin = -1;
};

/// The sensitivity of the closed form (formulation `f`) on `x1` with the
/// gate's window (`exclude` m around the load) and norm, for the quantities
/// `gated` (those the results give).
CaseSensitivity case_sensitivity(const Model& md, const MovingLoad& L, analytic::Formulation f,
                                 const std::vector<double>& x1, double exclude,
                                 const GateOptions& g, const std::array<bool, kQuantities>& gated);
/// The same for a train (core/train.hpp): every closed form its superposition.
CaseSensitivity case_sensitivity(const Model& md, const MovingLoad& L, const LoadTrain& train,
                                 analytic::Formulation f, const std::vector<double>& x1,
                                 double exclude, const GateOptions& g,
                                 const std::array<bool, kQuantities>& gated);

}  // namespace tbeam::compare
