// tbeam/casefile/case.hpp — TOML case files and their command-line overrides.
//
// A case is a TOML file (see cases/ and docs/case-files.md). Key names are a
// contract shared with other tools: they may be added to, never renamed.
//
//   [beam]       E, G | nu, A, I, kappa, m, J (default m*I/A), N (default 0)
//   [foundation] ks, xi | cd                   (xi = c_d / (2 sqrt(m k_s)))
//   [load]       F0, M0 (default 0), v, omega | omega_ratio
//   [analytic]   formulation = "corrected" (default) | "paper"
//   [fem]        length, h, absorb_length, absorb_strength, integrator,
//                ida_linear_solver, rtol, atol,
//                dt, rho_inf, travel, ramp, periods, samples_per_period, x1_min, x1_max, dx1
//                defect (test only) — all optional; the FE module checks their ranges
//   [compare]    tol_Phi, tol_Psi, tol_M, tol_V, norm, window, exclude_elements,
//                x_start, periods — all optional; the comparison module checks them
//   [case]       name, description (free text)
//
// "a | b" means exactly one of the two. `--set section.key=value` overrides a
// value; setting one key of an exclusive pair drops the other from the file.
// Unknown sections or keys, wrong types and out-of-range values throw
// tbeam::InputError naming the key and its allowed range.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tbeam/core/model.hpp"

namespace tbeam {

struct Case {
  std::string name;
  std::string description;
  std::string tags;    ///< case.tags, e.g. "long"
  std::string source;  ///< file the case was read from
  Model model;
  MovingLoad load;  ///< load.omega is NaN when omega_ratio was given instead
  /// ω / ω_r(v), ω_r the lowest resonant frequency of the undamped system at
  /// speed v; NaN when load.omega was given. The driver resolves it.
  double omega_ratio = std::numeric_limits<double>::quiet_NaN();
  std::string formulation = "corrected";  ///< "corrected" or "paper"
  /// The [fem] section as given (key without "fem."): typed here, range-checked
  /// by the FE module, which this module does not know.
  std::map<std::string, double> fem_numbers;
  std::map<std::string, std::string> fem_texts;
  /// The [compare] section, likewise (range-checked by the comparison module).
  std::map<std::string, double> compare_numbers;
  std::map<std::string, std::string> compare_texts;
  /// Every key as finally used, "section.key = value", for echoing in reports.
  std::vector<std::string> resolved;

  bool has_omega_ratio() const { return !std::isnan(omega_ratio); }
};

/// Parses `path` and applies `overrides` ("section.key=value", in order).
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from TOML text (for tests and generated cases); `origin` names it in errors.
Case parse_case(const std::string& toml_text, const std::vector<std::string>& overrides = {},
                const std::string& origin = "<string>");

}  // namespace tbeam
