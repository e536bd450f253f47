// tbeam/interop/calculix_format.hpp — the names CalculiX (ccx ≥ 2.17) and
// tbeam agree on, declared once: the beam section-force components of a .frd
// and which of them are tbeam's M and V, and the effective shear coefficient
// of ccx's B31 element. The deck writer (calculix_deck.hpp) and the readers
// (calculix_results.hpp, calculix_run_info.hpp) both use these.
#pragma once

#include <array>
#include <string>

namespace tbeam::interop {

/// The six section-force components of ccx's beam output (*EL FILE, SECTION
/// FORCES), in the .frd's column order.
inline constexpr std::array<const char*, 6> kCalculixForceNames = {"SXX", "SYY", "SZZ",
                                                                   "SXY", "SYZ", "SZX"};

/// A component of kCalculixForceNames with a sign.
struct CalculixForce {
  int column;   ///< index into kCalculixForceNames
  double sign;  ///< +1 or −1
};

/// tbeam's M = EI θ' is +SZX and V = M' is −SXX (local 1 axis = +y; the
/// static cantilever of tests/cli/calculix_b31.py: mid-span SZX = +P L/2,
/// SXX = +P; docs/external-codes.md).
inline constexpr CalculixForce kCalculixMoment = {5, +1.0};
inline constexpr CalculixForce kCalculixShear = {0, -1.0};

/// The signed name as the run information writes it: "SZX", "-SXX".
std::string calculix_force_name(CalculixForce f);

/// The effective shear coefficient of ccx's B31 (expanded to C3D8I bricks:
/// constant shear strain over the section); docs/external-codes.md gives the
/// cantilever that measures it (tests/cli/calculix_b31.py).
inline constexpr double kCalculixB31Kappa = 1.0;

}  // namespace tbeam::interop
