// tbeam/core/model.hpp — physical data of the problem, shared by every solver.
//
// The beam/foundation system of the paper, eqs (1)–(2), fixed frame (x, t):
//   m ÿ + c_d ẏ + k_s y − k'AG[(1 − N/k'AG) y'' − α'] = F0 e^{iωt} δ(x − vt)     (1)
//   EI α'' + k'AG (y' − α) − J α̈                    = −M0 e^{iωt} δ(x − vt)     (2)
// (the point couple M0 acts in the sense of positive α: its work is M0·α).
// N > 0 is compression. All quantities are SI.
#pragma once

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>

namespace tbeam {

/// Beam and foundation: everything that does not depend on the load.
struct Model {
  double E = 0.0;      ///< Young's modulus [Pa]
  double G = 0.0;      ///< shear modulus [Pa]
  double A = 0.0;      ///< cross-section area [m^2]
  double I = 0.0;      ///< second moment of area [m^4]
  double kappa = 0.0;  ///< shear coefficient k' [-]
  double m = 0.0;      ///< mass per unit length [kg/m]
  double J = 0.0;      ///< rotary inertia per unit length [kg m]
  double N = 0.0;      ///< axial force, compression positive [N]
  double ks = 0.0;     ///< foundation stiffness per unit length [N/m^2]
  double cd = 0.0;     ///< foundation viscous damping per unit length [N s/m^2]

  double kAG() const { return kappa * A * G; }
  double EI() const { return E * I; }
  /// Damping ratio ξ = c_d / (2 √(m k_s)).
  double xi() const { return cd / (2.0 * std::sqrt(m * ks)); }
  /// c_d for a damping ratio ξ.
  double cd_for_xi(double xi_) const { return 2.0 * xi_ * std::sqrt(m * ks); }
  /// Natural frequency of the foundation-mass system √(k_s/m) (v = 0 resonance).
  double omega0() const { return std::sqrt(ks / m); }
  /// Speed at which k'AG − N − m v² = 0 (shear-wave speed; trap 5).
  double shear_wave_speed() const { return std::sqrt((kAG() - N) / m); }
  /// Speed at which EI − v² J = 0 (bar speed; trap 5). Infinite for J = 0.
  double bar_speed() const {
    return J > 0.0 ? std::sqrt(EI() / J) : std::numeric_limits<double>::infinity();
  }
  /// The smaller of the two degenerate speeds.
  double degenerate_speed() const { return std::fmin(shear_wave_speed(), bar_speed()); }
  /// The speeds accepted lie below this: the degenerate speed less a band of
  /// relative width kDegenerateBand in k'AG − N − m v² (or EI − v² J), where
  /// the closed form has lost its digits (docs/theory.md, "Degenerate speeds").
  double limit_speed() const;
  /// Static buckling load of the beam on its foundation (compression), from
  /// N k² = k_s + k'AG EI k⁴/(k'AG + EI k²) minimised over k²:
  ///   N_cr = 2√(k_s EI) − k_s EI/(k'AG)  if k'AG > √(k_s EI), else k'AG
  /// (→ 2√(k_s EI) in the Euler–Bernoulli limit k'AG → ∞). Above it the beam
  /// buckles on its foundation: there is no steady state at any speed.
  double buckling_load() const;
};

/// A harmonic point load F0 e^{iωt} (and couple M0 e^{iωt}) moving at speed v.
struct MovingLoad {
  double F0 = 0.0;     ///< transverse force amplitude, +y [N]
  double M0 = 0.0;     ///< couple amplitude, sense of +α [N m]
  double v = 0.0;      ///< speed, rightward [m/s]
  double omega = 0.0;  ///< circular frequency [rad/s]
};

/// Relative width of the refused band below a degenerate speed: speeds with
/// S = k'AG − N − m v² below this share of k'AG − N are refused, a margin
/// above where the closed form breaks down (docs/theory.md, the limits tbeam
/// refuses).
inline constexpr double kDegenerateBand = 1e-6;

/// Throws InputError naming `inputs`' most extreme member (largest |log10|x||)
/// when `value`, a quantity derived from them, is not finite or (if
/// `must_be_positive`) not > 0: an overflow or underflow of the inputs' product.
void require_finite_derived(const char* what, double value,
                            std::initializer_list<std::pair<const char*, double>> inputs,
                            bool must_be_positive = false);

/// Throws InputError naming the first field of `model` outside its range.
void validate(const Model& model);
/// Throws InputError naming the first field of `load` outside its range
/// (v must lie below Model::limit_speed()).
void validate(const Model& model, const MovingLoad& load);

}  // namespace tbeam
