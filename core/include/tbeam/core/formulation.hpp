// tbeam/core/formulation.hpp — which closed form a case is judged against:
// the corrected half-beam stiffnesses K± or eqs (21)–(22) as printed
// (analytic/stiffness.hpp states both; docs/theory.md derives the correction).
// The case key analytic.formulation names one; casefile reads it, analytic
// computes with it, so the enum lives here, below both.
#pragma once

#include <string>

#include "tbeam/core/model_keys.hpp"
#include "tbeam/core/options.hpp"

namespace tbeam {

enum class Formulation { corrected, paper };
/// The one name table: the case key's values and the name every output writes.
inline constexpr Choice<Formulation> kFormulations[] = {{"corrected", Formulation::corrected},
                                                        {"paper", Formulation::paper}};

/// "corrected" or "paper".
inline const char* to_string(Formulation f) {
  return choice_name(kFormulations, f);
}

/// The formulation named `name`; InputError(field) naming the allowed values otherwise.
inline Formulation parse_formulation(const std::string& name,
                                     const std::string& field = keys::kAnalyticFormulation) {
  return choice_value(kFormulations, name, field);
}

}  // namespace tbeam
