// tbeam/verify/summary.hpp — what `tbeam summary` reports of a case: the
// undamped characteristic speeds and frequencies, the wave numbers (eq 13),
// K of both formulations (eq 23), the response peaks of both, and the
// independent check of the closed form against the wavenumber integral of
// eqs (5)–(6) with its judgement of which formulation it supports.
//
// Nothing here prints or writes: the CLI formats the Summary.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tbeam/analytic/critical.hpp"
#include "tbeam/analytic/response.hpp"
#include "tbeam/compare/metrics.hpp"
#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::verify {

/// The undamped system's characteristic values (c_d = 0; theory.md).
struct Characteristic {
  double shear_wave_speed = 0, bar_speed = 0;  ///< sqrt((k'AG − N)/m), sqrt(EI/J) [m/s]
  double omega0 = 0;                           ///< sqrt(k_s/m), the v = 0 resonance [rad/s]
  std::vector<analytic::CriticalPoint> critical_static;    ///< critical velocities at ω = 0
  std::vector<analytic::CriticalPoint> critical_at_omega;  ///< … at the load's ω
  std::vector<analytic::CriticalPoint>
      resonant;  ///< resonant frequencies at the load's v, < kSummaryOmegaMax
};
/// The largest resonant frequency the summary lists [rad/s].
inline constexpr double kSummaryOmegaMax = 1e4;

/// The largest |q| on the window and where, for Φ, Ψ, M, V.
struct Peak {
  double value = 0.0, x1 = 0.0;
};
using Peaks = std::array<Peak, compare::kQuantities>;
Peaks peaks(const std::vector<analytic::ResponsePoint>& points);

/// Which formulation the independent method supports: the one whose closed
/// form is nearer the integral in the largest relative error over Φ, Ψ, M, V.
enum class Supports {
  undecided,  ///< a relative error is undefined (zero response, a non-finite value)
  corrected,
  paper,
  both,  ///< the two are equally near
};

/// The closed form of each formulation against the wavenumber integral.
struct IndependentCheck {
  enum class Outcome {
    undamped,     ///< skipped: the integral needs c_d > 0
    not_checked,  ///< past the integral's work budget, or its quadrature failed: `reason`
    checked,
  };
  Outcome outcome = Outcome::undamped;
  std::string reason;
  long evaluations = 0;  ///< integrand evaluations
  /// max |closed form − integral| / max |integral|, per quantity (NaN: undefined)
  std::array<double, compare::kQuantities> corrected{}, paper{};
  Supports supports = Supports::undecided;
};

/// The judgement of IndependentCheck::supports from its two error rows.
Supports supported_formulation(const std::array<double, compare::kQuantities>& corrected,
                               const std::array<double, compare::kQuantities>& paper);

struct Summary {
  Characteristic undamped;
  analytic::WaveNumbers waves;                            ///< of the corrected formulation
  analytic::Stiffness K_corrected, K_paper;               ///< eq (23), both formulations
  std::vector<double> x1;                                 ///< the window
  std::vector<analytic::ResponsePoint> corrected, paper;  ///< the response on it
  Peaks peaks_corrected, peaks_paper;
  /// 1 − m v²/(k'AG − N): how the printed K scales a transverse load's
  /// response (docs/theory.md, load jump conditions).
  double printed_k_factor = 1.0;
  IndependentCheck check;
  /// A train (docs/theory.md, "Load trains"): its loads, and the single
  /// reference load's peaks on the same window (corrected), so that the
  /// train amplification is peaks_corrected / peaks_single. Empty train:
  /// peaks_single is peaks_corrected.
  LoadTrain train;
  Peaks peaks_single;
};

/// The summary of `rc` on the window `x1` (NumericalError when K is singular).
Summary summarize(const ResolvedCase& rc, const std::vector<double>& x1);

}  // namespace tbeam::verify
