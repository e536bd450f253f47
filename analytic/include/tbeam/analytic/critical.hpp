// tbeam/analytic/critical.hpp — critical velocities and resonant frequencies
// of the undamped system (eq 28), located by the double-root condition.
//
// |K(v, ω)| = 0 exactly where a front and a rear root of eq (13) coalesce on the
// imaginary axis p = iκ (docs/theory.md, trap 6), i.e. where the real quartic
//   P(κ) = D(iκ) · S B = (k_a − m Ω²)(k_b − J Ω²) − (k'AG)² κ²,
//   k_a = (k'AG − N) κ² + k_s,  k_b = EI κ² + k'AG,  Ω = ω − v κ,
// has a double real root: P = 0 and dP/dκ = P_κ − v P_Ω = 0. Here Ω is the
// fixed-frame frequency of the wave e^{iκx1 + iωt}, and P(κ, Ω) = 0 is the
// Timoshenko beam's fixed-frame dispersion relation. Walking each of its
// branches Ω = ±Ω_j(κ) (flexural j = 0, shear j = 1), the double-root condition
// gives the speed and the load frequency in closed form:
//   v(κ) = P_κ / P_Ω      (= −dΩ/dκ, tangency),      ω(κ) = Ω + v κ.
// Critical velocities at a given ω are the roots of ω(κ) = ω, resonant
// frequencies at a given v the roots of v(κ) = v, found by a scan in κ and
// bracketed refinement to round-off. |det K| → 0 only like |v − v_cr|^½, so
// minimising |det K| on a grid would be neither accurate nor complete.
// Damping is ignored here (c_d = 0 defines the critical condition).
#pragma once

#include <limits>
#include <vector>

#include "tbeam/core/model.hpp"

namespace tbeam::analytic {

struct CriticalPoint {
  double v = 0.0;      ///< load speed [m/s]
  double omega = 0.0;  ///< load frequency [rad/s]
  double kappa = 0.0;  ///< wave number of the double root p = iκ [1/m]
  int branch = 0;      ///< 0: flexural, 1: shear (second spectrum)
};

/// The dispersion branches of one model, sampled once (the scan does not depend
/// on v or ω), for many critical-velocity / resonance queries on that model.
class DispersionCurves {
 public:
  explicit DispersionCurves(const Model& model);
  /// All critical velocities 0 < v < Model::limit_speed() at frequency ω ≥ 0, ascending.
  std::vector<CriticalPoint> critical_velocities(double omega) const;
  /// All resonant frequencies 0 ≤ ω ≤ omega_max at speed v ≥ 0, ascending.
  std::vector<CriticalPoint> resonant_frequencies(
      double v, double omega_max = std::numeric_limits<double>::infinity()) const;

 private:
  struct Sample {
    double kappa, v, omega;
    bool valid;
  };
  template <class Target>
  std::vector<CriticalPoint> solve(const Target& target) const;
  Model model_;
  std::vector<std::vector<Sample>> curves_;  ///< per (branch, sign of Ω)
  std::vector<std::pair<int, int>> ids_;     ///< (branch, sign) of each curve
};

/// All critical velocities 0 < v < Model::limit_speed() at frequency ω ≥ 0, ascending.
std::vector<CriticalPoint> critical_velocities(const Model& model, double omega);

/// All resonant frequencies 0 ≤ ω ≤ omega_max at speed v ≥ 0, ascending.
std::vector<CriticalPoint> resonant_frequencies(
    const Model& model, double v, double omega_max = std::numeric_limits<double>::infinity());

/// The lowest resonant frequency at speed v; throws NumericalError if none exists
/// (v above the constant-load critical velocity).
double lowest_resonant_frequency(const Model& model, double v);

}  // namespace tbeam::analytic
