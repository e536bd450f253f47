// tbeam/core/physical_input.hpp — the physical inputs of a case, each named
// once: m, J, EI, k'AG, k_s, c_d, N (the beam and its foundation, eqs 1–2 of
// model.hpp) and F0, M0, v, ω (the load). What a case can detect
// (compare/sensitivity.hpp) and the FE's deliberate input error
// (fem.defect_input, tbeam/fem/options.hpp) both perturb them through here,
// so that the input a sensitivity names is the one an FE run gets wrong.
//
// An input is scaled through one field: EI through E, k'AG through k', c_d
// itself (so ξ follows), the others directly.
#pragma once

#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "tbeam/core/model.hpp"

namespace tbeam {

/// The inputs' names, in physical_inputs' order (a choice table's names, as
/// fem.defect_input's, refer to these).
inline constexpr const char* kPhysicalInputNames[] = {"m", "J",  "EI", "k'AG", "k_s",  "c_d",
                                                      "N", "F0", "M0", "v",    "omega"};
inline constexpr std::size_t kPhysicalInputCount = std::size(kPhysicalInputNames);

/// The input error a case is asked to detect and the FE's deliberate input
/// error's default: 3 %, a plausible slip in an input (docs/verification.md,
/// "What a case can detect").
inline constexpr double kInputErrorFactor = 1.03;

/// One physical input: its name as people write it and the case key it comes from.
struct PhysicalInput {
  const char* name;  ///< "m", "EI", "k'AG", …
  const char* key;   ///< the case key whose value sets it
};

/// m, J, EI, k'AG, k_s, c_d, N, F0, M0, v, omega, in that order.
const std::vector<PhysicalInput>& physical_inputs();

/// The index in physical_inputs() of the input called `name`; none if no input is.
std::optional<std::size_t> physical_input_index(const std::string& name);

/// The value of input `i`'s key (physical_inputs' order): E for EI, k' for k'AG.
double physical_input_value(const Model& md, const MovingLoad& L, std::size_t i);

/// Scales input `i` of the case by `factor` in place (EI through E, k'AG through k').
void scale_physical_input(Model& md, MovingLoad& L, std::size_t i, double factor);

}  // namespace tbeam
